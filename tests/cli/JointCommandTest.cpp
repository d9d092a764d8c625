// weldcell-cli joint as a user runs it: mesh file, seam CSV, JSON summary, named errors.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <array>
#include <cstring>
#include <map>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

TEST(JointCommandTest, WritesAWatertightKJointWithSeamAndSections) {
  TempDir dir;
  const auto mesh = dir / "k.stl";
  const auto seam = dir / "k-seam.csv";
  const auto r =
      runCli({"joint", "--type", "K", "--chord-diameter", "0.5", "--brace-diameter", "0.273", "--brace-angle", "45,60",
              "--gap", "0.05", "--segments", "48", "--out", mesh.string(), "--seam", seam.string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["type"], "K");
  EXPECT_TRUE(j["mesh"]["watertight"].get<bool>());
  EXPECT_GT(j["mesh"]["volume_m3"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["gap_m"].get<double>(), 0.05);
  ASSERT_EQ(j["braces"].size(), 2u);
  EXPECT_NEAR(j["braces"][1]["angle_deg"].get<double>(), 60.0, 1e-9);
  ASSERT_EQ(j["sections"].size(), 8u);
  EXPECT_EQ(j["sections"][0]["name"], "crown heel");
  EXPECT_EQ(j["sections"][0]["approach"]["quaternion"].size(), 4u);

  // The binary STL itself: 84 + 50 n bytes, every edge used once in each direction.
  const std::string stl = readText(mesh);
  const auto n = j["mesh"]["triangles"].get<std::size_t>();
  ASSERT_EQ(stl.size(), 84 + 50 * n);
  std::uint32_t count = 0;
  std::memcpy(&count, stl.data() + 80, 4);
  EXPECT_EQ(count, n);
  using Corner = std::array<float, 3>;
  std::map<std::pair<Corner, Corner>, int> edges;
  for (std::size_t t = 0; t < n; ++t) {
    std::array<Corner, 3> c{};
    std::memcpy(c.data(), stl.data() + 84 + 50 * t + 12, 36);
    for (int k = 0; k < 3; ++k) ++edges[{c[static_cast<std::size_t>(k)], c[static_cast<std::size_t>((k + 1) % 3)]}];
  }
  std::size_t unpaired = 0;
  for (const auto& [e, uses] : edges)
    if (uses != 1 || edges.count({e.second, e.first}) == 0) ++unpaired;
  EXPECT_EQ(unpaired, 0u);

  const std::string csv = readText(seam);
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("brace,t_deg,x,y,z,tangent_x", 0), 0u) << header;
  int rows = 0, heel = 0;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.find(",crown heel") != std::string::npos) ++heel;
  }
  EXPECT_EQ(rows, 2 * 48);
  EXPECT_EQ(heel, 2 * 12);  // a quarter of each brace's seam
}

TEST(JointCommandTest, RepeatedAngleFlagsAndPlyOutput) {
  TempDir dir;
  const auto mesh = dir / "k.ply";
  const auto r = runCli({"joint", "--type", "k", "--brace-angle", "50", "--brace-angle", "55", "--segments", "32",
                         "--out", mesh.string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["braces"][0]["angle_deg"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(j["braces"][1]["angle_deg"].get<double>(), 55.0, 1e-9);
  EXPECT_TRUE(std::filesystem::file_size(mesh) > 1000);
}

TEST(JointCommandTest, TextSummaryOfAYJoint) {
  TempDir dir;
  const auto r = runCli({"joint", "--type", "Y", "--brace-angle", "60", "--out", (dir / "y.stl").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("watertight"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("saddle +y"), std::string::npos) << r.out;
}

TEST(JointCommandTest, BadParametersNameTheFlag) {
  TempDir dir;
  const std::string out = (dir / "x.stl").string();
  struct Case {
    std::vector<std::string> args;
    std::string flag;
  };
  const std::vector<Case> cases{
      {{"--type", "Y", "--brace-diameter", "0.6"}, "--brace-diameter"},
      {{"--type", "Y", "--brace-angle", "0"}, "--brace-angle"},
      {{"--type", "Y", "--brace-angle", "95"}, "--brace-angle"},
      {{"--type", "K", "--brace-angle", "45,60,30"}, "--brace-angle"},
      {{"--type", "K", "--gap", "-0.02"}, "--gap"},
      {{"--type", "T", "--chord-thickness", "-0.01"}, "--chord-thickness"},
      {{"--type", "T", "--brace-thickness", "abc"}, "--brace-thickness"},
      {{"--type", "Q"}, "--type"},
      {{"--type", "T", "--gap", "0.1"}, "--gap"},
      {{"--type", "T", "--segments", "3"}, "--segments"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"joint"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--out", out});
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 1) << c.flag << ": " << r.err;
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.flag;
  }
  const auto r = runCli({"joint", "--type", "T", "--out", (dir / "x.obj").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("x.obj"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace weldcell::test
