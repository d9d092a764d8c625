// The weld procedure in the project file (version 3 on): round trips, partial section overrides,
// migration of version 2, and bad values named by file and field.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

using nlohmann::ordered_json;
using project::Cell;
using units::degToRad;
using weld::WeldProcedure;

ordered_json readJson(const std::filesystem::path& p) { return ordered_json::parse(readFile(p).value()); }

/// Angles go through degrees in the file (rounded to 1e-9 deg); everything else is exact.
void expectProceduresEqual(const WeldProcedure& a, const WeldProcedure& b, const std::string& what) {
  SCOPED_TRACE(what);
  constexpr double kAngle = 1e-10;
  EXPECT_EQ(a.travelSpeed, b.travelSpeed);
  EXPECT_EQ(a.standoff, b.standoff);
  EXPECT_EQ(a.workAngleRule, b.workAngleRule);
  EXPECT_NEAR(a.workAngleOffset, b.workAngleOffset, kAngle);
  EXPECT_NEAR(a.travelAngle, b.travelAngle, kAngle);
  EXPECT_EQ(a.weave.shape, b.weave.shape);
  EXPECT_EQ(a.weave.width, b.weave.width);
  EXPECT_EQ(a.weave.frequency, b.weave.frequency);
  EXPECT_EQ(a.weave.dwell, b.weave.dwell);
  EXPECT_EQ(a.approachDistance, b.approachDistance);
  EXPECT_EQ(a.retractDistance, b.retractDistance);
  EXPECT_EQ(a.approachSpeed, b.approachSpeed);
  EXPECT_EQ(a.pathSpacing, b.pathSpacing);
  ASSERT_EQ(a.passes.size(), b.passes.size());
  for (std::size_t i = 0; i < a.passes.size(); ++i) {
    EXPECT_EQ(a.passes[i].lateralOffset, b.passes[i].lateralOffset) << "pass " << i;
    EXPECT_EQ(a.passes[i].normalOffset, b.passes[i].normalOffset) << "pass " << i;
    EXPECT_NEAR(a.passes[i].workAngleOffset, b.passes[i].workAngleOffset, kAngle) << "pass " << i;
  }
}

WeldProcedure nonDefaultProcedure() {
  WeldProcedure p;
  p.travelSpeed = 0.006;
  p.standoff = 0.018;
  p.workAngleOffset = degToRad(5.0);
  p.travelAngle = degToRad(12.5);
  p.weave = weld::Weave{weld::WeaveShape::Zigzag, 0.004, 1.5, 0.1};
  p.approachDistance = 0.08;
  p.retractDistance = 0.06;
  p.approachSpeed = 0.1;
  p.pathSpacing = 0.003;
  p.passes = {weld::WeldPass{0.0, 0.0, 0.0}, weld::WeldPass{0.002, 0.003, degToRad(-8.0)}};
  return p;
}

/// The demo cell's text as version 2 wrote it: no weld procedure, the given weld_sections stand-off.
std::string version2DemoText(double standoff) {
  ordered_json j = readJson(demoCellFile());
  j["version"] = 2;
  j["workpiece"].erase("weld_procedure");
  j["workpiece"].erase("section_procedures");
  j["workpiece"]["weld_sections"]["standoff"] = standoff;
  return j.dump(2);
}

TEST(WeldProcedureFileTest, DefaultProcedureIsWrittenInFullInTheFileUnits) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(makeFullCell(dir.path()), file).ok());
  const ordered_json j = readJson(file);
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  const ordered_json expected = ordered_json::parse(R"({"travel_speed": 0.005, "standoff": 0.015,
     "work_angle_rule": "bisector", "work_angle_offset_deg": 0.0, "travel_angle_deg": 10.0,
     "weave": {"shape": "none", "width": 0.0, "frequency_hz": 0.0, "dwell_s": 0.0},
     "approach_distance": 0.05, "retract_distance": 0.05, "approach_speed": 0.05,
     "path_spacing": 0.002, "passes": [{"lateral_offset": 0.0, "normal_offset": 0.0, "work_angle_offset_deg": 0.0}]})");
  EXPECT_EQ(j["workpiece"]["weld_procedure"], expected) << j["workpiece"]["weld_procedure"].dump();
  EXPECT_FALSE(j["workpiece"].contains("section_procedures"));
}

