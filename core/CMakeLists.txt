# passage_core: the routing engine, one static library per folder. No Qt here
# (tests/core/test_layering checks it).
#
# Each folder sees only its own headers and those of the folders it links:
# a folder's include directory is a one-entry folder holding a link to it, so
# `#include "plan/Plan.h"` from grid/ does not compile (the layering probes in
# tests/core/CMakeLists.txt check that it fails, and that a downward include
# builds). The order, lowest first:
#   geo < util < ship, environment, land, ports < grid < sailing < search < strategy
#       < voyage < plan < batch, routefiles
set(PASSAGE_CORE_INCLUDE_ROOT "${CMAKE_CURRENT_BINARY_DIR}/include")

# passage_core_folder(<folder> [DEPS <folders...>] [PUBLIC_LIBS <libs...>] [PRIVATE_LIBS <libs...>])
function(passage_core_folder folder)
  cmake_parse_arguments(F "" "" "DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS
       "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h")
  set(target passage_${folder})
  add_library(${target} STATIC ${sources})
  set(include_dir "${PASSAGE_CORE_INCLUDE_ROOT}/${folder}")
  file(MAKE_DIRECTORY "${include_dir}")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/${folder}" "${include_dir}/${folder}" SYMBOLIC)
  target_include_directories(${target} PUBLIC "${include_dir}")
  set(deps "")
  foreach(dep IN LISTS F_DEPS)
    list(APPEND deps passage_${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC ${deps} ${F_PUBLIC_LIBS} PRIVATE ${F_PRIVATE_LIBS})
  target_compile_definitions(${target} PRIVATE
    PASSAGE_SOURCE_RESOURCE_DIR="${PASSAGE_RESOURCE_DIR}"
    PASSAGE_INSTALL_RESOURCE_DIR="${PASSAGE_INSTALL_DATADIR}"
    PASSAGE_VERSION="${PROJECT_VERSION}")
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

find_package(LibXml2 REQUIRED)
find_package(ZLIB REQUIRED)

passage_core_folder(geo         PRIVATE_LIBS PROJ::proj)
passage_core_folder(util        DEPS geo PUBLIC_LIBS nlohmann_json::nlohmann_json)
passage_core_folder(ship        DEPS geo util PUBLIC_LIBS Eigen3::Eigen nlohmann_json::nlohmann_json)
passage_core_folder(environment DEPS geo util PUBLIC_LIBS nlohmann_json::nlohmann_json PRIVATE_LIBS GDAL::GDAL)
target_compile_definitions(passage_environment PRIVATE
  PASSAGE_INSTALL_FORECAST_PROBE="${CMAKE_INSTALL_FULL_LIBEXECDIR}/passage/passage-forecast-probe"
  PASSAGE_BUILD_FORECAST_PROBE="$<TARGET_FILE:passage-forecast-probe>")
passage_core_folder(land        DEPS geo util PRIVATE_LIBS GDAL::GDAL)
passage_core_folder(ports       DEPS geo util PUBLIC_LIBS nlohmann_json::nlohmann_json)
passage_core_folder(seaway      DEPS land geo util PUBLIC_LIBS nlohmann_json::nlohmann_json)
passage_core_folder(grid        DEPS geo util)
passage_core_folder(sailing     DEPS environment ship geo util)
passage_core_folder(search      DEPS grid sailing geo util PRIVATE_LIBS Threads::Threads)
passage_core_folder(strategy    DEPS search sailing grid environment ship geo util)
passage_core_folder(voyage      DEPS strategy search sailing grid ports seaway land environment ship geo util
                                PUBLIC_LIBS nlohmann_json::nlohmann_json)
passage_core_folder(plan        DEPS voyage strategy search sailing grid seaway land environment ship geo util
                                PRIVATE_LIBS Threads::Threads)
passage_core_folder(batch       DEPS plan voyage strategy search sailing grid seaway land environment ship geo util
                                PUBLIC_LIBS nlohmann_json::nlohmann_json)
passage_core_folder(routefiles  DEPS plan strategy geo util PRIVATE_LIBS LibXml2::LibXml2 GDAL::GDAL ZLIB::ZLIB)

# Everything, for the front doors and the tests.
add_library(passage_core INTERFACE)
add_library(passage::core ALIAS passage_core)
target_link_libraries(passage_core INTERFACE passage_routefiles passage_batch passage_plan passage_seaway passage_ports)
