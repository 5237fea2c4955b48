passage_add_test(NAME test_forecast_routing
  SOURCES test_current_times.cpp test_land_routes.cpp test_cli_forecast.cpp test_wave_limits.cpp test_prepared_passage.cpp
          ${CMAKE_SOURCE_DIR}/tests/environment_data/SyntheticForecast.cpp
  LIBS GDAL::GDAL)
target_include_directories(test_forecast_routing PRIVATE ${CMAKE_SOURCE_DIR}/tests/environment_data)
# The bad-input and sweep tests run the real binary, as a user would.
target_compile_definitions(test_forecast_routing PRIVATE PASSAGE_CLI_PATH="$<TARGET_FILE:passage-cli>")
add_dependencies(test_forecast_routing passage-cli)
