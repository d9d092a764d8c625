weldcell_add_gtest(weldcell_cli_tests
  SOURCES CliShellTest.cpp
  LABELS core
  LIBS weldcell_core nlohmann_json::nlohmann_json)
# The demo-cell registration sweeps run the whole pipeline dozens of times: labelled slow, they
# run once, in the main test run, not again under the sanitizers (whose run covers the same code
# through the register, capture and demo commands).
set(_cli_slow_tests SweepDemoCellCommandTest.cpp RegisterDemoCellCommandTest.cpp)
weldcell_add_gtest(weldcell_cli_slow_tests
  SOURCES ${_cli_slow_tests}
  LABELS slow
  TIMEOUT 600
  LIBS weldcell_core nlohmann_json::nlohmann_json)
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*CommandTest.cpp)
foreach(_slow IN LISTS _cli_slow_tests)
  list(FILTER _cli_tests EXCLUDE REGEX "/${_slow}$")
endforeach()
target_sources(weldcell_cli_tests PRIVATE ${_cli_tests})
foreach(t weldcell_cli_tests weldcell_cli_slow_tests)
  target_compile_definitions(${t} PRIVATE WELDCELL_CLI="$<TARGET_FILE:weldcell-cli>")
  add_dependencies(${t} weldcell-cli)
endforeach()

# The GUI's shell without a display: --help, --version and the no-display message.
if(WELDCELL_BUILD_GUI)
  weldcell_add_gtest(weldcell_gui_shell_tests
    SOURCES GuiShellTest.cpp
    LABELS widgets
    LIBS weldcell_common)
  target_compile_definitions(weldcell_gui_shell_tests PRIVATE WELDCELL_GUI="$<TARGET_FILE:weldcell>")
  add_dependencies(weldcell_gui_shell_tests weldcell)
endif()

# cmake --install of this build into a temporary prefix; the installed weldcell-cli, run from
# another folder, finds the demo cell and the robot in <prefix>/share/weldcell (InstallTest.cmake).
set(_gui OFF)
if(TARGET weldcell)
  set(_gui ON)
endif()
add_test(NAME cli.InstallTest.InstalledCliFindsItsDataFromAnotherFolder
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test/prefix
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test/work -DGUI=${_gui} -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake)
set_tests_properties(cli.InstallTest.InstalledCliFindsItsDataFromAnotherFolder PROPERTIES
  LABELS core TIMEOUT 120 ENVIRONMENT_MODIFICATION "WELDCELL_DATA_DIR=unset:")
