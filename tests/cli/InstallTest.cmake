# The installed programs find their data from their own folder, not the source or build tree:
# `cmake --install` of this build into a fresh prefix, then the installed weldcell-cli, run from an
# empty folder, opens the bundled demo cell and loads its robot from <prefix>/share/weldcell.
#   cmake -DBUILD_DIR=<build> -DPREFIX=<fresh prefix> -DWORK=<empty folder> [-DGUI=ON] -P InstallTest.cmake
foreach(v BUILD_DIR PREFIX WORK)
  if(NOT ${v})
    message(FATAL_ERROR "InstallTest: -D${v}= missing")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX} ${WORK})
file(MAKE_DIRECTORY ${WORK})

execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc}): ${err}")
endif()

set(expected bin/weldcell-cli
    share/weldcell/resources/robots/abb_irb2600/abb_irb2600.urdf
    share/weldcell/resources/robots/abb_irb2600/meshes/visual/link_6.stl
    share/weldcell/resources/tools/swan_neck_torch/swan_neck_torch.tool.json
    share/weldcell/projects/tky-demo/tky-demo.wcell
    share/man/man1/weldcell-cli.1.gz share/doc/weldcell/copyright)
if(GUI)
  list(APPEND expected bin/weldcell share/applications/weldcell.desktop share/mime/packages/weldcell.xml
       share/icons/hicolor/scalable/apps/weldcell.svg share/icons/hicolor/256x256/apps/weldcell.png
       share/man/man1/weldcell.1.gz)
endif()
foreach(f IN LISTS expected)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
file(GLOB_RECURSE generators ${PREFIX}/share/weldcell/*.py)
if(generators)
  message(FATAL_ERROR "the data's generator scripts were installed: ${generators}")
endif()

# From an empty folder, the data lookup left to the binary's folder (WELDCELL_DATA_DIR unset by ctest)
execute_process(COMMAND ${PREFIX}/bin/weldcell-cli info --json WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed weldcell-cli info failed (${rc}): ${err}")
endif()
string(JSON project GET "${out}" project)
string(JSON robot GET "${out}" robot name)
string(JSON joints LENGTH "${out}" robot joints)
string(JSON tool GET "${out}" tool name)
cmake_path(NORMAL_PATH PREFIX OUTPUT_VARIABLE prefix)
string(REGEX REPLACE "/$" "" prefix "${prefix}")
if(NOT project STREQUAL "${prefix}/share/weldcell/projects/tky-demo/tky-demo.wcell")
  message(FATAL_ERROR "installed weldcell-cli opened ${project}, not the installed demo cell under ${prefix}")
endif()
if(NOT robot STREQUAL "abb_irb2600" OR NOT joints EQUAL 6 OR NOT tool STREQUAL "swan_neck_torch")
  message(FATAL_ERROR "installed weldcell-cli info: robot '${robot}' with ${joints} joints, tool '${tool}'")
endif()
message(STATUS "installed into ${prefix}; weldcell-cli from ${WORK} opened ${project}: ${robot}, ${joints} joints, ${tool}")
file(REMOVE_RECURSE ${PREFIX} ${WORK})
