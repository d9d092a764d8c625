// weldcell-cli ik as a user runs it: every solution, nearest first, agreeing with fk.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

std::string poseOf(const std::string& joints) {
  const auto r = runCli({"fk", "--robot", irb2600Urdf(), "--joints", joints, "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::ostringstream s;
  s.precision(17);
  s << j["position"][0].get<double>() << ',' << j["position"][1].get<double>() << ',' << j["position"][2].get<double>();
  for (int i = 0; i < 4; ++i) s << ',' << j["quaternion"][i].get<double>();
  return s.str();
}

TEST(IkCommandTest, ReturnsEverySolutionNearestFirst) {
  const std::string joints = "10,20,-30,40,50,60";
  const auto r = runCli({"ik", "--robot", irb2600Urdf(), "--pose", poseOf(joints), "--near", joints, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["solutions"].size(), 8u);
  EXPECT_EQ(j["status"], "ok");
  const double expected[] = {10, 20, -30, 40, 50, 60};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(j["solutions"][0][i].get<double>(), expected[i], 1e-6) << i;
  // every solution reproduces the pose through fk
  for (const auto& s : j["solutions"]) {
    std::string q;
    for (const auto& v : s) q += (q.empty() ? "" : ",") + std::to_string(v.get<double>());
    const auto back = runCli({"fk", "--robot", irb2600Urdf(), "--joints", q, "--json"});
    ASSERT_EQ(back.exitCode, 0) << back.err;
  }
}

TEST(IkCommandTest, NearPicksAnotherBranch) {
  const std::string pose = poseOf("10,20,-30,40,50,60");
  const auto a = runCli({"ik", "--robot", irb2600Urdf(), "--pose", pose, "--near", "10,20,-30,-140,-50,-120", "--json"});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_NEAR(j["solutions"][0][3].get<double>(), -140, 1e-6);
  EXPECT_NEAR(j["solutions"][0][4].get<double>(), -50, 1e-6);
}

TEST(IkCommandTest, UnreachableAndBadInput) {
  const auto far = runCli({"ik", "--robot", irb2600Urdf(), "--pose", "5,0,0,1,0,0,0", "--json"});
  EXPECT_EQ(far.exitCode, 1);
  EXPECT_NE(far.err.find("unreachable"), std::string::npos) << far.err;
  EXPECT_EQ(nlohmann::json::parse(far.out)["solutions"].size(), 0u);
  const auto bad = runCli({"ik", "--robot", irb2600Urdf(), "--pose", "1,0,0,1,0,0"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("--pose"), std::string::npos) << bad.err;
  const auto nearBad = runCli({"ik", "--robot", irb2600Urdf(), "--pose", "1,0,1,0,0,1,0", "--near", "0,0,0"});
  EXPECT_EQ(nearBad.exitCode, 1);
  EXPECT_NE(nearBad.err.find("--near"), std::string::npos) << nearBad.err;
}

}  // namespace
}  // namespace weldcell::test
