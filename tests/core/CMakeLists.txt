passage_add_test(NAME test_core_model SOURCES test_ship_model.cpp test_speed_loss.cpp test_current.cpp
                 test_geodesy.cpp test_environment_paper.cpp test_grid.cpp test_ship_position.cpp)
passage_add_test(NAME test_core_planner SOURCES test_planner.cpp test_search_exact.cpp test_voyage.cpp
                 test_voyage_variants.cpp)
passage_add_test(NAME test_cli SOURCES test_cli.cpp test_cli_ship_range_and_export.cpp test_cli_voyage_variants.cpp)
target_compile_definitions(test_cli PRIVATE PASSAGE_CLI_PATH="$<TARGET_FILE:passage-cli>")
add_dependencies(test_cli passage-cli)
passage_add_test(NAME test_layering SOURCES test_layering.cpp)
