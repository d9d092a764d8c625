# The installed layout (cmake --install, the .deb), FHS as GNUInstallDirs names it:
#   bin/weldcell-cli, bin/weldcell
#   share/weldcell/resources/   the robots (URDF, meshes, allowed-collision matrix) and the torch
#   share/weldcell/projects/    the demo cell, projects/tky-demo (its paths into ../../resources hold)
#   share/applications/weldcell.desktop, share/mime/packages/weldcell.xml (*.wcell)
#   share/icons/hicolor/{scalable,256x256}/apps/weldcell.{svg,png}
#   share/man/man1/weldcell.1.gz, weldcell-cli.1.gz, share/doc/weldcell/copyright
# The programs find share/weldcell from their own folder (core/common/DataPaths: <bindir>/../share/weldcell,
# WELDCELL_DATA_DIR overrides); no source or build path is compiled in. The GUI's translations are
# compiled into it (translations/: :/i18n/weldcell_<lang>.qm), so there is no .qm to install.
include(GNUInstallDirs)
set(WELDCELL_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/weldcell)
cmake_path(RELATIVE_PATH WELDCELL_INSTALL_DATADIR BASE_DIRECTORY ${CMAKE_INSTALL_BINDIR} OUTPUT_VARIABLE _data_from_bin)
if(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}"
   OR NOT _data_from_bin STREQUAL "../share/weldcell")
  message(FATAL_ERROR "The programs look for their data in <bindir>/../share/weldcell (common/DataPaths.hpp): "
                      "CMAKE_INSTALL_BINDIR (${CMAKE_INSTALL_BINDIR}) and CMAKE_INSTALL_DATADIR "
                      "(${CMAKE_INSTALL_DATADIR}) must stay bin and share under the prefix")
endif()

# The build tree has the same layout, so bin/weldcell-cli of a build finds its data as installed:
# <build>/share/weldcell/{resources,projects} link to the source tree's folders (edits show at once).
set(_build_data ${PROJECT_BINARY_DIR}/share/weldcell)
file(MAKE_DIRECTORY ${_build_data})
foreach(_d resources projects)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_d} ${_build_data}/${_d} SYMBOLIC)
endforeach()

install(TARGETS weldcell-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${WELDCELL_INSTALL_DATADIR}/resources
        PATTERN "*.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)  # make_meshes.py: the meshes' generator
install(DIRECTORY ${PROJECT_SOURCE_DIR}/projects/ DESTINATION ${WELDCELL_INSTALL_DATADIR}/projects
        PATTERN "*.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)  # make_tky_demo.py: the demo's generator
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/weldcell RENAME copyright)  # not DOCDIR: doc/WeldCell

set(_man_pages weldcell-cli)
if(TARGET weldcell)
  install(TARGETS weldcell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES weldcell.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES weldcell-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME weldcell.xml)
  install(FILES weldcell.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES weldcell-256.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps RENAME weldcell.png)
  list(APPEND _man_pages weldcell)
endif()
foreach(_m IN LISTS _man_pages)
  configure_file(${_m}.1 ${CMAKE_CURRENT_BINARY_DIR}/man/${_m}.1 @ONLY)
  file(ARCHIVE_CREATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/man/${_m}.1.gz PATHS ${CMAKE_CURRENT_BINARY_DIR}/man/${_m}.1
       FORMAT raw COMPRESSION GZip)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/${_m}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()
