// weld-path and program as a user runs them on the demo cell: each section's path and map, the
// whole program written as RAPID/CSV/JSON, only the formats asked for, and a cell whose section
// cannot be welded refused with the section and span named and nothing written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "RunCli.hpp"
#include "TestData.hpp"

namespace weldcell::test {
namespace {

TEST(WeldPathCommandTest, EverySectionOfTheDemoIsWeldedWhole) {
  const auto r = runCli({"weld-path", demoCellFile().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  int lines = 0;
  for (auto k = r.out.find("welded whole"); k != std::string::npos; k = r.out.find("welded whole", k + 1)) ++lines;
  EXPECT_EQ(lines, 8) << r.out;
}

TEST(WeldPathCommandTest, OneSectionsPathAndMap) {
  TempDir dir;
  const auto r = runCli({"weld-path", demoCellFile().string(), "--section", "b0_crown_heel", "--json", "--map", (dir / "m.csv").string(),
                         "--plot", (dir / "m.svg").string(), "--map-json", (dir / "m.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["section"], "b0_crown_heel");
  EXPECT_TRUE(j["whole"].get<bool>());
  const auto& path = j["path"];
  ASSERT_GT(path.size(), 100u);
  double psiMin = 1e9;
  for (const auto& p : path) {
    psiMin = std::min(psiMin, p["psi_deg"].get<double>());
    EXPECT_EQ(p["q_deg"].size(), 6u);
  }
  EXPECT_NEAR(psiMin, 45.0, 0.5);  // the 45 deg brace's crown heel
  const std::string csv = readText(dir / "m.csv");
  EXPECT_EQ(csv.rfind("point,s_mm,psi_deg,zone,rotation_deg,state,solutions,chosen\n", 0), 0u);
  std::size_t rows = 0, chosen = 0;
  for (std::size_t k = csv.find('\n'); k != std::string::npos && k + 1 < csv.size(); k = csv.find('\n', k + 1)) {
    ++rows;
    if (csv.compare(csv.find('\n', k + 1) - 2, 2, ",1") == 0) ++chosen;
  }
  EXPECT_EQ(rows, path.size() * 72);
  EXPECT_EQ(chosen, path.size());  // one chosen rotation per point
  EXPECT_NE(readText(dir / "m.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(readText(dir / "m.json"))["rotations_deg"].size(), 72u);
}

TEST(WeldPathCommandTest, BadArgumentsAreNamed) {
  auto r = runCli({"weld-path", demoCellFile().string(), "--map", "m.csv"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--section"), std::string::npos) << r.err;
  r = runCli({"weld-path", demoCellFile().string(), "--section", "b9_nowhere"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("b9_nowhere"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("b0_crown_heel"), std::string::npos) << r.err;  // the sections there are
  r = runCli({"weld-path", demoCellFile().string(), "--section", "b0_crown_heel", "--plot", "m.png"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(".svg"), std::string::npos) << r.err;
}

TEST(ProgramCommandTest, WritesTheCheckedProgramOfTheDemo) {
  TempDir dir;
  const auto r = runCli({"program", demoCellFile().string(), "--out", dir.path().string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["sections"].size(), 8u);
  EXPECT_EQ(j["written"].size(), 3u);
  EXPECT_GT(j["weld_time_s"].get<double>(), 0.9 * 2.0 / 0.005 * 0.9);  // ~2 m of seam at 5 mm/s
  const std::string mod = readText(dir / "tky-demo.mod");
  EXPECT_NE(mod.find("ArcLStart"), std::string::npos);
  const auto program = nlohmann::json::parse(readText(dir / "tky-demo.json"));
  EXPECT_EQ(program["format"], "weldcell-weld-program");
  EXPECT_TRUE(std::filesystem::exists(dir / "tky-demo.csv"));
}

TEST(ProgramCommandTest, OnlyTheFormatsAskedForAndTheSectionsNamed) {
  TempDir dir;
  const auto r = runCli({"program", demoCellFile().string(), "--out", dir.path().string(), "--format", "rapid", "--section", "b1_crown_toe",
                         "--no-return"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "tky-demo.mod"));
  EXPECT_FALSE(std::filesystem::exists(dir / "tky-demo.csv"));
  const std::string mod = readText(dir / "tky-demo.mod");
  std::size_t starts = 0;
  for (auto k = mod.find("ArcLStart "); k != std::string::npos; k = mod.find("ArcLStart ", k + 1)) ++starts;
  EXPECT_EQ(starts, 1u);
  const auto bad = runCli({"program", demoCellFile().string(), "--out", dir.path().string(), "--format", "krl"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("krl"), std::string::npos) << bad.err;
}

TEST(ProgramCommandTest, ASectionThatCannotBeWeldedIsNamedAndNothingIsWritten) {
  // the demo cell with a 30 deg Y joint: its acute heel is narrower than the torch's nozzle
  TempDir dir;
  auto cell = nlohmann::json::parse(readText(demoCellFile().string()));
  cell["workpiece"]["tubular_joint"] = {{"type", "Y"},
                                        {"chord_outer_diameter", 0.5},
                                        {"chord_wall_thickness", 0.02},
                                        {"chord_length", 1.6},
                                        {"braces", {{{"outer_diameter", 0.273}, {"wall_thickness", 0.0127}, {"length", 0.9},
                                                     {"angle_deg", 30.0}, {"position", 0.0}, {"lean", "+x"}}}}};
  cell["goals"] = nlohmann::json::array();
  cell["robot"]["urdf"] = (sourceDir() / "resources/robots/abb_irb2600/abb_irb2600.urdf").string();
  cell["robot"]["package_paths"] = {(sourceDir() / "resources/robots").string()};
  cell["tool"]["file"] = (sourceDir() / "resources/tools/swan_neck_torch/swan_neck_torch.tool.json").string();
  std::ofstream(dir / "y30.wcell") << cell.dump(1);
  const auto out = dir / "out";
  const auto r = runCli({"program", (dir / "y30.wcell").string(), "--out", out.string(), "--section", "b0_crown_heel"});
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.err.find("b0_crown_heel: not welded from "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(nothing written)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace weldcell::test
