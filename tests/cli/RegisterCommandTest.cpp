// weldcell-cli model-cloud / register, mesh and cloud forms: an L-shaped part (no symmetry)
// written as STL, a scene cloud sampled from its surface at a known pose on a floor.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "PerceptionCliFixtures.hpp"
#include "RunCli.hpp"
#include "TestData.hpp"
#include "common/Units.hpp"

namespace weldcell::test {
namespace {

TEST(ModelCloudCommand, MakesACloudFromAMesh) {
  TempDir dir;
  writeStl(dir / "L.stl");
  const auto r = runCli({"model-cloud", "--mesh", (dir / "L.stl").string(), "--out", (dir / "L.pcd").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["points"].get<int>(), 5000);
  EXPECT_TRUE(std::filesystem::exists(dir / "L.pcd"));
}

TEST(ModelCloudCommand, MakesTheProjectsWorkpieceCloudAtTheViewsAndDensityAsked) {
  TempDir dir;
  writeProject(dir.path());
  const auto fine = runCli({"model-cloud", (dir / "cell.wcell").string(), "--out", (dir / "fine.pcd").string(),
                            "--voxel", "0.003", "--json"});
  ASSERT_EQ(fine.exitCode, 0) << fine.err;
  const auto coarse = runCli({"model-cloud", (dir / "cell.wcell").string(), "--out", (dir / "coarse.ply").string(),
                              "--voxel", "0.006", "--views", "20", "--json"});
  ASSERT_EQ(coarse.exitCode, 0) << coarse.err;
  const auto nFine = nlohmann::json::parse(fine.out)["points"].get<int>();
  const auto nCoarse = nlohmann::json::parse(coarse.out)["points"].get<int>();
  EXPECT_GT(nFine, 5000);
  EXPECT_LT(nCoarse, nFine / 2) << "twice the leaf, a quarter of the surface points";
  EXPECT_GT(nCoarse, nFine / 8);
  EXPECT_TRUE(std::filesystem::exists(dir / "coarse.ply"));
}

TEST(ModelCloudCommand, NeedsAMeshOrAProject) {
  TempDir dir;
  auto r = runCli({"model-cloud", "--out", (dir / "x.pcd").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("PROJECT or --mesh"), std::string::npos);
  r = runCli({"model-cloud", "--mesh", (dir / "missing.stl").string(), "--out", (dir / "x.pcd").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("missing.stl"), std::string::npos);
}

TEST(RegisterCommand, FindsThePartWithoutAGuess) {
  TempDir dir;
  writeStl(dir / "L.stl");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(units::degToRad(10.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.2, -0.1, 0.0);
  writeScene(dir / "scene.pcd", T);
  const auto r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(),
                         "--crop", "-0.6,0.6,-0.6,0.6,0.002,0.5", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_NEAR(j["translation"][0].get<double>(), 0.2, 0.002);
  EXPECT_NEAR(j["translation"][1].get<double>(), -0.1, 0.002);
  EXPECT_NEAR(j["translation"][2].get<double>(), 0.0, 0.002);
  EXPECT_NEAR(j["rpy_deg"][2].get<double>(), 10.0, 0.5);
  ASSERT_EQ(j["matrix"].size(), 16u);
  for (int i = 0; i < 3; ++i)  // row-major: the translation is the last column
    EXPECT_DOUBLE_EQ(j["matrix"][4 * i + 3].get<double>(), j["translation"][i].get<double>()) << i;
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(j["matrix"][12 + i].get<double>(), i == 3 ? 1.0 : 0.0);
  const double yaw = units::radToDeg(std::atan2(j["matrix"][4].get<double>(), j["matrix"][0].get<double>()));
  EXPECT_NEAR(yaw, j["rpy_deg"][2].get<double>(), 1e-6);
  for (const char* key : {"fitness", "rmse", "inlier_ratio", "iterations", "time_s"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["rmse"].get<double>(), std::sqrt(j["fitness"].get<double>()), 1e-12);
}

TEST(RegisterCommand, IcpMethodsFromAnInitialGuess) {
  TempDir dir;
  writeStl(dir / "L.stl");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(units::degToRad(4.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, 0.05, 0.0);
  writeScene(dir / "scene.pcd", T);
  for (const char* method : {"icp", "icp-plane"}) {
    const auto r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(),
                           "--crop", "-0.6,0.6,-0.6,0.6,0.002,0.5", "--init", "0.09,0.06,0,0,0,2", "--method", method,
                           "--max-iterations", "30", "--max-distance", "0.03", "--don", "off", "--json"});
    ASSERT_EQ(r.exitCode, 0) << method << ": " << r.err << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"].get<std::string>(), method);
    EXPECT_NEAR(j["translation"][0].get<double>(), 0.1, 0.002) << method;
    EXPECT_NEAR(j["translation"][1].get<double>(), 0.05, 0.002) << method;
    EXPECT_NEAR(j["rpy_deg"][2].get<double>(), 4.0, 0.5) << method;
    EXPECT_GE(j["iterations"].get<int>(), 1) << method;
    EXPECT_LE(j["iterations"].get<int>(), 30) << method;
  }
}

TEST(RegisterCommand, UprightSetsAModelLyingOnItsSide) {
  // The L lies on its long side in the scene (turned 90 deg about x): the search turns the
  // model about the vertical only, so --upright 90,0,0 says how it rests.
  TempDir dir;
  writeStl(dir / "L.stl");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(units::degToRad(25.0), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(units::kPi / 2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.1, 0.1, 0.05);
  writeScene(dir / "scene.pcd", T);
  const auto r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(),
                         "--crop", "-0.6,0.6,-0.6,0.6,0.002,0.5", "--upright", "90,0,0", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = j["matrix"][i].get<double>();
  EXPECT_LT((m.topRightCorner<3, 1>() - T.translation()).norm(), 0.003) << m;
  const double angle = Eigen::AngleAxisd(Eigen::Matrix3d(m.topLeftCorner<3, 3>().transpose() * T.linear())).angle();
  EXPECT_LT(angle, units::degToRad(0.5)) << m;

  auto bad = runCli(
      {"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(), "--upright", "90,0"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("--upright"), std::string::npos) << bad.err;
  bad = runCli(
      {"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(), "--max-tilt", "0"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("--max-tilt"), std::string::npos) << bad.err;
}

TEST(RegisterCommand, FindsTheRealTeeInItsScanWithoutAGuessAtTheDefaults) {
  // The real lidar scan of a steel tee on a table (../shared/data/scans, thillRobot/seam_detection)
  // and the tee's CAD mesh, as a user would run it: only the scene config's crop box is given.
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto dir = sharedDataDir() / "scans/thillRobot_seam_detection";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const auto r = runCli({"register", "--model", (dir / "ply_images/table_tee/8in10in_tee_01.ply").string(), "--scene",
                         (dir / "pcd_images/table_tee/table_8in10in_tee_x0y24.pcd").string(), "--crop",
                         "-0.1,0.5,-0.9,-0.4,0.0,0.3", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  // The data's README: by its name the tee lies at x = 0, y = -24 in, 1 in up from the table.
  EXPECT_NEAR(j["translation"][0].get<double>(), 0.0, 0.02) << j.dump();
  EXPECT_NEAR(j["translation"][1].get<double>(), -0.6096, 0.02) << j.dump();
  EXPECT_NEAR(j["translation"][2].get<double>(), 0.0254, 0.01) << j.dump();
  EXPECT_LT(std::abs(j["rpy_deg"][0].get<double>()), 3.0) << "the tee stands upright";
  EXPECT_LT(std::abs(j["rpy_deg"][1].get<double>()), 3.0) << "the tee stands upright";
  EXPECT_GT(j["inlier_ratio"].get<double>(), 0.9);
}

TEST(RegisterCommand, ALooseCropIntoTheTableFindsTheTeeAndClutterIsAnHonestNo) {
  // The new user: the crop's bottom 2 cm below the table top (the table then fills most
  // of the crop). The table is found and removed; the tee is found. With the plane kept
  // (--support-plane off) the pose found is ~60 mm and ~17 deg off with a third of the scene
  // explained: the command says which tests failed and exits 1.
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto dir = sharedDataDir() / "scans/thillRobot_seam_detection";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const auto run = [&](const std::string& plane) {
    return runCli({"register", "--model", (dir / "ply_images/table_tee/8in10in_tee_01.ply").string(), "--scene",
                   (dir / "pcd_images/table_tee/table_8in10in_tee_x0y24.pcd").string(), "--crop",
                   "-0.1,0.5,-0.9,-0.4,-0.02,0.3", "--support-plane", plane, "--json"});
  };
  const auto loose = run("auto");
  ASSERT_EQ(loose.exitCode, 0) << loose.err << loose.out;
  auto j = nlohmann::json::parse(loose.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_GT(j["support_plane_points"].get<int>(), 1000) << j["support_plane_note"];
  EXPECT_NEAR(j["support_plane"]["offset"].get<double>(), -0.004, 0.004) << j.dump();
  EXPECT_NEAR(j["translation"][0].get<double>(), 0.0, 0.015) << j.dump();
  EXPECT_NEAR(j["translation"][1].get<double>(), -0.6096, 0.015) << j.dump();
  EXPECT_NEAR(j["translation"][2].get<double>(), 0.0254, 0.015) << j.dump();
  EXPECT_LT(j["tilt_deg"].get<double>(), 3.0) << j.dump();
  EXPECT_GE(j["inlier_ratio"].get<double>(), 0.6);
  EXPECT_GE(j["coverage"].get<double>(), 0.4);

  const auto kept = run("off");
  EXPECT_EQ(kept.exitCode, 1) << kept.out;
  j = nlohmann::json::parse(kept.out);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_EQ(j["support_plane_points"].get<int>(), 0);
  EXPECT_LT(j["inlier_ratio"].get<double>(), 0.5);
  const std::string message = j["message"].get<std::string>();
  EXPECT_NE(message.find("inliers: only"), std::string::npos) << message;
  EXPECT_NE(message.find("needed"), std::string::npos) << message;
  EXPECT_NE(kept.err.find("did not converge"), std::string::npos) << kept.err;
  EXPECT_EQ(run("sideways").exitCode, 1);  // a bad --support-plane is named
  EXPECT_NE(run("sideways").err.find("--support-plane"), std::string::npos);
}

TEST(RegisterCommand, BadInputIsAClearError) {
  TempDir dir;
  writeStl(dir / "L.stl");
  std::ofstream(dir / "empty.pcd").close();
  auto r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "empty.pcd").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("empty.pcd"), std::string::npos);
  writeScene(dir / "scene.pcd", Eigen::Isometry3d::Identity());
  r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(), "--crop",
              "5,6,5,6,5,6"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("leaves no point"), std::string::npos);
  r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(), "--method", "ndt"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--method"), std::string::npos);
  r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "scene.pcd").string(), "--crop", "1,0,0,1,0,1"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--crop"), std::string::npos);

  // every point NaN
  std::ofstream(dir / "nan.pcd")
      << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
         "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\nnan nan nan\nnan nan nan\n";
  r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "nan.pcd").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("nan.pcd"), std::string::npos) << r.err;
  // a mesh with no faces
  std::ofstream(dir / "none.stl") << "solid none\nendsolid none\n";
  r = runCli({"register", "--model", (dir / "none.stl").string(), "--scene", (dir / "scene.pcd").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("none.stl"), std::string::npos) << r.err;
  // a scene that shows a 3-cm patch of floor: the model is much larger than it
  std::ofstream patch(dir / "patch.pcd");
  patch << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\n"
           "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 100\nDATA ascii\n";
  for (int i = 0; i < 100; ++i) patch << 0.003 * (i % 10) << ' ' << 0.003 * (i / 10) << " 0.01\n";
  patch.close();
  r = runCli({"register", "--model", (dir / "L.stl").string(), "--scene", (dir / "patch.pcd").string(), "--json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("much larger than the scene"), std::string::npos) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["converged"].get<bool>());
}

}  // namespace
}  // namespace weldcell::test
