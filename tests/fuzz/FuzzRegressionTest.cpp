// Replays the regression corpus tests/data/fuzz/<target>/ through the normal loaders with the
// checks of the fuzz targets (fuzz/Harness.hpp): inputs that once crashed, hung or broke a
// promise, plus hand-made hostile files. No clang or libFuzzer needed.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "Harness.hpp"
#include "TestData.hpp"

namespace weldcell::fuzz {
namespace {

struct Target {
  const char* name;
  std::function<bool(const std::uint8_t*, std::size_t)> run;
};

class FuzzRegression : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzRegression, EveryCorpusFileIsHandled) {
  const auto dir = test::sourceDir() / "tests/data/fuzz" / GetParam().name;
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() == ".md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    SCOPED_TRACE(e.path().string());
    EXPECT_TRUE(GetParam().run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++files;
  }
  EXPECT_GT(files, 0u) << "no regression files in " << dir;
}

INSTANTIATE_TEST_SUITE_P(Loaders, FuzzRegression,
                         ::testing::Values(Target{"fuzz_mesh", meshInput}, Target{"fuzz_cloud", cloudInput},
                                           Target{"fuzz_urdf", urdfInput}, Target{"fuzz_project", projectInput},
                                           Target{"fuzz_trajectory", trajectoryInput},
                                           Target{"fuzz_step", stepInput}),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace weldcell::fuzz
