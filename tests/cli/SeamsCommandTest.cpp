// weldcell-cli seams as a user runs it: a joint's mesh made by `joint`, its tubes as text and
// JSON, the seam CSV in the file's frame, named errors and exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "RunCli.hpp"

namespace weldcell::test {
namespace seams_command_test {

/// A K joint's mesh written by `weldcell-cli joint`.
std::filesystem::path kJoint(const TempDir& dir) {
  const auto mesh = dir / "k.stl";
  const auto r = runCli({"joint", "--type", "K", "--out", mesh.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return mesh;
}

TEST(SeamsCommandTest, PrintsTheTubesAndWritesTheSeamCsv) {
  TempDir dir;
  const auto mesh = kJoint(dir);
  const auto csv = dir / "seam.csv";
  const auto r = runCli({"seams", mesh.string(), "--json", "--seam", csv.string(), "--points", "90"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"], "mesh");
  ASSERT_EQ(j["tubes"].size(), 3u);
  EXPECT_EQ(j["tubes"][0]["role"], "chord");
  EXPECT_NEAR(j["tubes"][0]["radius_m"].get<double>(), 0.25, 0.0003);
  EXPECT_NEAR(std::abs(j["tubes"][0]["axis"][0].get<double>()), 1.0, 1e-6);
  for (int b = 1; b <= 2; ++b) {
    const auto& t = j["tubes"][static_cast<std::size_t>(b)];
    EXPECT_EQ(t["role"], "brace");
    EXPECT_EQ(t["brace"], b - 1);
    EXPECT_NEAR(t["radius_m"].get<double>(), 0.1365, 0.0003);
    EXPECT_LT(t["residual_m"].get<double>(), 0.0002);
    EXPECT_GT(t["support"].get<int>(), 1000);
    EXPECT_GT(t["seam_length_m"].get<double>(), 2 * 3.14159 * 0.1365);
    EXPECT_EQ(t["axis_point_m"].size(), 3u);
  }
  // The K's braces: 45 deg on the -x side, 60 deg on the +x side (in order along the chord).
  EXPECT_NEAR(j["tubes"][1]["angle_deg"].get<double>(), 45.0, 0.05);
  EXPECT_NEAR(j["tubes"][2]["angle_deg"].get<double>(), 60.0, 0.05);

  std::istringstream lines(readText(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "brace,x,y,z,tx,ty,tz,chord_nx,chord_ny,chord_nz,brace_nx,brace_ny,brace_nz");
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 13u) << line;
    EXPECT_NEAR(std::hypot(v[2], v[3]), 0.25, 0.0005) << "on the chord, in the file's frame: " << line;
    EXPECT_NEAR(std::hypot(v[4], v[5], v[6]), 1.0, 1e-6);
    ++rows;
  }
  EXPECT_EQ(rows, 180);

  const auto text = runCli({"seams", mesh.string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("a chord and 2 braces"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("brace 1:"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("seam length"), std::string::npos) << text.out;
}

TEST(SeamsCommandTest, TheRealTeeOfSquareTubesGivesItsRectangularSectionsAndSeam) {
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto tee = sharedDataDir() / "scans/thillRobot_seam_detection/ply_images/table_tee/8in10in_tee_01.ply";
  if (!std::filesystem::exists(tee)) GTEST_SKIP() << tee << " is absent";
  TempDir dir;
  const auto csv = dir / "seam.csv";
  const auto r = runCli({"seams", tee.string(), "--json", "--seam", csv.string(), "--points", "40"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["tubes"].size(), 2u);
  for (const auto& t : j["tubes"]) {
    EXPECT_EQ(t["section"], "rectangular");
    EXPECT_NEAR(t["width_m"].get<double>(), 0.0508, 1e-6);
    EXPECT_NEAR(t["height_m"].get<double>(), 0.0508, 1e-6);
  }
  EXPECT_NEAR(j["tubes"][1]["seam_length_m"].get<double>(), 8 * 0.0254, 0.001);
  EXPECT_NEAR(j["tubes"][1]["angle_deg"].get<double>(), 90.0, 1e-6);
  std::istringstream lines(readText(csv));
  std::string line;
  std::getline(lines, line);
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 13u) << line;
    EXPECT_NEAR(v[3], 0.0254, 0.0005) << "on the chord's top face: " << line;
    ++rows;
  }
  EXPECT_EQ(rows, 40);
  const auto text = runCli({"seams", tee.string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("rectangular sections found in slices of the mesh"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("rectangular 50.80 x 50.80 mm"), std::string::npos) << text.out;
}

TEST(SeamsCommandTest, AStepPartGivesItsExactTubes) {
  // the committed seed: a K joint written by OpenCASCADE (AP203) from the parametric defaults
  const auto r = runCli({"seams", (sourceDir() / "tests/data/step/k-joint-ap203.step").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"], "step");
  ASSERT_EQ(j["tubes"].size(), 3u);
  EXPECT_EQ(j["tubes"][0]["role"], "chord");
  EXPECT_NEAR(j["tubes"][0]["radius_m"].get<double>(), 0.25, 1e-6);
  for (int b = 1; b <= 2; ++b) {
    EXPECT_EQ(j["tubes"][static_cast<std::size_t>(b)]["role"], "brace");
    EXPECT_NEAR(j["tubes"][static_cast<std::size_t>(b)]["radius_m"].get<double>(), 0.1365, 1e-6);
    EXPECT_EQ(j["tubes"][static_cast<std::size_t>(b)]["residual_m"].get<double>(), 0.0);
  }
  // the text says where the tubes came from: the B-rep's faces, not a fit
  const auto text = runCli({"seams", (sourceDir() / "tests/data/step/k-joint-ap203.step").string()});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("3 tubes, a chord and 2 braces (the B-rep's cylindrical faces)"), std::string::npos) << text.out;
}

TEST(SeamsCommandTest, ErrorsAreNamedWithTheirExitCodes) {
  TempDir dir;
  auto r = runCli({"seams", (dir / "missing.stl").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("missing.stl"), std::string::npos) << r.err;
  r = runCli({"seams"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  r = runCli({"seams", "x.stl", "--points", "2"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  r = runCli({"seams", (dir / "part.step").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("part.step"), std::string::npos) << r.err;
  // A lone tube: a T joint whose brace is a 1 cm stub is one tube, not a joint.
  const auto ply = dir / "tube.ply";
  ASSERT_EQ(runCli({"joint", "--type", "T", "--brace-length", "0.26", "--brace-diameter", "0.05", "--out",
                    ply.string()})
                .exitCode,
            0);
  r = runCli({"seams", ply.string(), "--seam", (dir / "none.csv").string()});
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.err.find("weldcell-cli: error:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "none.csv"));
}

}  // namespace seams_command_test
}  // namespace weldcell::test
