# Google Benchmark programs (not tests): make bench runs them all.
function(weldcell_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  weldcell_configure_target(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE WELDCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Bench.cpp)
foreach(src IN LISTS _bench_sources)
  get_filename_component(_n ${src} NAME_WE)
  string(REPLACE "Bench" "" _n ${_n})
  string(TOLOWER ${_n} _n)
  weldcell_add_benchmark(bench_${_n} SOURCES ${src} LIBS weldcell_core)
endforeach()
# bench_meshload compares geometry's own readers with assimp (geometry/detail/MeshReaders.hpp).
target_include_directories(bench_meshload PRIVATE ${PROJECT_SOURCE_DIR}/core/geometry/private)
