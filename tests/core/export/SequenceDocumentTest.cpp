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
  seq.legs[0].planningTime = 0.25;
  seq.legs[0].icPos = 1.0;
  seq.legs[0].icOrient = 0.5;
  seq.legs[0].jointLength = 2.0;
  seq.legs[0].tcpLength = 0.75;
  seq.legs[1].planningTime = 0.5;
  seq.legs[1].icPos = 2.0;
  seq.legs[1].icOrient = 0.25;
  seq.legs[1].jointLength = 1.0;
  seq.legs[1].tcpLength = 0.5;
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
  EXPECT_DOUBLE_EQ(doc.costs.planningTime, 0.75);
  EXPECT_DOUBLE_EQ(doc.costs.icPos, 3.0);
  EXPECT_DOUBLE_EQ(doc.costs.icOrient, 0.75);
  EXPECT_DOUBLE_EQ(doc.costs.jointLength, 3.0);
  EXPECT_DOUBLE_EQ(doc.costs.tcpLength, 1.25);
  EXPECT_DOUBLE_EQ(doc.costs.duration, seq.trajectory.duration());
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
