// The operator's weld program in the project file (version 4): rotation curves (s in metres,
// rotation_deg), the program order and the skipped sections round trip, are written only when
// set, unknown members of a curve point survive, version 3 loads unchanged, bad values are named
// by their field path.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

using nlohmann::ordered_json;
using units::degToRad;

ordered_json programJson(const std::filesystem::path& p) { return ordered_json::parse(readFile(p).value()); }

weld::RotationCurve heelCurve() {
  weld::RotationCurve c;
  c.points = {{0.0, degToRad(-20.0)}, {0.012, degToRad(35.0)}, {0.0415, degToRad(170.25)}};
  return c;
}

project::Cell demoWithProgram() {
  project::Cell c = project::loadProject(demoCellFile()).value();
  c.workpiece.rotationCurves["b0_crown_heel"] = heelCurve();
  weld::RotationCurve one;
  one.points = {{0.02, degToRad(-90.0)}};
  c.workpiece.rotationCurves["b1_saddle_+y"] = one;
  c.workpiece.programOrder = {"b1_crown_toe", "b0_saddle_+y"};
  c.workpiece.skippedSections = {"b0_crown_toe", "b1_saddle_-y"};
  return c;
}

/// The demo's text with `edit` applied to its workpiece object, at `version`.
std::string demoTextWith(int version, const std::function<void(ordered_json&)>& edit) {
  ordered_json j = programJson(demoCellFile());
  j["version"] = version;
  edit(j["workpiece"]);
  return j.dump(2);
}

TEST(OperatorProgramFileTest, CurvesOrderAndSkipsRoundTripInTheFileUnits) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  const project::Cell original = demoWithProgram();
  ASSERT_TRUE(project::saveProject(original, file).ok());
  const ordered_json j = programJson(file);
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  const ordered_json& wp = j["workpiece"];
  EXPECT_EQ(wp["rotation_curves"]["b0_crown_heel"],
            ordered_json::parse(R"([{"s": 0.0, "rotation_deg": -20.0}, {"s": 0.012, "rotation_deg": 35.0},
                                    {"s": 0.0415, "rotation_deg": 170.25}])"))
      << wp["rotation_curves"].dump();
  EXPECT_EQ(wp["program_order"], ordered_json::parse(R"(["b1_crown_toe", "b0_saddle_+y"])"));
  EXPECT_EQ(wp["skipped_sections"], ordered_json::parse(R"(["b0_crown_toe", "b1_saddle_-y"])"));

  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  expectCellsEqual(original, *loaded);
  EXPECT_EQ(loaded->workpiece.rotationCurves.at("b0_crown_heel").points.size(), 3u);
  EXPECT_NEAR(loaded->workpiece.rotationCurves.at("b0_crown_heel").at(0.006), degToRad(7.5), 1e-10);
  // and saved again, byte for byte the same
  const auto again = dir / "again.wcell";
  ASSERT_TRUE(project::saveProject(*loaded, again).ok());
  EXPECT_EQ(readFile(file).value(), readFile(again).value());
}

TEST(OperatorProgramFileTest, NothingIsWrittenWhenNothingIsSet) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(project::loadProject(demoCellFile()).value(), file).ok());
  const ordered_json wp = programJson(file)["workpiece"];
  EXPECT_FALSE(wp.contains("rotation_curves"));
  EXPECT_FALSE(wp.contains("program_order"));
  EXPECT_FALSE(wp.contains("skipped_sections"));
}

TEST(OperatorProgramFileTest, Version3LoadsAsItWasAndSavesAsVersion4) {
  const std::string v3 = demoTextWith(3, [](ordered_json&) {});
  auto cell = project::parseProject(v3, demoCellFile().parent_path() / "v3.wcell");
  ASSERT_TRUE(cell.ok()) << cell.error().message;
  auto demo = project::loadProject(demoCellFile());
  ASSERT_TRUE(demo.ok()) << demo.error().message;
  expectCellsEqual(*demo, *cell);
  EXPECT_TRUE(cell->workpiece.rotationCurves.empty());
  EXPECT_TRUE(cell->workpiece.programOrder.empty());
  EXPECT_TRUE(cell->workpiece.skippedSections.empty());
  auto text = project::serializeProject(*cell, demoCellFile().parent_path() / "v3.wcell");
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(ordered_json::parse(*text)["version"], project::currentProjectVersion());
  // the same members in a version-3 file are read as version 4 reads them (the migration changes nothing)
  const std::string v3With = demoTextWith(3, [](ordered_json& wp) { wp["program_order"] = {"b0_saddle_+y"}; });
  auto with = project::parseProject(v3With, demoCellFile().parent_path() / "v3.wcell");
  ASSERT_TRUE(with.ok()) << with.error().message;
  EXPECT_EQ(with->workpiece.programOrder, std::vector<std::string>{"b0_saddle_+y"});
}

