passage_add_test(NAME test_environment_data
  SOURCES test_forecast_real_files.cpp test_forecast_synthetic.cpp test_environment_basics.cpp
          SyntheticForecast.cpp
  LIBS GDAL::GDAL)
