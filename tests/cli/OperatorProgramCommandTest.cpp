// `program` on a project with the operator's program: the sections welded in the program order
// without the skipped ones, the stored rotation curve followed and said so, per section, in the
// JSON summary ("operator_curve") and the text ("follows the operator's rotation curve").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "RunCli.hpp"
#include "TestData.hpp"
#include "project/CellCollision.hpp"
#include "project/ProjectFile.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "weld/CurveFollowing.hpp"

namespace weldcell::test {
namespace {

/// The demo cell with b0_saddle_+y following the optimiser's choice sampled as a curve, the
/// program order b1_crown_toe, b0_saddle_+y and every other section skipped, saved in `dir`.
std::filesystem::path operatorProgramCell(const TempDir& dir) {
  auto model = project::loadCellModel(demoCellFile()).value();
  const auto world = project::makeCollisionWorld(model).value();
  const int index = project::findSection(model, "b0_saddle_+y").value();
  const auto w = project::planSectionWeld(model, world, index, 0).value();
  project::Cell cell = model.cell;
  cell.workpiece.rotationCurves["b0_saddle_+y"] = weld::curveOf(w.path, w.map, w.solution.pieces.front(), 5);
  cell.workpiece.programOrder = {"b1_crown_toe", "b0_saddle_+y"};
  for (const auto& s : model.sections)
    if (const std::string id = project::sectionId(s); id != "b1_crown_toe" && id != "b0_saddle_+y") cell.workpiece.skippedSections.insert(id);
  const auto file = dir / "operator.wcell";
  EXPECT_TRUE(project::saveProject(cell, file).ok());
  return file;
}

TEST(OperatorProgramCommandTest, ProgramFollowsTheOrderTheSkipsAndTheCurveAndSaysSo) {
  TempDir dir;
  const auto file = operatorProgramCell(dir);
  const auto r = runCli({"program", file.string(), "--out", (dir / "out").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["ok"].get<bool>()) << j["message"];
  ASSERT_EQ(j["sections"].size(), 2u);
  EXPECT_EQ(j["sections"][0]["section"], "b1_crown_toe");
  EXPECT_FALSE(j["sections"][0].contains("operator_curve"));
  EXPECT_EQ(j["sections"][1]["section"], "b0_saddle_+y");
  EXPECT_EQ(j["sections"][1]["operator_curve"], true);
  EXPECT_EQ(j["sections"][1]["message"], "follows the operator's rotation curve");
  const auto text = runCli({"program", file.string(), "--out", (dir / "out2").string(), "--format", "csv"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("b0_saddle_+y: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("follows the operator's rotation curve"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("b0_crown_heel"), std::string::npos) << "skipped: " << text.out;
}

}  // namespace
}  // namespace weldcell::test