TEST(WeldProcedureFileTest, ProcedureAndPartialOverrideRoundTrip) {
  TempDir dir;
  Cell cell = makeFullCell(dir.path());
  cell.workpiece.procedure = nonDefaultProcedure();
  WeldProcedure heel = cell.workpiece.procedure;
  heel.travelSpeed = 0.004;
  cell.workpiece.sectionProcedures["b0_crown_heel"] = heel;
  WeldProcedure toe = cell.workpiece.procedure;
  toe.weave.width = 0.006;
  cell.workpiece.sectionProcedures["b0_crown_toe"] = toe;

  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  const ordered_json j = readJson(file);
  const ordered_json& wp = j["workpiece"]["weld_procedure"];
  EXPECT_EQ(wp["travel_speed"], 0.006);
  EXPECT_EQ(wp["travel_angle_deg"], 12.5);
  EXPECT_EQ(wp["work_angle_offset_deg"], 5.0);
  EXPECT_EQ(wp["weave"]["shape"], "zigzag");
  EXPECT_EQ(wp["weave"]["frequency_hz"], 1.5);
  ASSERT_EQ(wp["passes"].size(), 2u);
  EXPECT_EQ(wp["passes"][1]["work_angle_offset_deg"], -8.0);
  // An override holds only what differs from the workpiece procedure.
  EXPECT_EQ(j["workpiece"]["section_procedures"]["b0_crown_heel"], ordered_json::parse(R"({"travel_speed": 0.004})"));
  EXPECT_EQ(j["workpiece"]["section_procedures"]["b0_crown_toe"], ordered_json::parse(R"({"weave": {"width": 0.006}})"));

  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  expectCellsEqual(cell, *loaded);
  expectProceduresEqual(loaded->workpiece.procedure, cell.workpiece.procedure, "workpiece");
  ASSERT_EQ(loaded->workpiece.sectionProcedures.size(), 2u);
  expectProceduresEqual(loaded->workpiece.procedureFor("b0_crown_heel"), heel, "b0_crown_heel");
  expectProceduresEqual(loaded->workpiece.procedureFor("b0_crown_toe"), toe, "b0_crown_toe");
  expectProceduresEqual(loaded->workpiece.procedureFor("b1_saddle_+y"), cell.workpiece.procedure, "no override");

  // Saving the loaded cell writes the same text again.
  const auto again = dir / "again.wcell";
  ASSERT_TRUE(project::saveProject(*loaded, again).ok());
  EXPECT_EQ(readFile(file).value(), readFile(again).value());
}

TEST(WeldProcedureFileTest, MissingMembersTakeTheWorkpieceProcedureOrTheDefaults) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  writeText(file, R"({"format": "weldcell-project", "version": 3, "robot": {"urdf": "a.urdf"},
    "workpiece": {"mesh": "p.stl",
      "weld_procedure": {"travel_speed": 0.007, "weave": {"shape": "triangle", "frequency_hz": 2}},
      "section_procedures": {"b1_saddle": {"standoff": 0.02, "weave": {"width": 0.003}, "passes": [{}, {"normal_offset": 0.004}]},
                             "b0_crown_toe": {}}}})");
  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const WeldProcedure& p = loaded->workpiece.procedure;
  WeldProcedure expected;  // the header's defaults but for the members given
  expected.travelSpeed = 0.007;
  expected.weave.shape = weld::WeaveShape::Triangle;
  expected.weave.frequency = 2.0;
  expectProceduresEqual(p, expected, "workpiece");

  WeldProcedure saddle = expected;
  saddle.standoff = 0.02;
  saddle.weave.width = 0.003;
  saddle.passes = {weld::WeldPass{}, weld::WeldPass{0.0, 0.004, 0.0}};
  expectProceduresEqual(loaded->workpiece.procedureFor("b1_saddle"), saddle, "b1_saddle");
  ASSERT_EQ(loaded->workpiece.sectionProcedures.count("b0_crown_toe"), 1u);
  expectProceduresEqual(loaded->workpiece.procedureFor("b0_crown_toe"), expected, "empty override");
}

