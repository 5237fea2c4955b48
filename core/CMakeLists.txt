# passage_core: the routing engine. No Qt here (tests/test_core_no_qt checks it).
file(GLOB_RECURSE PASSAGE_CORE_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(passage_core STATIC ${PASSAGE_CORE_SOURCES})
add_library(passage::core ALIAS passage_core)
target_include_directories(passage_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(passage_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE GDAL::GDAL PROJ::proj Threads::Threads)
target_compile_definitions(passage_core PRIVATE
  PASSAGE_SOURCE_RESOURCE_DIR="${PASSAGE_RESOURCE_DIR}"
  PASSAGE_INSTALL_RESOURCE_DIR="${PASSAGE_INSTALL_DATADIR}"
  PASSAGE_VERSION="${PROJECT_VERSION}")
set_target_properties(passage_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Route files (core/routefiles): RTZ, GPX and KML are written and read with libxml2.
find_package(LibXml2 REQUIRED)
target_link_libraries(passage_core PRIVATE LibXml2::LibXml2)
