cmake_minimum_required(VERSION 3.24)
project(WeldCell VERSION 0.1.0
        DESCRIPTION "Offline programming for robotic welding of tubular TKY joints"
        LANGUAGES C CXX)  # C: Debian's VTK/PCL configs need MPI's C component

option(WELDCELL_BUILD_GUI "Build the Qt6/VTK application and widgets" ON)
option(WELDCELL_BUILD_TESTS "Build the test suite" ON)
option(WELDCELL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(WELDCELL_WERROR "Treat warnings as errors" OFF)
option(WELDCELL_PCH "Precompiled headers (the ci and asan presets; see cmake/WeldcellConfigureTarget.cmake)" OFF)
option(WELDCELL_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
set(WELDCELL_SANITIZER "" CACHE STRING "Sanitizers for every target: '', 'address;undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(WeldcellConfigureTarget)
include(WeldcellDependencies)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

if(WELDCELL_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(app)
if(WELDCELL_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(translations)
endif()
add_subdirectory(packaging)  # cmake --install: the binaries and their data; the build tree's share/weldcell
if(WELDCELL_BUILD_TESTS OR WELDCELL_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)  # assimp as the mesh readers' reference
endif()
if(WELDCELL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(WELDCELL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(WELDCELL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WELDCELL_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset")
  endif()
  add_subdirectory(fuzz)
endif()
include(WeldcellPackage)  # CPack: the .deb
