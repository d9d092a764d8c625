// The headless main job end to end: registration recovers the displaced workpiece, every one of
// the demo cell's eight weld sections is welded whole, every transition is planned, the whole
// program passes the dense check, and the ArcWelding RAPID, CSV and JSON are written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

TEST(DemoCommandTest, RegistersAndWeldsTheWholeDemoCell) {
  TempDir dir;
  const auto r = runCli({"demo", "--json", "--out", dir.path().string()});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["registration"]["converged"].get<bool>());
  EXPECT_LE(j["registration"]["error_mm"].get<double>(), 2.0);
  EXPECT_LE(j["registration"]["error_deg"].get<double>(), 0.5);
  const auto& p = j["program"];
  EXPECT_TRUE(p["ok"].get<bool>()) << p["message"];
  ASSERT_EQ(p["sections"].size(), 8u);
  for (const auto& s : p["sections"]) {
    EXPECT_EQ(s["message"], "welded whole") << s.dump();
    EXPECT_TRUE(s["unwelded"].empty()) << s.dump();
    EXPECT_GT(s["weld_time_s"].get<double>(), 0.0) << s.dump();
  }
  ASSERT_EQ(p["transitions"].size(), 9u);  // home -> 8 sections -> home
  for (const auto& t : p["transitions"]) EXPECT_EQ(t["status"], "success") << t.dump();
  EXPECT_NE(p["dense_check"].get<std::string>().find("passed"), std::string::npos) << p["dense_check"];
  EXPECT_TRUE(p["speed_issues"].empty());
  for (const char* f : {"weldcell_demo.mod", "weldcell_demo.csv", "weldcell_demo.json"})
    EXPECT_TRUE(std::filesystem::file_size(dir / f) > 100) << f;
  const std::string mod = readText(dir / "weldcell_demo.mod");
  EXPECT_EQ(mod.rfind("MODULE WeldCellProgram", 0), 0u);
  EXPECT_NE(mod.find("PERS wobjdata wobjPart"), std::string::npos);
  for (const char* instr : {"MoveAbsJ ", "ArcLStart ", "ArcL ", "ArcLEnd ", "MoveL "})
    EXPECT_NE(mod.find(instr), std::string::npos) << instr;
  std::size_t starts = 0;
  for (auto k = mod.find("ArcLStart "); k != std::string::npos; k = mod.find("ArcLStart ", k + 1)) ++starts;
  EXPECT_EQ(starts, 8u);
  const auto csv = readText(dir / "weldcell_demo.csv");
  EXPECT_NE(csv.find(",weld,"), std::string::npos);
  EXPECT_NE(csv.find(",transition,"), std::string::npos);
}

TEST(DemoCommandTest, APartOutOfReachIsNamedAndNothingIsWritten) {
  TempDir dir;
  const auto r = runCli({"demo", "--offset-x", "0.3", "--out", dir.path().string()});
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.err.find("not welded from "), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(DemoCommandTest, MissingProjectIsAUserError) {
  const auto r = runCli({"demo", "--project", "/nonexistent/cell.wcell"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("/nonexistent/cell.wcell"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace weldcell::test
