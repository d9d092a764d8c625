#include "export/SequenceDocument.hpp"

#include <gtest/gtest.h>

#include "ExportFixture.hpp"

namespace weldcell::exporting {
namespace {

planning::SequenceResult twoLegs() {
  const auto doc = test::sampleDocument();
  planning::SequenceResult seq;
  seq.names = {"home -> a", "a -> b"};
  seq.legs.resize(2);
  seq.legs[0].planning_time_s = 0.25;
  seq.legs[0].ic_pos = 1.0;
  seq.legs[0].ic_orient = 0.5;
  seq.legs[0].joint_path_length = 2.0;
  seq.legs[0].tcp_path_length = 0.75;
  seq.legs[1].planning_time_s = 0.5;
  seq.legs[1].ic_pos = 2.0;
  seq.legs[1].ic_orient = 0.25;
  seq.legs[1].joint_path_length = 1.0;
  seq.legs[1].tcp_path_length = 0.5;
  seq.legs[0].status = planning::PlanStatus::Success;
  seq.legs[1].status = planning::PlanStatus::Success;
  seq.trajectory = doc.trajectory;
  seq.ok = true;
  seq.check.passed = true;
  seq.check.statesChecked = 42;
  return seq;
}

TEST(SequenceDocument, SumsTheLegsAndKeepsTheVerdict) {
  const auto robot = test::makeOpwRobot();
  ToolInfo tool;
  tool.T_flange_tcp = test::torchTcp();
  const auto seq = twoLegs();
  auto doc = makeSequenceDocument(*robot, tool, seq, "BiTRRT", "c_pos");
  EXPECT_EQ(doc.costs.planner, "BiTRRT");
  EXPECT_EQ(doc.costs.objective, "c_pos");
  EXPECT_DOUBLE_EQ(doc.costs.planning_time_s, 0.75);
  EXPECT_DOUBLE_EQ(doc.costs.ic_pos, 3.0);
  EXPECT_DOUBLE_EQ(doc.costs.ic_orient, 0.75);
  EXPECT_DOUBLE_EQ(doc.costs.joint_path_length, 3.0);
  EXPECT_DOUBLE_EQ(doc.costs.tcp_path_length, 1.25);
  EXPECT_DOUBLE_EQ(doc.costs.duration_s, seq.trajectory.duration());
  EXPECT_TRUE(doc.check.performed);
  EXPECT_TRUE(doc.check.passed);
  EXPECT_EQ(doc.check.summary, "passed (42 states checked)");
  EXPECT_EQ(doc.tcp.size(), seq.trajectory.points.size());
  EXPECT_TRUE(exportAllowed(doc, false).ok());
}

TEST(SequenceDocument, AFailedSequenceIsNotExportableWithoutForce) {
  const auto robot = test::makeOpwRobot();
  auto seq = twoLegs();
  seq.ok = false;
  seq.message = "a -> b: no solution";
  seq.legs.back().status = planning::PlanStatus::NoSolution;
  auto doc = makeSequenceDocument(*robot, {}, seq, "BiTRRT", "c_pos");
  EXPECT_FALSE(doc.check.performed);
  EXPECT_FALSE(doc.check.passed);
  EXPECT_EQ(doc.check.summary, "a -> b: no solution");
  EXPECT_FALSE(exportAllowed(doc, false).ok());
  EXPECT_TRUE(exportAllowed(doc, true).ok());
  EXPECT_TRUE(doc.checkOverridden);
}

}  // namespace
}  // namespace weldcell::exporting
