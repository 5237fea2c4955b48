# One test executable per area; each area is a folder with its own
# CMakeLists.txt that calls passage_add_test().
find_package(GTest REQUIRED)
include(GoogleTest)

set(PASSAGE_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(PASSAGE_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data")

# passage_add_test(NAME <name> SOURCES <files...> [LIBS <libs...>] [GUI])
function(passage_add_test)
  cmake_parse_arguments(T "GUI" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE passage_core GTest::gtest GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE
    PASSAGE_TEST_DATA_DIR="${PASSAGE_TEST_DATA_DIR}"
    PASSAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PASSAGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(props "")
  if(T_GUI)
    set(props PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 ${props})
endfunction()

file(GLOB PASSAGE_TEST_AREAS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(area_file IN LISTS PASSAGE_TEST_AREAS)
  get_filename_component(area_dir "${area_file}" DIRECTORY)
  get_filename_component(area "${area_dir}" NAME)
  if(area STREQUAL "ui" AND NOT PASSAGE_BUILD_GUI)
    continue()
  endif()
  if(area STREQUAL "bench" AND NOT PASSAGE_BUILD_BENCH)
    continue()
  endif()
  add_subdirectory("${area_dir}")
endforeach()
