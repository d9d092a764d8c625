# Thin composition roots: weldcell-cli (headless) and weldcell (GUI).
# One file per subcommand in cli/commands/ (each registers itself); the helpers they share in cli/.
# No source or build path is compiled in: the data (robots, the demo cell) is looked up from the
# binary's folder, common/DataPaths; packaging/ installs them.
file(GLOB WELDCELL_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/commands/*.cpp)
add_executable(weldcell-cli cli/main.cpp cli/CliOptions.cpp cli/PerceptionCell.cpp cli/ProgramSummary.cpp ${WELDCELL_CLI_COMMANDS})
weldcell_configure_target(weldcell-cli)
weldcell_precompile_headers(weldcell-cli <CLI/CLI.hpp> <nlohmann/json.hpp>)
target_include_directories(weldcell-cli PRIVATE cli)
target_link_libraries(weldcell-cli PRIVATE weldcell_core CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(weldcell-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
  # Every command includes CLI11 (header-only, ~5 s of code per file at -O2, ~50 s under ASan):
  # batches of commands share one copy. Each command's file-local names sit in its own namespace.
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)

if(WELDCELL_BUILD_GUI)
  add_executable(weldcell gui/main.cpp)
  weldcell_configure_target(weldcell)
  target_link_libraries(weldcell PRIVATE weldcell_widgets)
  set_target_properties(weldcell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

# Every WeldCell binary must link Qt6 only: Debian's VTK Qt module and pcl_visualization
# are Qt5, and a Qt5 library in the process crashes at start. Checked after each link.
foreach(t weldcell-cli weldcell)
  if(TARGET ${t})
    add_custom_command(TARGET ${t} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${t}> -P ${PROJECT_SOURCE_DIR}/cmake/CheckNoQt5.cmake
      VERBATIM)
  endif()
endforeach()
