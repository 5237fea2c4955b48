# libFuzzer harnesses, one per parser (configure preset "fuzz": clang++-14 with
# -fsanitize=fuzzer,address,undefined). tests/fuzz/run.sh runs each for a
# bounded time over the seed corpora; findings go to tests/data/fuzz/.
foreach(target voyage rtz rtzp gpx geojson kml csv forecast)
  add_executable(fuzz_${target} fuzz_${target}.cpp FuzzTargets.cpp FuzzTargets.h)
  target_link_libraries(fuzz_${target} PRIVATE passage_core GDAL::GDAL)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES AUTOMOC OFF)
endforeach()
