# One place for the C++ standard, warnings and sanitizers of every WeldCell target.
function(weldcell_configure_target target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion>)
  if(WELDCELL_WERROR)
    # GCC 12's flow-sensitive warnings fire falsely inside Eigen/PCL templates (e.g. SSE loads
    # of Vector3f in PCL's ICP); they stay visible but do not fail the build.
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror -Wno-error=array-bounds
                           -Wno-error=stringop-overflow -Wno-error=maybe-uninitialized>)
  endif()
  if(WELDCELL_SANITIZER)
    string(REPLACE ";" "," _san "${WELDCELL_SANITIZER}")
    target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${_san})
    # Eigen switches to its hand-made aligned allocator under ASan (__SANITIZE_ADDRESS__), so
    # memory it allocates in our code would be freed by std::free in libraries built without ASan
    # (OMPL's ProjectionMatrix, PCL): keep Eigen's ABI the system's (ASan's malloc is 16-aligned).
    target_compile_definitions(${target} PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endfunction()

# Precompiled headers (WELDCELL_PCH; on in the ci and asan presets, which build from scratch):
# the std and Eigen headers nearly every file includes, whose parsing is about a third of a core
# file's compile time, plus a target's own heavy ones (CLI11, nlohmann/json, Qt). Only for
# targets of many translation units (the core modules, the CLI, the widgets): a test binary is
# one or two unity batches and a widget test one file, so a PCH of its own costs more than it
# saves (measured: 9 s per gtest binary, 14 s per widget test, on the ci preset).
# Off by default: ccache caches a compile that uses a PCH only with
# sloppiness=pch_defines,time_macros, and a developer's rebuilds live on ccache.
set(WELDCELL_PCH_COMMON <algorithm> <cmath> <filesystem> <functional> <map> <memory> <optional>
    <string> <utility> <variant> <vector> <Eigen/Core> <Eigen/Geometry>)
function(weldcell_precompile_headers target)
  if(WELDCELL_PCH)
    target_precompile_headers(${target} PRIVATE ${WELDCELL_PCH_COMMON} ${ARGN})
  endif()
endfunction()
