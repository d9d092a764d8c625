# weldcell_add_gtest(NAME SOURCES ... LABELS ... [LIBS ...])
# One executable per module, tests discovered by gtest_discover_tests.
# Compiled as unity builds (as the CLI is): each batch of test files shares one parse and one
# instantiation of GoogleTest and Eigen, most of a test file's compile time. So a test file's
# file-local names must not clash with another's of the same binary: shared helpers live in
# tests/support/ or the module's fixture header.
function(weldcell_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  list(LENGTH ARG_LABELS _nlabels)
  if(NOT _nlabels EQUAL 1)
    # gtest_discover_tests (CMake 3.25) flattens a list in PROPERTIES: "LABELS core slow"
    # would label the tests "core" and set a property named "slow".
    message(FATAL_ERROR "weldcell_add_gtest(${name}): give exactly one label (core, slow or widgets)")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  weldcell_configure_target(${name})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    WELDCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WELDCELL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

file(GLOB _core_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(d IN LISTS _core_dirs)
  get_filename_component(_module ${d} NAME)
  if(EXISTS ${d}/CMakeLists.txt AND TARGET weldcell_${_module})
    add_subdirectory(${d})
  endif()
endforeach()

add_subdirectory(fuzz)
add_subdirectory(cli)
if(WELDCELL_BUILD_GUI)
  add_subdirectory(widgets)
endif()