TEST(WeldProcedureFileTest, UnknownMembersOfTheProcedureSurviveASave) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  writeText(file, R"({"format": "weldcell-project", "version": 3, "robot": {"urdf": "a.urdf"},
    "workpiece": {"mesh": "p.stl",
      "weld_procedure": {"wire": "ER70S-6", "weave": {"height": 0.001}, "passes": [{"bead": "root"}]},
      "section_procedures": {"b0_saddle": {"travel_speed": 0.003, "note": "slower here"}}}})");
  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const auto saved = dir / "saved.wcell";
  ASSERT_TRUE(project::saveProject(*loaded, saved).ok());
  const ordered_json j = readJson(saved)["workpiece"];
  EXPECT_EQ(j["weld_procedure"]["wire"], "ER70S-6");
  EXPECT_EQ(j["weld_procedure"]["weave"]["height"], 0.001);
  EXPECT_EQ(j["weld_procedure"]["passes"][0]["bead"], "root");
  EXPECT_EQ(j["section_procedures"]["b0_saddle"]["note"], "slower here");
  EXPECT_EQ(j["section_procedures"]["b0_saddle"]["travel_speed"], 0.003);
}

TEST(WeldProcedureFileTest, BundledDemoIsTheCurrentVersionWithTheDefaultProcedure) {
  const ordered_json j = readJson(demoCellFile());
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  EXPECT_TRUE(j["workpiece"].contains("weld_procedure"));
  auto demo = project::loadProject(demoCellFile());
  ASSERT_TRUE(demo.ok()) << demo.error().message;
  expectProceduresEqual(demo->workpiece.procedure, WeldProcedure{}, "demo");
  EXPECT_TRUE(demo->workpiece.sectionProcedures.empty());
}

TEST(WeldProcedureFileTest, Version2FileTakesItsStandoffFromWeldSections) {
  // Read as if it lay next to the demo, so that its relative paths resolve the same.
  auto v2 = project::parseProject(version2DemoText(0.021), demoCellFile().parent_path() / "v2.wcell");
  ASSERT_TRUE(v2.ok()) << v2.error().message;
  WeldProcedure expected;
  expected.standoff = 0.021;
  expectProceduresEqual(v2->workpiece.procedure, expected, "migrated");
  EXPECT_EQ(v2->workpiece.sections.standoff, 0.021);  // the goals keep theirs
  EXPECT_TRUE(v2->workpiece.sectionProcedures.empty());

  // The migrated cell is the demo but for the stand-off, and saves as the current version.
  auto demo = project::loadProject(demoCellFile());
  ASSERT_TRUE(demo.ok()) << demo.error().message;
  demo->workpiece.sections.standoff = 0.021;
  expectCellsEqual(*demo, *v2);
  TempDir dir;
  const auto saved = dir / "v3.wcell";
  ASSERT_TRUE(project::saveProject(*v2, saved).ok());
  const ordered_json j = readJson(saved);
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  EXPECT_EQ(j["workpiece"]["weld_procedure"]["standoff"], 0.021);
  EXPECT_EQ(j["workpiece"]["weld_sections"]["standoff"], 0.021);
}

TEST(WeldProcedureFileTest, Version2StandoffTheProcedureRejectsLeavesTheDefault) {
  TempDir dir;
  const auto file = dir / "v2.wcell";
  writeText(file, version2DemoText(0.0));  // valid for the goals of version 2, not for welding
  auto v2 = project::loadProject(file);
  ASSERT_TRUE(v2.ok()) << v2.error().message;
  EXPECT_EQ(v2->workpiece.procedure.standoff, WeldProcedure{}.standoff);
  EXPECT_EQ(v2->workpiece.sections.standoff, 0.0);
}

TEST(WeldProcedureFileTest, Version1FileMigratesThroughVersion2) {
  auto v1 = project::loadProject(sourceDir() / "tests/core/project/data/v1-cell.wcell");
  ASSERT_TRUE(v1.ok()) << v1.error().message;
  WeldProcedure expected;
  expected.standoff = v1->workpiece.sections.standoff;  // the default unless the file had one
  expectProceduresEqual(v1->workpiece.procedure, expected, "version 1");
}

struct BadProcedure {
  const char* label;
  const char* workpiece;  ///< JSON members added to {"mesh": "p.stl"}
  std::string expected;   ///< substring of the message after "<file>: "
};

class BadProcedureInFile : public ::testing::TestWithParam<BadProcedure> {};

TEST_P(BadProcedureInFile, FailsNamingFileFieldAndProblem) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  writeText(file, std::string(R"({"format": "weldcell-project", "version": 3, "robot": {"urdf": "a.urdf"},
    "workpiece": {"mesh": "p.stl", )") + GetParam().workpiece + "}}");
  auto r = project::loadProject(file);
  ASSERT_FALSE(r.ok());
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind(file.string() + ": " + GetParam().expected, 0), 0u) << m;
}

