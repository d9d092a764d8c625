// libFuzzer target: the STEP reader with tube finding and the exact seam (see Harness.hpp).
// It reads in-process (StepReadOptions::isolate = false, set in Harness.hpp's stepInput): an
// isolated read would run OCCT's parser in a forked child, outside libFuzzer's coverage, and turn
// its crashes and hangs into errors instead of findings.
#include <sanitizer/lsan_interface.h>

#include "Harness.hpp"

// OpenCASCADE's STEP controller allocates tables once per process that it never frees
// (IFSelect_Editor's arrays, about 3 KB): made here, before fuzzing, and not counted as leaks.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static const char step[] =
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
      "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\n"
      "END-ISO-10303-21;\n";
  __lsan_disable();
  (void)weldcell::fuzz::stepInput(reinterpret_cast<const std::uint8_t*>(step), sizeof step - 1);
  __lsan_enable();
  return 0;
}

// OpenCASCADE 7.6's STEP parser leaks what it read of some damaged files (found by this target:
// Interface_UndefinedContent of an unknown record, the arrays of StepGeom_Direction, ... with
// the entities around them): OCCT's leaks, not ours, so LeakSanitizer leaves out allocations
// made inside its data-exchange libraries. OCCT is built without frame pointers, so the stacks of
// some of its allocations end in its allocator (Standard_MMgrRaw): left out too. Our code keeps
// every OCCT object it makes in a handle; its own allocations go through operator new outside
// those libraries and stay checked (but for our message printer, which OCCT calls).
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libTKXSBase.so\nleak:libTKSTEP.so\nleak:libTKSTEPBase.so\nleak:libTKSTEPAttr.so\n"
         "leak:libTKSTEP209.so\nleak:Standard_MMgrRaw::Allocate\nleak:Standard_MMgrRaw::Reallocate\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!weldcell::fuzz::stepInput(data, size)) __builtin_trap();  // a promise of the reader is broken
  return 0;
}
