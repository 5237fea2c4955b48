# Packaging: `cpack` (or `cmake --build <dir> --target package`) builds
# passage_<version>_<arch>.deb with both programs, the desktop entry, the
# icon, the AppStream metadata and the runtime data in resources/.
#
# The programs look for their data at the path compiled into passage_core
# (PASSAGE_INSTALL_DATADIR, from CMAKE_INSTALL_PREFIX), so the package is laid
# out under that same prefix rather than CPack's /usr default: otherwise the
# installed planner would look in /usr/local/share/passage while the package
# put its data in /usr/share/passage. Configure a release for Debian with
# -DCMAKE_INSTALL_PREFIX=/usr.

# Runtime data, read from disk by core (land/) and shipped with the licence
# and source notes of each data set (SOURCE.md, LICENSE*). Screenshots are
# for the README only; the icon goes to the icon theme below.
install(DIRECTORY "${PASSAGE_RESOURCE_DIR}/"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/passage"
        PATTERN "screenshots" EXCLUDE
        PATTERN "icons" EXCLUDE
        PATTERN ".*" EXCLUDE
        PATTERN "*.qrc" EXCLUDE)

if(PASSAGE_BUILD_GUI)
  install(FILES passage.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
  install(FILES io.passage.Passage.metainfo.xml DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
  install(FILES "${PASSAGE_RESOURCE_DIR}/icons/passage.svg"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
endif()

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "passage")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "passage maintainers")
set(CPACK_PACKAGE_CONTACT "passage maintainers <maintainers@users.noreply.passage.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "Passage finds the route and engine speed that use the least fuel for a
voyage within a time limit, taking account of wind, waves and currents.
It compares several routing strategies, shows them on a map with the
Beaufort field, currents and the great circle, and exports routes as RTZ,
GPX, GeoJSON, KML and CSV.

This package contains the desktop planner (passage), the command-line
planner (passage-cli) and the Natural Earth land polygons they check
routes against.")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
# dpkg-shlibdeps finds the libraries the programs link (Qt, GDAL, PROJ,
# libxml2, libstdc++). It cannot see what is loaded at run time or read as
# data, which is listed here:
#   qt6-qpa-plugins    Qt's xcb platform plugin; without it the window cannot open
#   libqt6svg6         the SVG icon engine and image plugin for the window icon
#   fonts-dejavu-core  a system font for fontconfig (the map uses its bundled copy)
#   gdal-data, proj-data  coordinate system tables GDAL and PROJ read at run time
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, gdal-data, proj-data")
if(PASSAGE_BUILD_GUI)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libqt6svg6, qt6-qpa-plugins")
endif()

# The source package is not how passage is distributed; keep build trees and
# git out of it in case someone runs `package_source`.
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/" "/out/")

# Warns at cpack time (not at every configure) when the package would not
# install under /usr, as Debian packages should.
set(CPACK_PROJECT_CONFIG_FILE "${CMAKE_CURRENT_SOURCE_DIR}/CPackProjectConfig.cmake")

include(CPack)
