#include "planning/CheckSpans.hpp"

#include <gtest/gtest.h>

#include "TestCell.hpp"
#include "TimedPath.hpp"
#include "planning/TimeParameterization.hpp"

namespace weldcell::planning {
namespace {

TEST(CheckSpans, NoneOnAFreeMotion) {
  const auto world = test::makeCell();
  JointVector up = test::home();
  up[0] += 0.5;
  EXPECT_TRUE(failingSpans(world, test::torchTcp(), test::timed(world, {test::home(), up})).empty());
}

TEST(CheckSpans, ACollisionSpanHoldsTheDenseCheckTimeAndEndsBeforeTheFreeGoal) {
  const auto world = test::makeCell();
  const auto traj = test::timed(world, {test::goal2(), test::goal3()});
  const auto report = checkTrajectory(world, test::torchTcp(), traj);
  ASSERT_FALSE(report.passed);
  const auto spans = failingSpans(world, test::torchTcp(), traj);
  ASSERT_FALSE(spans.empty());
  const CheckSpan* collision = nullptr;
  for (const auto& s : spans)
    if (s.kind == CheckIssue::Kind::Collision) collision = &s;
  ASSERT_NE(collision, nullptr);
  EXPECT_LE(collision->t0, report.issues.front().t + 1e-9);
  EXPECT_GE(collision->t1, report.issues.front().t - 1e-9);
  EXPECT_GT(collision->t1, collision->t0);
  EXPECT_GT(collision->t0, 0.0);                 // both ends are free
  EXPECT_LT(collision->t1, traj.duration());
  EXPECT_NE(collision->message.find("collision"), std::string::npos);
}

TEST(CheckSpans, ACollisionBetweenTwoFreeSamplesIsFoundByTheDenseSweep) {
  const auto world = test::makeCell();
  const auto dense = test::timed(world, {test::goal2(), test::goal3()});
  Trajectory coarse;  // only the two free ends: the contact lies between them
  coarse.jointNames = dense.jointNames;
  coarse.points = {dense.points.front(), dense.points.back()};
  coarse.points.back().t = 10.0;  // slow enough for every rate limit
  coarse.points.front().qd.setZero();
  coarse.points.back().qd.setZero();
  ASSERT_FALSE(world.firstCollision(coarse.points.front().q));
  ASSERT_FALSE(world.firstCollision(coarse.points.back().q));
  const auto spans = failingSpans(world, test::torchTcp(), coarse);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].kind, CheckIssue::Kind::Collision);
  EXPECT_NE(spans[0].message.find("collision"), std::string::npos);
}

TEST(CheckSpans, TooFastIsOneVelocitySpanOverTheCruise) {
  const auto world = test::makeCell();
  JointVector up = test::home();
  up[0] += 2.0;  // long enough for a cruise at the velocity limit
  auto t = test::timed(world, {test::home(), up});
  for (auto& p : t.points) {
    p.t *= 0.5;
    p.qd *= 2.0;
  }
  const auto spans = failingSpans(world, test::torchTcp(), t);
  int velocity = 0;
  for (const auto& s : spans)
    if (s.kind == CheckIssue::Kind::Velocity) {
      ++velocity;
      EXPECT_GT(s.t1 - s.t0, 0.2 * t.duration());
      EXPECT_NE(s.message.find("joint"), std::string::npos);
    }
  EXPECT_EQ(velocity, 1);
}

TEST(CheckSpans, AMalformedTrajectoryIsOneFormatSpan) {
  const auto world = test::makeCell();
  JointVector up = test::home();
  up[0] += 0.5;
  auto t = test::timed(world, {test::home(), up});
  t.points[3].t = t.points[2].t;
  const auto spans = failingSpans(world, test::torchTcp(), t);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].kind, CheckIssue::Kind::Format);
  EXPECT_DOUBLE_EQ(spans[0].t1, t.duration());
}

}  // namespace
}  // namespace weldcell::planning
