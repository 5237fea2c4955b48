# One executable per core folder.
passage_add_test(NAME test_core_geo SOURCES geo/test_geodesy.cpp)
passage_add_test(NAME test_core_util SOURCES util/test_coordinate_text.cpp util/test_utf8.cpp)
passage_add_test(NAME test_core_ship SOURCES ship/test_ship_model.cpp ship/test_speed_loss.cpp)
passage_add_test(NAME test_core_sailing
  SOURCES sailing/test_current.cpp sailing/test_sampling_along.cpp sailing/test_leg_bounds.cpp
          ${PASSAGE_SYNTHETIC_FORECAST}
  LIBS GDAL::GDAL)
passage_add_test(NAME test_core_environment
  SOURCES environment/test_environment_paper.cpp environment/test_environment_basics.cpp
          environment/test_forecast_real_files.cpp environment/test_forecast_synthetic.cpp
          environment/test_outside_forecast.cpp environment/test_sea_range.cpp ${PASSAGE_SYNTHETIC_FORECAST}
  LIBS GDAL::GDAL)
passage_add_test(NAME test_core_land SOURCES land/test_land_mask.cpp land/test_land_edits.cpp)
passage_add_test(NAME test_core_seaway SOURCES seaway/test_sea_graph.cpp seaway/test_sea_passages.cpp)
passage_add_test(NAME test_core_ports SOURCES ports/test_port_list.cpp)
passage_add_test(NAME test_core_grid SOURCES grid/test_grid.cpp grid/test_grid_corridor.cpp grid/test_grid_sizing.cpp)
passage_add_test(NAME test_core_search SOURCES search/test_search_exact.cpp)
passage_add_test(NAME test_core_voyage SOURCES voyage/test_voyage.cpp voyage/test_voyage_variants.cpp)
passage_add_test(NAME test_core_plan
  SOURCES plan/test_planner.cpp plan/test_ship_position.cpp plan/test_prepared_passage.cpp
          plan/test_current_times.cpp plan/test_land_routes.cpp plan/test_wave_limits.cpp
          plan/test_sea_route_pairs.cpp plan/test_bucket_plans.cpp plan/test_refinement.cpp
          ${PASSAGE_SYNTHETIC_FORECAST}
  LIBS GDAL::GDAL)
passage_add_test(NAME test_core_batch SOURCES batch/test_batch_manifest.cpp batch/test_batch_cache.cpp)
passage_add_test(NAME test_core_routefiles
  SOURCES routefiles/test_route_basics.cpp routefiles/test_waypoint_reduction.cpp routefiles/test_rtz.cpp
          routefiles/test_round_trip.cpp routefiles/test_bad_inputs.cpp routefiles/test_golden_files.cpp
          routefiles/test_zip_archive.cpp)
passage_add_test(NAME test_core_layering SOURCES test_layering.cpp)

# Layering (core/CMakeLists.txt): a folder sees only its own headers and the
# folders below it. Each probe is built by its test through the build system,
# so an upward include is shown to fail to build, by its message, and a
# downward one to build with the same target's include paths.
foreach(probe grid_includes_plan strategy_includes_voyage strategy_includes_search)
  string(REGEX MATCH "^[a-z]+" folder "${probe}")
  add_library(layering_probe_${probe} OBJECT EXCLUDE_FROM_ALL layering/${probe}.cpp)
  target_link_libraries(layering_probe_${probe} PRIVATE passage_${folder})
  add_test(NAME layering_${probe}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_probe_${probe})
  set_tests_properties(layering_${probe} PROPERTIES RESOURCE_LOCK build_tree LABELS layering)
endforeach()
set_tests_properties(layering_grid_includes_plan PROPERTIES
  PASS_REGULAR_EXPRESSION "plan/Plan.h: No such file or directory")
set_tests_properties(layering_strategy_includes_voyage PROPERTIES
  PASS_REGULAR_EXPRESSION "voyage/Voyage.h: No such file or directory")
