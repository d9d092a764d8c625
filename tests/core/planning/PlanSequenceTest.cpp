#include "planning/PlanSequence.hpp"

#include <gtest/gtest.h>

#include "TestCell.hpp"

namespace weldcell::planning {
namespace {

TEST(PlanSequence, HomeThroughEveryWeldSectionIsCheckedAndLabelled) {
  const auto world = test::makeCell();
  SequenceRequest s;
  s.home = test::home();
  s.goals = {{"g1", {test::goal1()}}, {"g2", {test::goal2()}}, {"g3", {test::goal3()}}};
  s.returnHome = true;
  s.base.planner = PlannerType::BiTRRT;
  s.base.maxIterations = 200000;
  s.base.timeLimit = 20;
  s.base.seed = 5;
  const auto r = planSequence(world, test::torchTcp(), s);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.legs.size(), 4u);
  EXPECT_EQ(r.names[0], "home -> g1");
  EXPECT_EQ(r.names[3], "g3 -> home");
  EXPECT_TRUE(r.check.passed);
  double sum = 0;
  for (const auto& l : r.legs) sum += l.duration;
  EXPECT_NEAR(r.trajectory.duration(), sum, 1e-9);
  int approaches = 0;
  for (const auto& w : r.trajectory.waypoints) approaches += w.approach;
  EXPECT_EQ(approaches, 3);
  EXPECT_EQ(r.trajectory.waypoints.front().label, "home");
  EXPECT_TRUE(r.trajectory.points.back().q.isApprox(test::home()));
}

TEST(PlanSequence, StopsAtTheFirstFailingLegAndSaysWhich) {
  const auto world = test::makeCell();
  SequenceRequest s;
  s.home = test::home();
  s.goals = {{"g1", {test::goal1()}}, {"bad", {test::deg({0, 60, 0, 0, 30, 0})}}, {"g3", {test::goal3()}}};
  s.base.maxIterations = 100000;
  const auto r = planSequence(world, test::torchTcp(), s);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.legs.size(), 2u);
  EXPECT_EQ(r.legs[1].status, PlanStatus::GoalInCollision);
  EXPECT_NE(r.message.find("g1 -> bad"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace weldcell::planning