INSTANTIATE_TEST_SUITE_P(
    WeldProcedureFileTest, BadProcedureInFile,
    ::testing::Values(
        BadProcedure{"NegativeTravelSpeed", R"("weld_procedure": {"travel_speed": -0.005})",
                     "workpiece.weld_procedure.travel_speed: must be positive [m/s], found -0.005"},
        BadProcedure{"UnknownWeaveShape", R"("weld_procedure": {"weave": {"shape": "zag"}})",
                     "workpiece.weld_procedure.weave.shape: unknown value \"zag\" (one of none, zigzag, triangle)"},
        BadProcedure{"EmptyPasses", R"("weld_procedure": {"passes": []})",
                     "workpiece.weld_procedure.passes: must hold at least one pass"},
        BadProcedure{"PassAngle", R"("weld_procedure": {"passes": [{}, {"work_angle_offset_deg": 50}]})",
                     "workpiece.weld_procedure.passes[1].work_angle_offset_deg: must be within (-45, 45), found 50"},
        BadProcedure{"PassesNotAnArray", R"("weld_procedure": {"passes": {}})",
                     "workpiece.weld_procedure.passes: expected an array"},
        BadProcedure{"TravelSpeedAString", R"("weld_procedure": {"travel_speed": "fast"})",
                     "workpiece.weld_procedure.travel_speed: expected a number, found a string"},
        BadProcedure{"UnknownRule", R"("weld_procedure": {"work_angle_rule": "fixed"})",
                     "workpiece.weld_procedure.work_angle_rule: unknown value \"fixed\" (one of bisector)"},
        BadProcedure{"WeaveWithoutFrequency", R"("weld_procedure": {"weave": {"shape": "zigzag", "width": 0.004}})",
                     "workpiece.weld_procedure.weave.frequency_hz: must be positive [Hz] when weave.shape is \"zigzag\""},
        BadProcedure{"ProcedureNotAnObject", R"("weld_procedure": 3)", "workpiece.weld_procedure: expected an object"},
        BadProcedure{"OverrideTooFast", R"("section_procedures": {"b0_crown_heel": {"travel_speed": 5}})",
                     "workpiece.section_procedures.b0_crown_heel.travel_speed: must be at most 0.1 [m/s], found 5"},
        BadProcedure{"OverrideNotAnObject", R"("section_procedures": {"b0_saddle": []})",
                     "workpiece.section_procedures.b0_saddle: expected an object, found an array"},
        BadProcedure{"OverridesNotAnObject", R"("section_procedures": [])",
                     "workpiece.section_procedures: expected an object, found an array"},
        BadProcedure{"EmptySectionId", R"("section_procedures": {"": {}})",
                     "workpiece.section_procedures: a section id must not be empty"}),
    [](const auto& p) { return std::string(p.param.label); });

TEST(WeldProcedureFileTest, NothingIsWrittenOnAFailedSave) {
  TempDir dir;
  Cell bad = makeFullCell(dir.path());
  bad.workpiece.procedure.travelSpeed = -0.005;
  const auto file = dir / "cell.wcell";
  const Status st = project::saveProject(bad, file);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("not saved: workpiece.weld_procedure.travel_speed: must be positive [m/s]"),
            std::string::npos)
      << st.error().message;
  EXPECT_FALSE(std::filesystem::exists(file));

  // Over an existing project, a bad override leaves the old file as it was.
  const Cell good = makeFullCell(dir.path());
  ASSERT_TRUE(project::saveProject(good, file).ok());
  const std::string before = readFile(file).value();
  Cell badOverride = good;
  badOverride.workpiece.sectionProcedures["b0_saddle"] = good.workpiece.procedure;
  badOverride.workpiece.sectionProcedures["b0_saddle"].passes.clear();
  const Status st2 = project::saveProject(badOverride, file);
  ASSERT_FALSE(st2.ok());
  EXPECT_NE(st2.error().message.find("workpiece.section_procedures.b0_saddle.passes: must hold at least one pass"),
            std::string::npos)
      << st2.error().message;
  EXPECT_EQ(readFile(file).value(), before);
}

}  // namespace
}  // namespace weldcell::test
