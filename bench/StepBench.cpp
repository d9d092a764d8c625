// STEP in: read + tessellate + tube and joint finding per file, and the exact seam (OCCT section).
// Files: the committed seeds tests/data/step/ (written by OpenCASCADE, see StepReaderTest).
#include <benchmark/benchmark.h>

#include <string>

#include "geometry/StepReader.hpp"
#include "geometry/StepSeam.hpp"

namespace {

using namespace weldcell::geometry;

const char* const kFiles[] = {"t-joint.step", "y30-joint-mm.step", "k-joint-ap203.step",
                              "t-assembly-with-box.step", "t-joint.igs"};

std::string stepFile(std::int64_t i) {
  return std::string(WELDCELL_SOURCE_DIR) + "/tests/data/step/" + kFiles[static_cast<std::size_t>(i)];
}

void BM_StepRead(benchmark::State& state) {
  const std::string path = stepFile(state.range(0));
  StepReadOptions options;
  options.chordTolerance = static_cast<double>(state.range(1)) * 1e-6;
  options.readIges = true;
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto part = readStep(path, options);
    if (!part.ok() || !part->joint.ok()) {
      state.SkipWithError(part.ok() ? part->joint.error().message.c_str() : part.error().message.c_str());
      break;
    }
    triangles = part->mesh.triangleCount();
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetLabel(kFiles[static_cast<std::size_t>(state.range(0))]);
}
BENCHMARK(BM_StepRead)->ArgsProduct({{0, 1, 2, 3, 4}, {250, 50}})->Unit(benchmark::kMillisecond);

void BM_StepSeam(benchmark::State& state) {
  auto part = readStep(stepFile(2));
  if (!part.ok() || !part->joint.ok()) {
    state.SkipWithError("the K joint seed did not load");
    return;
  }
  const int count = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(stepSeam(*part->joint, 0, count));
}
BENCHMARK(BM_StepSeam)->Arg(96)->Arg(720)->Unit(benchmark::kMillisecond);

}  // namespace
