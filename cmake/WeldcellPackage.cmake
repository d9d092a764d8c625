# CPack: `cmake --build build/package --target package` (or `make package`) makes the Debian
# package weldcell_<version>_<arch>.deb of what packaging/CMakeLists.txt installs, into /usr.
# Its Depends come from dpkg-shlibdeps (dpkg-dev): every shared library the binaries link,
# OpenCASCADE's too once linked.
# The package preset (CMakePresets.json) is the release build without tests and benchmarks.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME weldcell)
set(CPACK_PACKAGE_VENDOR "The WeldCell developers")
set(CPACK_PACKAGE_CONTACT "WeldCell maintainers <maintainers@users.noreply.weldcell.example>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "offline programming for robotic welding of tubular T, Y and K joints")
set(CPACK_PACKAGE_INSTALL_DIRECTORY weldcell)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # weldcell_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CPACK_PACKAGE_CONTACT})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The extended description: each line after the summary starts with a space (CPack adds it).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}
WeldCell maps the real workpiece onto its CAD model from RGB-D clouds, derives
torch goals from the joint's seam, plans collision-free transitions between weld
sections for a 6-axis ABB-class arm and exports the checked weld program to the
controller (ABB RAPID), CSV and JSON.
.
This package holds the Qt6/VTK workbench (weldcell), the headless weldcell-cli,
the bundled ABB IRB 2600-class robot, a swan-neck torch and the TKY demo cell.")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Nothing to add by hand: Qt's xcb platform and GLX plugins, which the GUI loads with dlopen, are
# in libqt6gui6 (not qt6-qpa-plugins, which holds vnc and tuio), a dependency shlibdeps finds.
# Loaded when there, not needed: Qt's own strings in German, the SVG icon plugin (the window's
# icon; the PNG does without), Xcursor's cursor themes (seen with LD_DEBUG=files).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, libqt6svg6, libxcursor1")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb, xauth")                # screenshots without a display
# `package_source`: the sources as a tarball, without the build trees and Git's folder
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\.git/" "/\\.git$" "/build/" "/build-[^/]*/" "/\\.cache/" "~$")
include(CPack)
