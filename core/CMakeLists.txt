# weldcell_core: C++20, no Qt, no VTK. One static library per module, in dependency
# order; weldcell_core links them all. Public headers expose std + Eigen only; the
# include root is this folder: #include "geometry/TriangleMesh.hpp".

# weldcell_add_module(NAME SOURCES ... [DEPENDS weldcell_x ...] [PRIVATE_LIBS ...])
function(weldcell_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_LIBS" ${ARGN})
  set(target weldcell_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(weldcell::${name} ALIAS ${target})
  weldcell_configure_target(${target})
  weldcell_precompile_headers(${target})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

configure_file(common/Version.hpp.in ${PROJECT_BINARY_DIR}/generated/common/Version.hpp @ONLY)

set(WELDCELL_CORE_MODULES common geometry kinematics perception collision planning weld export project)
# Developer aid while a module is being written: -DWELDCELL_SKIP_MODULES="planning;export"
set(WELDCELL_SKIP_MODULES "" CACHE STRING "Core modules not to build (development only)")
set(_present)
foreach(m IN LISTS WELDCELL_CORE_MODULES)
  if(m IN_LIST WELDCELL_SKIP_MODULES)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
    list(APPEND _present weldcell_${m})
  endif()
endforeach()

add_library(weldcell_core INTERFACE)
add_library(weldcell::core ALIAS weldcell_core)
target_link_libraries(weldcell_core INTERFACE ${_present})
