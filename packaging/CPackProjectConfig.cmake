# Read by cpack (CPACK_PROJECT_CONFIG_FILE) once per generator.
if(CPACK_GENERATOR STREQUAL "DEB" AND NOT CPACK_PACKAGING_INSTALL_PREFIX STREQUAL "/usr")
  message(WARNING
    "passage: this .deb installs under ${CPACK_PACKAGING_INSTALL_PREFIX}, the prefix the build "
    "was configured with and where the programs look for their data. A Debian package should "
    "install under /usr: configure with -DCMAKE_INSTALL_PREFIX=/usr.")
endif()
