passage_add_test(NAME test_routefiles SOURCES
  test_route_basics.cpp
  test_waypoint_reduction.cpp
  test_rtz.cpp
  test_round_trip.cpp
  test_bad_inputs.cpp
  test_golden_files.cpp)
