# passage-cli, run as a user runs it: exit status, messages, files.
passage_add_test(NAME test_app_cli
  SOURCES test_cli.cpp test_cli_ship_range_and_export.cpp test_cli_voyage_variants.cpp test_cli_forecast.cpp
          test_cli_sea_routes.cpp test_cli_eta_curve.cpp test_cli_badinput_limits.cpp test_cli_badinput_silent.cpp
          test_cli_badinput_outputs.cpp test_cli_badinput_fuzz_replay.cpp ../fuzz/FuzzTargets.cpp
          ${PASSAGE_SYNTHETIC_FORECAST}
  LIBS GDAL::GDAL)

# The shipped port list is remade exactly from its inputs by its tool.
add_test(NAME test_app_derive_ports_reproduces
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:passage-derive-ports> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/derived-ports.json -P ${CMAKE_CURRENT_SOURCE_DIR}/derive_ports_reproduces.cmake)

# Exported routes re-evaluated through the command line (issue 12).
passage_add_test(NAME test_app_cli_export SOURCES test_cli_export_plan.cpp)

# passage-cli batch: manifests, shards, reruns (issue 15).
passage_add_test(NAME test_app_cli_batch SOURCES test_cli_batch.cpp)
