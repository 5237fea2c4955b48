passage_add_test(NAME test_environment_data
  SOURCES test_forecast_real_files.cpp test_forecast_synthetic.cpp test_environment_basics.cpp
          SyntheticForecast.cpp test_outside_forecast.cpp
  LIBS GDAL::GDAL)
# The outside-forecast cases run the real binary, as a user would.
target_compile_definitions(test_environment_data PRIVATE PASSAGE_CLI_PATH="$<TARGET_FILE:passage-cli>")
add_dependencies(test_environment_data passage-cli)
