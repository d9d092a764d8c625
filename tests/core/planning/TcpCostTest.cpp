#include "planning/TcpCost.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "TestCell.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::planning {
namespace {

TEST(TcpCost, OrientationCostIsSignInvariant) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  Eigen::Quaterniond minusA = a;
  minusA.coeffs() *= -1;
  EXPECT_NEAR(orientationCost(a, a), 0.0, 1e-15);
  EXPECT_NEAR(orientationCost(a, minusA), 0.0, 1e-15);
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.3 + 1.0, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(orientationCost(a, b), 2 * std::sin(1.0 / 4), 1e-12);  // ||q(a) - q(a + u)|| = 2 sin(u / 4)
}

// A straight joint-space path that turns only joint 1 by D about the vertical axis: the TCP
// moves on a circle of radius rho, so c_pos(u) = 2 rho sin(u / 2) and c_orient(u) = 2 sin(u / 4)
// where u is the remaining angle, and IC = integral over u in [0, D]:
//   IC_pos = 4 rho (1 - cos(D / 2)),  IC_orient = 8 (1 - cos(D / 4)),  L = D,  TCP length = rho D.
TEST(TcpCost, StraightLinePathMatchesTheClosedForm) {
  auto robot = test::makeOpwRobot();
  const JointVector goal = test::goal1();
  const auto cost = TcpCostModel::forGoal(robot, test::torchTcp(), goal);
  const double rho = (kinematics::forwardKinematics(*robot, goal) * test::torchTcp()).translation().head<2>().norm();
  for (double D : {0.2, 1.0, 2.5}) {
    JointVector start = goal;
    start[0] -= D;
    const auto m = measurePath(cost, {start, goal}, 1e-3);
    EXPECT_NEAR(m.jointLength, D, 1e-12);
    EXPECT_NEAR(m.tcpLength, rho * D, 1e-5 * rho * D);
    EXPECT_NEAR(m.icPos, 4 * rho * (1 - std::cos(D / 2)), 1e-6) << "D = " << D;
    EXPECT_NEAR(m.icOrient, 8 * (1 - std::cos(D / 4)), 1e-6) << "D = " << D;
  }
}

TEST(TcpCost, IntegralIsAdditiveOverSegments) {
  auto robot = test::makeOpwRobot();
  const auto cost = TcpCostModel::forGoal(robot, test::torchTcp(), test::goal2());
  const JointVector a = test::home(), c = test::goal2();
  const JointVector b = 0.5 * (a + c);
  const auto whole = measurePath(cost, {a, c});
  const auto split = measurePath(cost, {a, b, c});
  EXPECT_NEAR(whole.icPos, split.icPos, 1e-4);
  EXPECT_NEAR(whole.icOrient, split.icOrient, 1e-4);
  EXPECT_GT(whole.icPos, 0.0);
  EXPECT_NEAR(cost.cPos(c), 0.0, 1e-12);
  EXPECT_EQ(cost.stateCost(ObjectiveType::Length, a), 0.0);
}

TEST(TcpCost, WeightedStateCostCombinesBothWithTheCellsWeights) {
  auto robot = test::makeOpwRobot();
  const auto cost = TcpCostModel::forGoal(robot, test::torchTcp(), test::goal2());
  const JointVector q = test::home();
  const double p = cost.cPos(q), o = cost.cOrient(q);
  ASSERT_GT(p, 0.01);
  ASSERT_GT(o, 0.01);
  EXPECT_NEAR(cost.stateCost(ObjectiveType::Weighted, q, {2.0, 0.5}), 2.0 * p + 0.5 * o, 1e-12);
  EXPECT_NEAR(cost.stateCost(ObjectiveType::Weighted, q, {1.0, 0.0}), cost.stateCost(ObjectiveType::CPos, q), 1e-12);
  EXPECT_NEAR(cost.stateCost(ObjectiveType::Weighted, q, {0.0, 1.0}), cost.stateCost(ObjectiveType::COrient, q), 1e-12);
  const auto both = cost.costs(q);
  EXPECT_EQ(both.first, p);
  EXPECT_EQ(both.second, o);
}

}  // namespace
}  // namespace weldcell::planning
