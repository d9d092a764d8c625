#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "PlanningCliFixture.hpp"

namespace weldcell::test {
namespace {

class BenchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    makePlanningCliCell(cell_);
    if (!cell_.ok) GTEST_SKIP() << cell_.problem;
  }
  PlanningCliCell cell_;
};

TEST_F(BenchCli, PlanningPrintsSolveAndTotalTimesPerPlanner) {
  const auto r = runCli({"bench", "planning", cell_.project.string(), "--goals", "g1,g2", "--seeds", "2",
                         "--planners", "RRTConnect,BiTRRT", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["transitions"], 2);
  ASSERT_EQ(j["planners"].size(), 2u);
  for (const auto& p : j["planners"]) {
    EXPECT_EQ(p["plans"], 4);
    EXPECT_EQ(p["solved"], 4);
    EXPECT_GT(p["solve"]["median_ms"].get<double>(), 0.0);
    EXPECT_GE(p["total"]["median_ms"].get<double>(), p["solve"]["median_ms"].get<double>());
  }
  EXPECT_EQ(j["planners"][0]["planner"], "RRTConnect");
}

TEST_F(BenchCli, PlanningRefusesAnUnreachableGoal) {
  const auto r = runCli({"bench", "planning", cell_.project.string(), "--goals", "g1,far", "--seeds", "1"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("goal 'far' has no IK solution"), std::string::npos) << r.err;
}

TEST_F(BenchCli, CollisionPrintsChecksPerSecond) {
  const auto r = runCli({"bench", "collision", cell_.project.string(), "--states", "2000", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["uniform"]["checks_per_s"].get<double>(), 0.0);
  EXPECT_GT(j["near_goals"]["valid_fraction"].get<double>(), 0.0);
  EXPECT_LT(j["uniform"]["valid_fraction"].get<double>(), 1.0);  // some random states collide
}

TEST_F(BenchCli, BenchNeedsAKind) {
  EXPECT_EQ(runCli({"bench", cell_.project.string()}).exitCode, 2);
}

TEST_F(BenchCli, AcmWritesTheRobotsMatrixWithItsFingerprint) {
  const auto urdf = (sourceDir() / "resources/robots/abb_irb2600/abb_irb2600.urdf").string();
  const auto out = (cell_.dir / "arm.acm.json").string();
  const auto r = runCli({"acm", urdf, "--out", out, "--samples", "300", "--seed", "4"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("adjacent"), std::string::npos) << r.out;
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  const auto j = nlohmann::json::parse(s.str());
  EXPECT_EQ(j["format"], "weldcell-acm");
  EXPECT_EQ(j["robot"], "abb_irb2600");
  EXPECT_EQ(j["samples"], 300);
  EXPECT_EQ(j["robot_fingerprint"].get<std::string>().size(), 16u);
  // the bundled matrix was made for the same robot
  std::ifstream bundled(sourceDir() / "resources/robots/abb_irb2600/abb_irb2600.acm.json");
  ASSERT_TRUE(bundled.good());
  std::stringstream b;
  b << bundled.rdbuf();
  EXPECT_EQ(nlohmann::json::parse(b.str())["robot_fingerprint"], j["robot_fingerprint"]);
}

TEST_F(BenchCli, AcmNamesAMissingUrdf) {
  const auto r = runCli({"acm", (cell_.dir / "none.urdf").string(), "--out", (cell_.dir / "x.json").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("none.urdf"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace weldcell::test
