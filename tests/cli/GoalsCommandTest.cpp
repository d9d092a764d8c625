// weldcell-cli goals: every goal with all IK solutions, limit flags; bad projects fail.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

TEST(GoalsCommandTest, EveryDemoGoalIsReachableWithinLimits) {
  const auto r = runCli({"goals", demoCellFile().string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "abb_irb2600");
  EXPECT_EQ(j["collisions_checked"], true);
  ASSERT_EQ(j["goals"].size(), 8u);
  for (const auto& g : j["goals"]) {
    EXPECT_TRUE(g["reachable"].get<bool>()) << g.dump();
    const int chosen = g["chosen"].get<int>();
    ASSERT_GE(chosen, 0);
    const auto& s = g["solutions"][static_cast<std::size_t>(chosen)];
    EXPECT_TRUE(s["within_limits"].get<bool>());
    EXPECT_EQ(s["collision_free"], true) << g["name"];
    ASSERT_EQ(s["joints_deg"].size(), 6u);
    // Degrees, within the IRB 2600 ranges (joint 2: -95..155, joint 3: -180..75).
    EXPECT_GE(s["joints_deg"][1].get<double>(), -95.0 - 1e-6);
    EXPECT_LE(s["joints_deg"][2].get<double>(), 75.0 + 1e-6);
    EXPECT_EQ(g["quaternion"].size(), 4u);
    EXPECT_TRUE(g.contains("source"));
  }
}

TEST(GoalsCommandTest, NoCollisionsLeavesTheFlagOpen) {
  const auto r = runCli({"goals", demoCellFile().string(), "--json", "--no-collisions"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["collisions_checked"], false);
  for (const auto& g : j["goals"]) {
    EXPECT_TRUE(g["reachable"].get<bool>()) << g.dump();
    for (const auto& s : g["solutions"]) EXPECT_TRUE(s["collision_free"].is_null());
  }
}

TEST(GoalsCommandTest, TextListsSolutionsAndASummary) {
  const auto r = runCli({"goals", demoCellFile().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("b0_crown_heel: reachable"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("within limits, collision-free"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("8 of 8 goals reachable"), std::string::npos) << r.out;
}

TEST(GoalsCommandTest, FromSectionsGivesTheSameGoalsAsTheDemoCell) {
  const auto a = runCli({"goals", demoCellFile().string(), "--json"});
  const auto b = runCli({"goals", demoCellFile().string(), "--json", "--from-sections"});
  ASSERT_EQ(a.exitCode, 0);
  ASSERT_EQ(b.exitCode, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out);
  const auto jb = nlohmann::json::parse(b.out);
  ASSERT_EQ(ja["goals"].size(), jb["goals"].size());
  for (std::size_t i = 0; i < ja["goals"].size(); ++i) {
    EXPECT_EQ(ja["goals"][i]["name"], jb["goals"][i]["name"]);
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(ja["goals"][i]["position"][k].get<double>(), jb["goals"][i]["position"][k].get<double>(), 1e-8);
  }
}

TEST(GoalsCommandTest, MissingProjectFailsNamingTheFile) {
  const auto r = runCli({"goals", "/no/such/cell.wcell", "--json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("/no/such/cell.wcell"), std::string::npos) << r.err;
}

TEST(GoalsCommandTest, FutureVersionFailsNamingTheFile) {
  TempDir dir;
  const auto file = dir / "future.wcell";
  std::ofstream(file) << R"({"format": "weldcell-project", "version": 9})";
  const auto r = runCli({"goals", file.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(file.string() + ": written by a newer WeldCell (version 9)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace weldcell::test
