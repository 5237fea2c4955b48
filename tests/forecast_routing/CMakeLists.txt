passage_add_test(NAME test_forecast_routing
  SOURCES test_current_times.cpp test_land_routes.cpp
          ${CMAKE_SOURCE_DIR}/tests/environment_data/SyntheticForecast.cpp
  LIBS GDAL::GDAL)
target_include_directories(test_forecast_routing PRIVATE ${CMAKE_SOURCE_DIR}/tests/environment_data)