TEST(OperatorProgramFileTest, UnknownMembersOfACurvePointSurvive) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  writeText(file, demoTextWith(4, [](ordered_json& wp) {
              wp["rotation_curves"] = ordered_json::parse(R"({"b0_crown_heel": [{"s": 0, "rotation_deg": 10, "note": "start"},
                                                                                 {"s": 0.05, "rotation_deg": 20}]})");
            }));
  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const auto saved = dir / "saved.wcell";
  ASSERT_TRUE(project::saveProject(*loaded, saved).ok());
  const ordered_json curve = programJson(saved)["workpiece"]["rotation_curves"]["b0_crown_heel"];
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_EQ(curve[0]["note"], "start");
  EXPECT_EQ(curve[1]["rotation_deg"], 20.0);
}

struct BadProgram {
  const char* name;
  const char* member;  // the workpiece member, as JSON
  const char* value;
  const char* expect;  // in the message after "<file>: "
};

class OperatorProgramBadFieldTest : public ::testing::TestWithParam<BadProgram> {};

TEST_P(OperatorProgramBadFieldTest, IsNamedByItsFieldPath) {
  const BadProgram& c = GetParam();
  const std::string text = demoTextWith(4, [&](ordered_json& wp) { wp[c.member] = ordered_json::parse(c.value); });
  auto r = project::parseProject(text, "bad.wcell");
  ASSERT_FALSE(r.ok()) << c.name;
  EXPECT_EQ(r.error().message.rfind(std::string("bad.wcell: ") + c.expect, 0), 0u) << r.error().message;
}

INSTANTIATE_TEST_SUITE_P(
    Fields, OperatorProgramBadFieldTest,
    ::testing::Values(
        BadProgram{"CurvesNotObject", "rotation_curves", "[]", "workpiece.rotation_curves: expected an object, found an array"},
        BadProgram{"CurveNotArray", "rotation_curves", R"({"b0_crown_heel": {"s": 0}})",
                   "workpiece.rotation_curves.b0_crown_heel: expected an array of points"},
        BadProgram{"CurveEmpty", "rotation_curves", R"({"b0_crown_heel": []})",
                   "workpiece.rotation_curves.b0_crown_heel: needs at least one point"},
        BadProgram{"PointWithoutS", "rotation_curves", R"({"b0_crown_heel": [{"rotation_deg": 3}]})",
                   "workpiece.rotation_curves.b0_crown_heel[0].s: missing (required)"},
        BadProgram{"NegativeS", "rotation_curves", R"({"b0_crown_heel": [{"s": -0.001, "rotation_deg": 3}]})",
                   "workpiece.rotation_curves.b0_crown_heel[0].s: must not be negative"},
        BadProgram{"SNotIncreasing", "rotation_curves",
                   R"({"b0_crown_heel": [{"s": 0, "rotation_deg": 0}, {"s": 0.02, "rotation_deg": 0}, {"s": 0.02, "rotation_deg": 5}]})",
                   "workpiece.rotation_curves.b0_crown_heel[2].s: must be greater than the previous point's (0.02)"},
        BadProgram{"RotationNotNumber", "rotation_curves", R"({"b0_crown_heel": [{"s": 0, "rotation_deg": "35"}]})",
                   "workpiece.rotation_curves.b0_crown_heel[0].rotation_deg: expected a number, found a string"},
        BadProgram{"RotationTooLarge", "rotation_curves", R"({"b0_crown_heel": [{"s": 0, "rotation_deg": 400}]})",
                   "workpiece.rotation_curves.b0_crown_heel[0].rotation_deg: must be in [-360"},
        BadProgram{"EmptyId", "rotation_curves", R"({"": [{"s": 0, "rotation_deg": 0}]})",
                   "workpiece.rotation_curves: a section id must not be empty"},
        BadProgram{"OrderNotArray", "program_order", R"("b0_crown_heel")",
                   "workpiece.program_order: expected an array of strings, found a string"},
        BadProgram{"OrderTwice", "program_order", R"(["b0_crown_heel", "b0_saddle_+y", "b0_crown_heel"])",
                   "workpiece.program_order[2]: \"b0_crown_heel\" is listed twice"},
        BadProgram{"SkippedNotString", "skipped_sections", R"(["b0_crown_heel", 3])",
                   "workpiece.skipped_sections[1]: expected a string, found a number"},
        BadProgram{"SkippedEmpty", "skipped_sections", R"([""])",
                   "workpiece.skipped_sections[0]: a section id must not be empty"}),
    [](const ::testing::TestParamInfo<BadProgram>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace weldcell::test
