// libFuzzer target: the trajectory loader entry point (see Harness.hpp for what is checked).
#include "Harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!weldcell::fuzz::trajectoryInput(data, size)) __builtin_trap();  // a promise of the loader is broken
  return 0;
}
