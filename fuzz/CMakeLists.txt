# libFuzzer targets, one per loader entry point (clang, the `fuzz` preset). Seed corpus and
# runs: scripts/fuzz. Crashes they find become files in tests/data/fuzz/<target>/, run as
# ordinary tests through the same loaders (tests/core/common/FuzzRegressionTest.cpp).
function(weldcell_add_fuzzer name source)
  add_executable(${name} ${source})
  weldcell_configure_target(${name})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

weldcell_add_fuzzer(fuzz_cloud FuzzCloud.cpp weldcell_project weldcell_export)
weldcell_add_fuzzer(fuzz_urdf FuzzUrdf.cpp weldcell_project weldcell_export)
weldcell_add_fuzzer(fuzz_project FuzzProject.cpp weldcell_project weldcell_export)
weldcell_add_fuzzer(fuzz_trajectory FuzzTrajectory.cpp weldcell_project weldcell_export)
# fuzz_mesh and fuzz_step call geometry only (the other loaders of Harness.hpp are inline and
# unused there), so `scripts/fuzz fuzz_mesh fuzz_step` builds the geometry library alone.
weldcell_add_fuzzer(fuzz_mesh FuzzMesh.cpp weldcell_geometry)
weldcell_add_fuzzer(fuzz_step FuzzStep.cpp weldcell_geometry)
add_custom_target(fuzzers DEPENDS fuzz_mesh fuzz_cloud fuzz_urdf fuzz_project fuzz_trajectory fuzz_step)
