// weldcell-cli info: the cell's contents as text and JSON; bad projects fail naming the file.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

TEST(InfoCommandTest, PrintsRobotJointsToolWorkpieceSensorsGoals) {
  const auto r = runCli({"info", demoCellFile().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* s : {"abb_irb2600", "joint_1", "joint_6", "-95.0", "155.0", "swan_neck_torch", "K joint",
                        "saddle_left_a", "sensor_front", "sensor_side", "512x424", "b0_crown_heel", "BiTRRT"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "' in:\n" << r.out;
}

TEST(InfoCommandTest, JsonHasJointLimitsInDegrees) {
  const auto r = runCli({"info", demoCellFile().string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"]["name"], "abb_irb2600");
  ASSERT_EQ(j["robot"]["joints"].size(), 6u);
  EXPECT_NEAR(j["robot"]["joints"][1]["lower_deg"].get<double>(), -95.0, 1e-6);
  EXPECT_NEAR(j["robot"]["joints"][2]["upper_deg"].get<double>(), 75.0, 1e-6);
  EXPECT_NEAR(j["robot"]["joints"][0]["velocity_deg_s"].get<double>(), 175.0, 1e-6);
  EXPECT_EQ(j["tool"]["name"], "swan_neck_torch");
  EXPECT_EQ(j["workpiece"]["tubular_joint"]["type"], "K");
  EXPECT_EQ(j["sensors"].size(), 2u);
  EXPECT_GE(j["fixtures"].size(), 2u);
  EXPECT_EQ(j["goals"].size(), 8u);
  EXPECT_EQ(j["home_deg"].size(), 6u);
}

TEST(InfoCommandTest, MissingProjectFailsNamingTheFile) {
  const auto r = runCli({"info", "/no/such/cell.wcell"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("/no/such/cell.wcell"), std::string::npos) << r.err;
}

TEST(InfoCommandTest, CorruptProjectFailsNamingTheFile) {
  TempDir dir;
  const auto file = dir / "broken.wcell";
  std::ofstream(file) << "{\"format\": \"weldcell-project\", \"version\": 2, \"robot\": {";
  const auto r = runCli({"info", file.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(file.string() + ": not valid JSON"), std::string::npos) << r.err;
}

TEST(InfoCommandTest, ProjectWhoseRobotIsMissingFailsNamingBoth) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  std::ofstream(file) << R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": "nowhere.urdf"},
                            "workpiece": {"tubular_joint": {"type": "Y"}}})";
  const auto r = runCli({"info", file.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(file.string() + ": robot.urdf: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nowhere.urdf"), std::string::npos) << r.err;
}

// Without a project, info shows the bundled demo cell, found from the binary's folder: the build
// tree's share/weldcell links to the sources' resources/ and projects/ (as installed, common/DataPaths).
TEST(InfoCommandTest, WithoutAProjectShowsTheBundledDemoCellFromTheDataFolder) {
  const auto r = runProgram(WELDCELL_CLI, {"info", "--json"}, "env -u WELDCELL_DATA_DIR");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::string project = j["project"].get<std::string>();
  const std::string tail = "share/weldcell/projects/tky-demo/tky-demo.wcell";
  ASSERT_GE(project.size(), tail.size()) << project;
  EXPECT_EQ(project.substr(project.size() - tail.size()), tail) << project;
  EXPECT_EQ(j["robot"]["name"], "abb_irb2600");
  EXPECT_EQ(j["tool"]["name"], "swan_neck_torch");
}

TEST(InfoCommandTest, TheDataFolderCanBeNamedInTheEnvironment) {
  const auto r =
      runProgram(WELDCELL_CLI, {"info", "--json"}, "env WELDCELL_DATA_DIR=" + shellQuote(sourceDir().string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["project"].get<std::string>(),
            (sourceDir() / "projects/tky-demo/tky-demo.wcell").lexically_normal().string());
}

TEST(InfoCommandTest, ADataFolderWithoutResourcesIsNamedInTheError) {
  TempDir dir;
  const auto r = runProgram(WELDCELL_CLI, {"info"}, "env WELDCELL_DATA_DIR=" + shellQuote(dir.path().string()));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("WELDCELL_DATA_DIR=" + dir.path().string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no resources/ folder"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace weldcell::test
