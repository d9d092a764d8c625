// The door to a controller: the dense check re-runs before export, the start must be the
// previous segment's end, and an override is written into the module's header.
#include "export/ExportGate.hpp"

#include <gtest/gtest.h>

#include "ExportFixture.hpp"
#include "common/Units.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"

namespace weldcell::exporting {
namespace {

using kinematics::JointVector;

TrajectoryDocument shortMove(const JointVector& from, const JointVector& to) {
  auto robot = test::makeOpwRobot();
  auto traj = planning::timeParameterize({from, to}, robot->velocityLimits(), robot->accelerationLimits(), 0.25,
                                         robot->activeJointNames())
                  .value();
  ToolInfo tool;
  tool.T_flange_tcp = test::torchTcp();
  return makeDocument(*robot, tool, traj);
}

TEST(ExportGate, APassingTrajectoryIsExportedWithTheFreshVerdict) {
  const auto world = test::makeCell();
  const JointVector a = test::home();
  JointVector b = a;
  b[0] += 0.1;
  auto doc = readJsonTrajectory(writeJsonTrajectory(shortMove(a, b), true).value(), "t.json").value();
  EXPECT_FALSE(writeRapid(doc).ok()) << "the verdict of the file alone is not enough";
  const auto report = recheck(doc, world, test::torchTcp());
  ASSERT_TRUE(report.passed) << report.summary();
  EXPECT_LE(report.maxJointStep, units::degToRad(0.5) + 1e-12);
  EXPECT_LE(report.maxTcpStep, 1e-3 + 1e-12);
  EXPECT_GT(report.statesChecked, 10u);
  const auto mod = writeRapid(doc);
  ASSERT_TRUE(mod.ok()) << mod.error().message;
  EXPECT_NE(mod->find("! Dense check: passed ("), std::string::npos) << *mod;
  EXPECT_EQ(mod->find("WARNING"), std::string::npos);
}

TEST(ExportGate, AFailingTrajectoryIsRefusedWithTheReasonUnlessOverridden) {
  const auto world = test::makeCell();
  JointVector b = test::home();
  b[0] += 0.1;
  auto doc = shortMove(test::home(), b);
  for (auto& p : doc.trajectory.points) {  // the same path 50 times faster: beyond the joint velocity limits
    p.t /= 50.0;
    p.qd *= 50.0;
  }
  doc.check = {true, true, "passed (claimed)", true};
  const auto report = recheck(doc, world, test::torchTcp());
  ASSERT_FALSE(report.passed);
  const auto refused = writeRapid(doc);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("failed the dense check"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("deg/s"), std::string::npos) << refused.error().message;
  RapidOptions o;
  o.force = true;
  const auto forced = writeRapid(doc, o);
  ASSERT_TRUE(forced.ok());
  EXPECT_NE(forced->find("! WARNING: exported with --force although the dense check failed: t = "), std::string::npos)
      << *forced;
}

TEST(ExportGate, TheStartMustBeThePreviousSegmentsEnd) {
  const auto world = test::makeCell();
  JointVector b = test::home();
  b[0] += 0.1;
  auto doc = shortMove(test::home(), b);
  RecheckOptions o;
  o.check.expectedStart = test::home();
  EXPECT_TRUE(recheck(doc, world, test::torchTcp(), o).passed);
  JointVector elsewhere = test::home();
  elsewhere[3] += 0.01;
  o.check.expectedStart = elsewhere;
  const auto report = recheck(doc, world, test::torchTcp(), o);
  ASSERT_FALSE(report.passed);
  ASSERT_FALSE(report.issues.empty());
  EXPECT_EQ(report.issues.front().kind, planning::CheckIssue::Kind::Start);
  EXPECT_NE(report.summary().find("previous segment's end"), std::string::npos) << report.summary();
  EXPECT_FALSE(writeRapid(doc).ok());
}

TEST(ExportGate, WrongJointNamesAndNonFiniteValuesFailTheCheck) {
  const auto world = test::makeCell();
  JointVector b = test::home();
  b[0] += 0.1;
  auto doc = shortMove(test::home(), b);
  doc.trajectory.jointNames[0] = "other";
  EXPECT_FALSE(recheck(doc, world, test::torchTcp()).passed);
  EXPECT_NE(doc.check.summary.find("joint_names"), std::string::npos) << doc.check.summary;
  doc = shortMove(test::home(), b);
  doc.trajectory.points[1].q[1] = std::numeric_limits<double>::quiet_NaN();
  const auto r = recheck(doc, world, test::torchTcp());
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.summary().find("not finite"), std::string::npos) << r.summary();
  doc = shortMove(test::home(), b);
  doc.trajectory.points.back().q[0] = 1e5;  // a jump no dense check can cover
  const auto far = recheck(doc, world, test::torchTcp());
  EXPECT_FALSE(far.passed);
}

}  // namespace
}  // namespace weldcell::exporting
