// The registration quality bar on the bundled demo cell (K joint on saddles, two Kinect-like
// sensors): the real workpiece offset by the paper's 200 mm in x (both ways) and by the sweep's
// extremes (600 mm along each axis both ways, but up only; 18 and 180 deg of yaw; 1 m in +x and
// -y) is found from no initial guess to 2 mm and 0.5 deg. Through `weldcell-cli sweep`, as a user runs it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

struct Offset {
  const char* name;
  const char* axis;
  const char* max;
};

class SweepDemoCell : public ::testing::TestWithParam<Offset> {};

/// Runs `weldcell-cli sweep` on the demo cell with `args` and checks every row: converged,
/// within 2 mm and 0.5 deg of the truth; `rows` of them.
void expectEveryRowFound(const std::vector<std::string>& args, std::size_t rows) {
  TempDir dir;
  std::vector<std::string> cmd{"sweep", (sourceDir() / "projects/tky-demo/tky-demo.wcell").string()};
  cmd.insert(cmd.end(), args.begin(), args.end());
  cmd.insert(cmd.end(), {"--csv", (dir / "sweep.csv").string(), "--json"});
  const auto r = runCli(cmd);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), rows);
  for (const auto& row : j["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>()) << row.dump();
    EXPECT_LE(row["translation_error"].get<double>(), 0.002) << row.dump();
    EXPECT_LE(row["rotation_error_deg"].get<double>(), 0.5) << row.dump();
  }
}

TEST_P(SweepDemoCell, FindsTheWorkpieceTo2mmAndHalfADegree) {
  expectEveryRowFound({"--axis", GetParam().axis, "--max", GetParam().max, "--steps", "2"}, 2);
}

TEST(SweepDemoCellNearBasin, ThePartTurnedByNinetyDegreesIsFoundNotTwentyMillimetresBeside) {
  // Seed 7 at -90 deg of yaw: ICP settled in a near basin 22 mm / 2.1 deg off (a turn about the
  // chord) until the final stage also started from the best turned about the part's long axis.
  expectEveryRowFound({"--axis", "yaw", "--max", "-90", "--steps", "4", "--seed", "7"}, 4);
}

TEST(SweepDemoCellTurnedRound, ThePartIsFoundTheRightWayRound) {
  // Seed 99, 600 mm up: every refined pose had the braces swapped (the part turned by 180 deg
  // about the vertical, 73 % inliers) until the final stage also started from the best turned
  // round; seed 5 at -60 and -90 deg of yaw: a pose turned over about a horizontal axis, braces
  // down into the bench, won the coarse ranking until poses tilted from upright were dropped.
  expectEveryRowFound({"--axis", "z", "--max", "0.6", "--steps", "4", "--seed", "99"}, 4);
  expectEveryRowFound({"--axis", "yaw", "--max", "-90", "--steps", "4", "--seed", "5"}, 4);
}

INSTANTIATE_TEST_SUITE_P(
    Extremes, SweepDemoCell,
    ::testing::Values(Offset{"x200mm", "x", "0.2"}, Offset{"xMinus200mm", "x", "-0.2"}, Offset{"x600mm", "x", "0.6"},
                      // -600 mm in x puts the part beside the robot's pedestal, which the sensors see
                      // (21 mm / 2.3 deg off before the upright check and the half-turn start)
                      Offset{"xMinus600mm", "x", "-0.6"}, Offset{"y600mm", "y", "0.6"},
                      Offset{"yMinus600mm", "y", "-0.6"}, Offset{"z600mm", "z", "0.6"}, Offset{"yaw18deg", "yaw", "18"},
                      Offset{"yaw180deg", "yaw", "180"},
                      // and further, 1 m off the bench's centre (off its end in y) where both sensors
                      // still see it within 2.1 m; at y +1 m and x -1 m one sensor is 2.8 m away (the
                      // modelled noise sigma ~10 mm there): found to 1.3-2.4 mm over four seeds, README
                      Offset{"x1m", "x", "1.0"}, Offset{"yMinus1m", "y", "-1.0"}),
    [](const ::testing::TestParamInfo<Offset>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace weldcell::test
