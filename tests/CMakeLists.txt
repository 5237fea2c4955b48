# The tests mirror the sources: tests/core/<folder> for core/<folder>,
# tests/ui/<folder> for ui/<folder>, tests/app for the command line; one
# executable per folder, files named test_<what>.cpp. Shared helpers are in
# tests/support, data under tests/data.
find_package(GTest REQUIRED)
include(GoogleTest)

set(PASSAGE_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(PASSAGE_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data")

# passage_add_test(NAME <name> SOURCES <files...> [LIBS <libs...>] [GUI])
# Every test may run the command line as a user would (PASSAGE_CLI_PATH).
function(passage_add_test)
  cmake_parse_arguments(T "GUI" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE passage_core GTest::gtest GTest::gtest_main ${T_LIBS})
  target_include_directories(${T_NAME} PRIVATE "${CMAKE_SOURCE_DIR}/tests")
  target_compile_definitions(${T_NAME} PRIVATE
    PASSAGE_TEST_DATA_DIR="${PASSAGE_TEST_DATA_DIR}"
    PASSAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PASSAGE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    PASSAGE_CLI_PATH="$<TARGET_FILE:passage-cli>")
  add_dependencies(${T_NAME} passage-cli)
  set(props "")
  if(T_GUI)
    set(props PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 ${props})
endfunction()

set(PASSAGE_SYNTHETIC_FORECAST "${CMAKE_CURRENT_SOURCE_DIR}/support/SyntheticForecast.cpp")

add_subdirectory(core)
add_subdirectory(app)
if(PASSAGE_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(PASSAGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)
