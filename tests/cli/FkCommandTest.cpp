// weldcell-cli fk as a user runs it: the bundled robot's pose, JSON, bad joints.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

TEST(FkCommandTest, PrintsTheTipPoseAsJson) {
  const auto r = runCli({"fk", "--robot", irb2600Urdf(), "--joints", "0,90,0,0,0,0", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["link"], "tool0");
  EXPECT_NEAR(j["position"][0].get<double>(), 0.965, 1e-9);
  EXPECT_NEAR(j["position"][1].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["position"][2].get<double>(), -0.435, 1e-9);
  // tool z points down: a half turn about y, w = 0 up to sign
  EXPECT_NEAR(std::abs(j["quaternion"][2].get<double>()), 1.0, 1e-9);
}

TEST(FkCommandTest, OtherLinkAndTextOutput) {
  const auto r = runCli({"fk", "--robot", irb2600Urdf(), "--link", "link_3", "--joints", "0,0,0,0,0,0", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["link"], "link_3");
  EXPECT_NEAR(j["position"][0].get<double>(), 0.15, 1e-12);
  EXPECT_NEAR(j["position"][2].get<double>(), 1.145, 1e-12);
  const auto t = runCli({"fk", "--robot", irb2600Urdf(), "--joints", "0,0,0,0,0,0"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  EXPECT_NE(t.out.find("1.03"), std::string::npos) << t.out;
}

TEST(FkCommandTest, BadJointsNameTheJoint) {
  struct Case {
    std::string joints, expected;
  };
  for (const Case& c : {Case{"0,0,0,0,0", "has 6 joints"}, Case{"0,0,nan,0,0,0", "joint 'joint_3'"},
                        Case{"0,0,0,0,130,0", "joint 'joint_5' = 130 deg is outside its limits"},
                        Case{"0,x,0,0,0,0", "joint 'joint_2'"}}) {
    const auto r = runCli({"fk", "--robot", irb2600Urdf(), "--joints", c.joints});
    EXPECT_EQ(r.exitCode, 1) << c.joints;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.joints << ": " << r.err;
  }
}

TEST(FkCommandTest, BadRobotFileAndLink) {
  const auto missing = runCli({"fk", "--robot", "/no/such/robot.urdf", "--joints", "0"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("/no/such/robot.urdf"), std::string::npos) << missing.err;
  const auto link = runCli({"fk", "--robot", irb2600Urdf(), "--link", "nope", "--joints", "0,0,0,0,0,0"});
  EXPECT_EQ(link.exitCode, 1);
  EXPECT_NE(link.err.find("'nope' not found"), std::string::npos) << link.err;
}

TEST(FkCommandTest, MalformedUrdfGivesOneErrorLine) {
  TempDir dir;
  const auto path = dir / "broken.urdf";
  std::ofstream(path) << "<robot name='x'><link name='a'>";
  const auto r = runCli({"fk", "--robot", path.string(), "--joints", "0"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(path.string() + ": malformed URDF"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // urdfdom's own logging stays quiet
}

TEST(FkCommandTest, AUrdfWithoutJointsNamesTheFile) {
  // a fixed-only robot (a table): fk and ik have no chain to work on; the error names the URDF
  TempDir dir;
  const auto path = dir / "table.urdf";
  std::ofstream(path) << "<robot name='table'><link name='top'/><link name='leg'/>"
                         "<joint name='fix' type='fixed'><parent link='top'/><child link='leg'/></joint></robot>";
  for (const char* cmd : {"fk", "ik"}) {
    std::vector<std::string> args{cmd, "--robot", path.string()};
    if (std::string(cmd) == "fk") args.insert(args.end(), {"--joints", "0"});
    else args.insert(args.end(), {"--pose", "0.5,0,0.5,1,0,0,0"});
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 1) << cmd;
    EXPECT_NE(r.err.find(path.string() + ": robot 'table' has no movable joint"), std::string::npos) << cmd << ": " << r.err;
  }
}

TEST(FkCommandTest, RealUrdfWithPackagePath) {
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto urdf = sharedDataDir() / "robots/ros-industrial_abb/abb_irb2400_support/urdf/irb2400.urdf";
  if (!std::filesystem::exists(urdf)) GTEST_SKIP();
  const auto r = runCli({"fk", "--robot", urdf.string(), "--package-path", (sharedDataDir() / "robots/ros-industrial_abb").string(),
                         "--joints", "0,0,0,0,0,0", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["position"][0].get<double>(), 0.1 + 0.258 + 0.497 + 0.085, 1e-9);
  EXPECT_NEAR(j["position"][2].get<double>(), 0.615 + 0.705 + 0.135, 1e-9);
}

}  // namespace
}  // namespace weldcell::test
