# GUI tests: run with QT_QPA_PLATFORM=offscreen (passage_add_test GUI), the
# bundled font, and a main() that creates the QApplication.
passage_add_test(NAME test_ui_projection
  SOURCES ProjectionTest.cpp QtTestMain.cpp
  LIBS passage_ui Qt6::Test GUI)
passage_add_test(NAME test_ui_map_render
  SOURCES MapRenderTest.cpp RenderChecker.cpp QtTestMain.cpp
  LIBS passage_ui Qt6::Test GUI)
passage_add_test(NAME test_ui_window
  SOURCES MainWindowTest.cpp QtTestMain.cpp
  LIBS passage_ui Qt6::Test GUI)

# The headless front door end to end: exits 0 and writes a PNG.
add_test(NAME test_ui_headless_screenshot
  COMMAND passage --screenshot "${CMAKE_CURRENT_BINARY_DIR}/headless_map.png" --map-only --size 400x260)
set_tests_properties(test_ui_headless_screenshot PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME test_ui_headless_bad_size
  COMMAND passage --screenshot "${CMAKE_CURRENT_BINARY_DIR}/never.png" --size 12xfoo)
set_tests_properties(test_ui_headless_bad_size PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" WILL_FAIL TRUE)
passage_add_test(NAME test_ui_route_import
  SOURCES RouteImportTest.cpp QtTestMain.cpp
  LIBS passage_ui Qt6::Test GUI)
passage_add_test(NAME test_ui_forecast
  SOURCES ForecastWindowTest.cpp QtTestMain.cpp ${CMAKE_SOURCE_DIR}/tests/environment_data/SyntheticForecast.cpp
  LIBS passage_ui Qt6::Test GDAL::GDAL GUI)
target_include_directories(test_ui_forecast PRIVATE ${CMAKE_SOURCE_DIR}/tests/environment_data)
# The window's planning state is Qt-free: built from its source with core
# alone (no Qt on the include path), so a Qt include there fails to build.
passage_add_test(NAME test_ui_planning_state
  SOURCES PlanningStateTest.cpp ${CMAKE_SOURCE_DIR}/ui/window/PlanningState.cpp)
target_include_directories(test_ui_planning_state PRIVATE ${CMAKE_SOURCE_DIR}/ui)
passage_add_test(NAME test_ui_optimise_job
  SOURCES OptimiseJobTest.cpp QtTestMain.cpp
  LIBS passage_ui Qt6::Test GUI)
