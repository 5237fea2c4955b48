cmake_minimum_required(VERSION 3.25)
project(passage VERSION 0.1.0
        DESCRIPTION "Weather-routing passage planner for ships"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PASSAGE_BUILD_GUI "Build the Qt6 desktop planner" ON)
option(PASSAGE_BUILD_TESTS "Build the tests" ON)
option(PASSAGE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PASSAGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PASSAGE_BUILD_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; preset fuzz)" OFF)

if(PASSAGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PASSAGE_BUILD_FUZZ)
  # Coverage for libFuzzer in every library; the harnesses link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
set(PASSAGE_RESOURCE_DIR "${CMAKE_SOURCE_DIR}/resources")
set(PASSAGE_INSTALL_DATADIR "${CMAKE_INSTALL_FULL_DATADIR}/passage")

find_package(GDAL CONFIG REQUIRED)
find_package(PROJ CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
if(PASSAGE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Concurrent Svg Test)
  qt_standard_project_setup()
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(PASSAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PASSAGE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
