# The .deb: built with cpack into a temporary directory and inspected with
# dpkg-deb. A shell test, not GoogleTest: it checks a package, not C++ code.
# It needs both programs, so it exists only when the GUI is built.
if(NOT PASSAGE_BUILD_GUI)
  return()
endif()

add_test(NAME packaging_deb
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh"
          "${CMAKE_CPACK_COMMAND}"
          "${CMAKE_BINARY_DIR}/CPackConfig.cmake"
          "${PROJECT_VERSION}"
          "${CMAKE_INSTALL_PREFIX}"
          "${PASSAGE_INSTALL_DATADIR}"
          "${PASSAGE_RESOURCE_DIR}")
set_tests_properties(packaging_deb PROPERTIES LABELS packaging TIMEOUT 600)
