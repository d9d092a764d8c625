// weldcell-cli capture / register PROJECT / sweep on a small cell built in the test.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "PerceptionCliFixtures.hpp"
#include "RunCli.hpp"
#include "perception/CloudIO.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

TEST(CaptureCommand, WritesOneCloudPerSensorAndTheTruePose) {
  TempDir dir;
  writeProject(dir.path());
  const auto r = runCli({"capture", (dir / "cell.wcell").string(), "--part-offset", "0.05,-0.03,0,8", "--seed", "3",
                         "--out", (dir / "caps").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 2u);
  for (const auto& f : j["files"]) EXPECT_TRUE(std::filesystem::exists(f["file"].get<std::string>()));
  EXPECT_NEAR(j["T_world_part"]["translation"][0].get<double>(), 1.05, 1e-9);
  EXPECT_NEAR(j["T_world_part"]["rpy_deg"][2].get<double>(), 8.0, 1e-9);
}

TEST(CaptureCommand, FilesHoldTheCloudsAndOneSensorAloneGetsTheSameNoise) {
  TempDir dir;
  writeProject(dir.path());
  const auto all =
      runCli({"capture", (dir / "cell.wcell").string(), "--seed", "5", "--out", (dir / "all").string(), "--json"});
  ASSERT_EQ(all.exitCode, 0) << all.err;
  const auto j = nlohmann::json::parse(all.out);
  ASSERT_EQ(j["files"].size(), 2u);
  for (const auto& f : j["files"]) {
    const auto cloud = perception::loadCloud(f["file"].get<std::string>(), "world");
    ASSERT_TRUE(cloud.ok()) << cloud.error().message;
    EXPECT_EQ(cloud->size(), f["points"].get<std::size_t>());
    EXPECT_GT(cloud->size(), 1000u);
  }
  const std::string second = j["files"][1]["sensor"].get<std::string>();
  const auto one = runCli({"capture", (dir / "cell.wcell").string(), "--seed", "5", "--sensor", second, "--out",
                           (dir / "one").string(), "--json"});
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const auto k = nlohmann::json::parse(one.out);
  ASSERT_EQ(k["files"].size(), 1u);
  const auto bytes = [](const std::string& f) {
    std::stringstream s;
    s << std::ifstream(f, std::ios::binary).rdbuf();
    return s.str();
  };
  EXPECT_EQ(bytes(k["files"][0]["file"].get<std::string>()), bytes(j["files"][1]["file"].get<std::string>()));
  const auto noiseless = runCli({"capture", (dir / "cell.wcell").string(), "--seed", "5", "--sensor", second, "--noise",
                                 "none", "--out", (dir / "flat").string()});
  ASSERT_EQ(noiseless.exitCode, 0) << noiseless.err;
  EXPECT_NE(bytes((dir / "flat" / (second + ".pcd")).string()), bytes(j["files"][1]["file"].get<std::string>()));
}

TEST(CaptureCommand, RegisterFindsTheCapturedPoseAndSaves) {
  TempDir dir;
  writeProject(dir.path());
  const auto cap = runCli({"capture", (dir / "cell.wcell").string(), "--part-offset", "0.1,0.05,0,-6", "--out",
                           (dir / "caps").string(), "--json"});
  ASSERT_EQ(cap.exitCode, 0) << cap.err;
  const auto captured = nlohmann::json::parse(cap.out);
  const auto truth = captured["T_world_part"];
  std::vector<std::string> args{"register", (dir / "cell.wcell").string(), "--json", "--save", (dir / "found.wcell").string()};
  for (const auto& f : captured["files"]) {
    args.push_back("--scene");
    args.push_back(f["file"].get<std::string>());
  }
  const auto r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(j["translation"][i].get<double>(), truth["translation"][i].get<double>(), 0.004) << i;
  EXPECT_NEAR(j["rpy_deg"][2].get<double>(), truth["rpy_deg"][2].get<double>(), 0.5);
  const auto saved = project::loadProject(dir / "found.wcell");
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(saved->workpiece.T_world_part.translation()[i], j["translation"][i].get<double>(), 1e-9) << i;
  EXPECT_EQ(saved->name, "L cell");
}

TEST(CaptureCommand, UnknownSensorAndLiveWithoutDeviceAreClearErrors) {
  TempDir dir;
  writeProject(dir.path());
  auto r = runCli({"capture", (dir / "cell.wcell").string(), "--sensor", "nope", "--out", (dir / "c").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no sensor named 'nope'"), std::string::npos);
  r = runCli({"capture", (dir / "cell.wcell").string(), "--live", "--out", (dir / "c").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.err.find("OpenNI2") != std::string::npos) << r.err;
  r = runCli({"capture", (dir / "cell.wcell").string(), "--device", "#2", "--out", (dir / "c").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--device: only with --live"), std::string::npos) << r.err;
  r = runCli({"capture", (dir / "cell.wcell").string(), "--live", "--device", "#2", "--out", (dir / "c").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("give --sensor NAME"), std::string::npos) << r.err;
}

TEST(SweepCommand, WritesCsvAndSvg) {
  TempDir dir;
  writeProject(dir.path());
  const auto r = runCli({"sweep", (dir / "cell.wcell").string(), "--axis", "yaw", "--max", "18", "--steps", "2", "--csv",
                         (dir / "s.csv").string(), "--plot", (dir / "s.svg").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_NEAR(j["rows"][1]["offset"].get<double>(), 18.0, 1e-9);
  for (const auto& row : j["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>()) << row["message"];
    EXPECT_LT(row["translation_error"].get<double>(), 0.004);
    EXPECT_LT(row["rotation_error_deg"].get<double>(), 0.5);
  }
  std::ifstream csv(dir / "s.csv");
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("offset_deg,converged,fitness_mm2,rmse_mm,inlier_ratio,translation_error_mm", 0), 0u);
  EXPECT_EQ(lines[2].rfind("18,1,", 0), 0u) << lines[2];
  std::stringstream svg;
  svg << std::ifstream(dir / "s.svg").rdbuf();
  EXPECT_NE(svg.str().find("<svg"), std::string::npos);
  EXPECT_NE(svg.str().find("rotation error [deg]"), std::string::npos);
  const auto png = runCli({"sweep", (dir / "cell.wcell").string(), "--axis", "yaw", "--max", "18", "--steps", "2",
                           "--csv", (dir / "p.csv").string(), "--plot", (dir / "s.png").string()});
  EXPECT_EQ(png.exitCode, 1);
  EXPECT_NE(png.err.find("ending in .svg"), std::string::npos) << png.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "s.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "p.csv")) << "refused before the sweep ran";
  const auto bad = runCli({"sweep", (dir / "cell.wcell").string(), "--axis", "roll", "--csv", (dir / "x.csv").string()});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("--axis"), std::string::npos);
}

}  // namespace
}  // namespace weldcell::test
