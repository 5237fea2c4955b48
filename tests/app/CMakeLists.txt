# passage-cli, run as a user runs it: exit status, messages, files.
passage_add_test(NAME test_app_cli
  SOURCES test_cli.cpp test_cli_ship_range_and_export.cpp test_cli_voyage_variants.cpp test_cli_forecast.cpp
          ${PASSAGE_SYNTHETIC_FORECAST}
  LIBS GDAL::GDAL)
