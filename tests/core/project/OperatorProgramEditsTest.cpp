// The weld program's cell edits: procedures, rotation curves, the section order and skipped
// sections, each checked (section ids against the workpiece's, values validated) and named.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "common/Units.hpp"
#include "project/CellEdits.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

using units::degToRad;

const project::Cell& editDemo() {
  static const project::Cell c = project::loadProject(demoCellFile()).value();
  return c;
}

weld::RotationCurve editCurve(double deg) {
  weld::RotationCurve c;
  c.points = {{0.0, degToRad(deg)}, {0.05, degToRad(deg + 10.0)}};
  return c;
}

TEST(OperatorProgramEditsTest, SectionIdsAreTheModelsOnes) {
  auto ids = project::weldSectionIds(editDemo());
  ASSERT_TRUE(ids.ok()) << ids.error().message;
  ASSERT_EQ(ids->size(), 8u);  // the demo's K joint: two braces, four sections each
  EXPECT_EQ(ids->front(), "b0_crown_heel");
  EXPECT_NE(std::find(ids->begin(), ids->end(), "b1_saddle_+y"), ids->end());
  project::Cell mesh = editDemo();
  mesh.workpiece.joint.reset();
  mesh.workpiece.mesh = "/nowhere/part.stl";
  EXPECT_FALSE(project::weldSectionIds(mesh).ok());
  EXPECT_FALSE(project::setSectionSkipped(mesh, "b0_crown_heel", true).ok());
}

TEST(OperatorProgramEditsTest, AnUnknownSectionIsRefusedListingTheIds) {
  const auto r = project::setRotationCurve(editDemo(), "b7_nowhere", editCurve(0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no weld section 'b7_nowhere' (sections: b0_crown_heel, "), std::string::npos)
      << r.error().message;
  EXPECT_FALSE(project::setSectionProcedure(editDemo(), "b7_nowhere", weld::WeldProcedure{}).ok());
  EXPECT_FALSE(project::setSectionSkipped(editDemo(), "b7_nowhere", true).ok());
  EXPECT_FALSE(project::setProgramOrder(editDemo(), {"b0_crown_heel", "b7_nowhere"}).ok());
}

TEST(OperatorProgramEditsTest, ProceduresAreSetValidatedAndRemoved) {
  weld::WeldProcedure slow;
  slow.travelSpeed = 0.003;
  auto c = project::setWorkpieceProcedure(editDemo(), slow);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->workpiece.procedure.travelSpeed, 0.003);
  weld::WeldProcedure bad;
  bad.travelSpeed = 0.0;
  auto refused = project::setWorkpieceProcedure(editDemo(), bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("workpiece.weld_procedure: travel_speed"), std::string::npos) << refused.error().message;

  weld::WeldProcedure fast;
  fast.travelSpeed = 0.008;
  auto o = project::setSectionProcedure(*c, "b1_crown_toe", fast);
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_EQ(o->workpiece.procedureFor("b1_crown_toe").travelSpeed, 0.008);
  EXPECT_EQ(o->workpiece.procedureFor("b0_crown_toe").travelSpeed, 0.003);
  refused = project::setSectionProcedure(*c, "b1_crown_toe", bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("workpiece.section_procedures.b1_crown_toe: travel_speed"), std::string::npos)
      << refused.error().message;
  auto removed = project::setSectionProcedure(*o, "b1_crown_toe", std::nullopt);
  ASSERT_TRUE(removed.ok());
  EXPECT_TRUE(removed->workpiece.sectionProcedures.empty());
  EXPECT_EQ(removed->workpiece.procedureFor("b1_crown_toe").travelSpeed, 0.003);
}

TEST(OperatorProgramEditsTest, RotationCurvesAreSetValidatedAndRemoved) {
  auto c = project::setRotationCurve(editDemo(), "b0_saddle_+y", editCurve(30));
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->workpiece.rotationCurves.count("b0_saddle_+y"), 1u);
  EXPECT_EQ(c->workpiece.rotationCurves.at("b0_saddle_+y"), editCurve(30));
  EXPECT_TRUE(editDemo().workpiece.rotationCurves.empty()) << "the input is not changed";
  weld::RotationCurve backwards = editCurve(0);
  backwards.points[1].arcLength = 0.0;
  const auto refused = project::setRotationCurve(*c, "b0_saddle_+y", backwards);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("workpiece.rotation_curves.b0_saddle_+y: point 1: arc length"), std::string::npos)
      << refused.error().message;
  EXPECT_FALSE(project::setRotationCurve(*c, "b0_saddle_+y", weld::RotationCurve{}).ok()) << "no points";
  auto removed = project::setRotationCurve(*c, "b0_saddle_+y", std::nullopt);
  ASSERT_TRUE(removed.ok());
  EXPECT_TRUE(removed->workpiece.rotationCurves.empty());
}

TEST(OperatorProgramEditsTest, ProgramOrderAndSkippedSections) {
  auto c = project::setProgramOrder(editDemo(), {"b1_crown_heel", "b0_saddle_-y"});
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->workpiece.programOrder, (std::vector<std::string>{"b1_crown_heel", "b0_saddle_-y"}));
  const auto twice = project::setProgramOrder(editDemo(), {"b1_crown_heel", "b1_crown_heel"});
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().message.find("program_order: section 'b1_crown_heel' is listed twice"), std::string::npos)
      << twice.error().message;
  auto cleared = project::setProgramOrder(*c, {});
  ASSERT_TRUE(cleared.ok());
  EXPECT_TRUE(cleared->workpiece.programOrder.empty());

  auto s = project::setSectionSkipped(*c, "b0_crown_toe", true);
  ASSERT_TRUE(s.ok()) << s.error().message;
  s = project::setSectionSkipped(*s, "b0_crown_toe", true);  // twice: still one
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->workpiece.skippedSections, (std::set<std::string>{"b0_crown_toe"}));
  s = project::setSectionSkipped(*s, "b0_crown_toe", false);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->workpiece.skippedSections.empty());
}

}  // namespace
}  // namespace weldcell::test
