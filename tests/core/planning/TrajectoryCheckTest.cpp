#include "planning/TrajectoryCheck.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "TestCell.hpp"
#include "common/Units.hpp"
#include "planning/TimeParameterization.hpp"

namespace weldcell::planning {
namespace {

Trajectory timed(const collision::CollisionWorld& w, const std::vector<JointVector>& path) {
  const auto& r = w.robot();
  return timeParameterize(path, r.velocityLimits(), r.accelerationLimits(), 0.01, r.activeJointNames()).value();
}

TEST(TrajectoryCheck, PassesAFreeMotionAtFineSteps) {
  const auto world = test::makeCell();
  JointVector up = test::home();
  up[0] += 0.5;
  const auto report = checkTrajectory(world, test::torchTcp(), timed(world, {test::home(), up}));
  EXPECT_TRUE(report.passed) << report.summary();
  EXPECT_LE(report.maxJointStep, units::degToRad(0.5) + 1e-12);
  EXPECT_LE(report.maxTcpStep, 1e-3 + 1e-12);
  EXPECT_GT(report.statesChecked, 100u);  // a 0.5 rad swing at ~1 m radius needs > 500 one-mm steps
}

TEST(TrajectoryCheck, FindsACollisionBetweenSamplesAndNamesIt) {
  const auto world = test::makeCell();
  // both ends free, the straight joint motion between them sweeps the torch through the brace
  const JointVector a = test::goal2(), b = test::goal3();
  ASSERT_TRUE(world.isValid(a));
  ASSERT_TRUE(world.isValid(b));
  const auto report = checkTrajectory(world, test::torchTcp(), timed(world, {a, b}));
  ASSERT_FALSE(report.passed);
  EXPECT_EQ(report.issues.front().kind, CheckIssue::Kind::Collision);
  EXPECT_GT(report.issues.front().t, 0.0);
  EXPECT_NE(report.summary().find("collision"), std::string::npos) << report.summary();
}

TEST(TrajectoryCheck, FlagsVelocityAccelerationAndLimitViolations) {
  const auto world = test::makeCell();
  JointVector up = test::home();
  up[0] += 0.5;
  auto t = timed(world, {test::home(), up});
  for (auto& p : t.points) p.t *= 0.5;  // twice as fast as allowed
  const auto fast = checkTrajectory(world, test::torchTcp(), t);
  ASSERT_FALSE(fast.passed);
  bool vel = false, acc = false;
  for (const auto& i : fast.issues) {
    vel |= i.kind == CheckIssue::Kind::Velocity;
    acc |= i.kind == CheckIssue::Kind::Acceleration;
  }
  EXPECT_TRUE(vel);
  EXPECT_TRUE(acc);
  auto out = timed(world, {test::home(), up});
  out.points[3].q[1] = 3.0;  // joint 2 beyond +155 deg
  const auto lim = checkTrajectory(world, test::torchTcp(), out);
  ASSERT_FALSE(lim.passed);
  bool named = false;
  for (const auto& i : lim.issues)
    named |= i.kind == CheckIssue::Kind::PositionLimit && i.message.find("joint_2") != std::string::npos &&
             std::abs(i.t - out.points[3].t) < 1e-12;
  EXPECT_TRUE(named) << lim.summary();
  Trajectory empty;
  EXPECT_FALSE(checkTrajectory(world, test::torchTcp(), empty).passed);
}

}  // namespace
}  // namespace weldcell::planning
