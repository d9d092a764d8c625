// libFuzzer target: WeldCell's own STL, OBJ and PLY readers through the mesh loader entry point,
// without COLLADA (assimp's, fuzz_mesh's too): see Harness.hpp.
#include "Harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!weldcell::fuzz::ownMeshInput(data, size)) __builtin_trap();  // a promise of the loader is broken
  return 0;
}
