# Google Benchmark programs: built by default, not run by CI as timed tests.
find_package(benchmark REQUIRED)
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE passage_core benchmark::benchmark)
