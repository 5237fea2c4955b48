# GUI tests: run with QT_QPA_PLATFORM=offscreen (passage_add_test GUI), the
# bundled font, and a main() that creates the QApplication.
set(PASSAGE_QT_TEST_MAIN "${CMAKE_SOURCE_DIR}/tests/support/QtTestMain.cpp")
passage_add_test(NAME test_ui_map
  SOURCES map/test_projection.cpp map/test_map_render.cpp map/test_sea_route_render.cpp ${CMAKE_SOURCE_DIR}/tests/support/RenderChecker.cpp
          ${PASSAGE_QT_TEST_MAIN}
  LIBS passage_ui Qt6::Test GUI)
passage_add_test(NAME test_ui_window
  SOURCES window/test_main_window.cpp window/test_route_import.cpp window/test_optimise_job.cpp
          window/test_forecast_window.cpp window/test_port_search.cpp window/test_sea_route_window.cpp
          window/test_sea_route_panel.cpp
          ${PASSAGE_SYNTHETIC_FORECAST} ${PASSAGE_QT_TEST_MAIN}
  LIBS passage_ui Qt6::Test GDAL::GDAL GUI)
passage_add_test(NAME test_ui_window_states
  SOURCES window/test_window_states.cpp ${PASSAGE_SYNTHETIC_FORECAST} ${PASSAGE_QT_TEST_MAIN}
  LIBS passage_ui Qt6::Test GDAL::GDAL GUI)
passage_add_test(NAME test_ui_window_layout
  SOURCES window/test_window_layout.cpp ${CMAKE_SOURCE_DIR}/tests/support/RenderChecker.cpp ${PASSAGE_QT_TEST_MAIN}
  LIBS passage_ui Qt6::Test GUI)
passage_add_test(NAME test_ui_panels
  SOURCES panels/test_eta_chart.cpp ${PASSAGE_QT_TEST_MAIN}
  LIBS passage_ui Qt6::Test GUI)
# The window's planning state is Qt-free: built from its source with core
# alone (no Qt on the include path), so a Qt include there fails to build.
passage_add_test(NAME test_ui_window_planning_state
  SOURCES window/test_planning_state.cpp ${CMAKE_SOURCE_DIR}/ui/window/PlanningState.cpp)
target_include_directories(test_ui_window_planning_state PRIVATE ${CMAKE_SOURCE_DIR}/ui)

# The headless front door end to end: exits 0 and writes a PNG.
add_test(NAME test_ui_headless_screenshot
  COMMAND passage --screenshot "${CMAKE_CURRENT_BINARY_DIR}/headless_map.png" --map-only --size 400x260)
set_tests_properties(test_ui_headless_screenshot PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME test_ui_headless_bad_size
  COMMAND passage --screenshot "${CMAKE_CURRENT_BINARY_DIR}/never.png" --size 12xfoo)
set_tests_properties(test_ui_headless_bad_size PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" WILL_FAIL TRUE)
