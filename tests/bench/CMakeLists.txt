# Google Benchmark programs: built by default, not run by CI as timed tests.
find_package(benchmark REQUIRED)
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE passage_core benchmark::benchmark)
add_executable(bench_forecast bench_forecast.cpp ${PASSAGE_SYNTHETIC_FORECAST})
target_include_directories(bench_forecast PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(bench_forecast PRIVATE PASSAGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(bench_forecast PRIVATE passage_core benchmark::benchmark GDAL::GDAL)

add_executable(bench_seaway bench_seaway.cpp)
target_link_libraries(bench_seaway PRIVATE passage_seaway benchmark::benchmark)

if(PASSAGE_BUILD_GUI)
  add_executable(bench_map bench_map.cpp)
  target_link_libraries(bench_map PRIVATE passage_ui passage_core benchmark::benchmark Qt6::Widgets)
  add_executable(bench_ports bench_ports.cpp)
  target_link_libraries(bench_ports PRIVATE passage_ui passage_core benchmark::benchmark Qt6::Widgets)
endif()

add_executable(bench_sweep bench_sweep.cpp ${PASSAGE_SYNTHETIC_FORECAST})
target_include_directories(bench_sweep PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(bench_sweep PRIVATE PASSAGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(bench_sweep PRIVATE passage_core benchmark::benchmark GDAL::GDAL)

add_executable(bench_land_edits bench_land_edits.cpp)
target_link_libraries(bench_land_edits PRIVATE passage_seaway passage_land benchmark::benchmark)
add_executable(bench_corridor bench_corridor.cpp)
target_link_libraries(bench_corridor PRIVATE passage_core benchmark::benchmark)
add_executable(bench_port_pairs bench_port_pairs.cpp)
target_compile_definitions(bench_port_pairs PRIVATE PASSAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(bench_port_pairs PRIVATE passage_core benchmark::benchmark)

add_executable(bench_forecast_probe bench_forecast_probe.cpp)
target_compile_definitions(bench_forecast_probe PRIVATE PASSAGE_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
target_link_libraries(bench_forecast_probe PRIVATE passage_core benchmark::benchmark)
# Batches (issue 15): in one process through BatchCache, and through passage-cli batch --shard.
add_executable(bench_batch bench_batch.cpp)
target_compile_definitions(bench_batch PRIVATE PASSAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           PASSAGE_BINARY_DIR="${CMAKE_BINARY_DIR}" PASSAGE_CLI_PATH="$<TARGET_FILE:passage-cli>")
target_link_libraries(bench_batch PRIVATE passage_core benchmark::benchmark)
add_dependencies(bench_batch passage-cli)
