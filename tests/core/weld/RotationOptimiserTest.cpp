// The optimiser on maps built by hand, where the best joint path is known: least motion wins,
// the arm configuration never changes inside a piece, the joint-step bound holds, a section no
// continuous path covers is split, spans nothing reaches are reported with their reason, and the
// wrist's whole turns are chosen to stay within the limits.
#include <gtest/gtest.h>

#include "SyntheticMap.hpp"
#include "TestCell.hpp"
#include "common/Units.hpp"
#include "weld/RotationOptimiser.hpp"

namespace weldcell::weld {
namespace {

using kinematics::ArmConfiguration;
using kinematics::JointVector;
using units::degToRad;

constexpr ArmConfiguration kFront{false, false, false};
constexpr ArmConfiguration kFlipped{false, false, true};

void put(RotationMap& m, int i, int j, const JointVector& q, ArmConfiguration c = kFront) {
  MapCell& cell = m.at(i, j);
  cell.state = CellState::Reachable;
  cell.solutions.push_back({q, c});
}

JointVector q(double a1, double a4 = 0.0, double a5 = 60.0, double a6 = 0.0) {
  return test::deg({a1, 0.0, 0.0, a4, a5, a6});
}

const kinematics::RobotModel& robot() {
  static const auto r = test::makeOpwRobot();
  return *r;
}

TEST(RotationOptimiser, TakesTheColumnOfLeastJointMotion) {
  const int n = 20;
  auto map = test::emptyMap(n, 8);
  for (int i = 0; i < n; ++i) {
    put(map, i, 2, q(0.5 * i));                      // smooth: 0.5 deg per point
    put(map, i, 5, q(i % 2 ? 2.0 : -2.0));           // zig-zag: 4 deg per point
  }
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map);
  ASSERT_TRUE(sol.whole(n)) << sol.message;
  for (int c : sol.pieces.front().rotationIndex) EXPECT_EQ(c, 2);
  EXPECT_EQ(sol.message, "welded whole");
}

TEST(RotationOptimiser, MovesAcrossRotationsWhenTheColumnEnds) {
  // Column 3 for the first half, column 4 for the second: the path steps over between them.
  const int n = 10;
  auto map = test::emptyMap(n, 8);
  for (int i = 0; i < n; ++i) {
    if (i <= 5) put(map, i, 3, q(0.2 * i));
    if (i >= 5) put(map, i, 4, q(0.2 * i + 0.5));
  }
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map);
  ASSERT_TRUE(sol.whole(n)) << sol.message;
  const auto& cols = sol.pieces.front().rotationIndex;
  EXPECT_EQ(cols.front(), 3);
  EXPECT_EQ(cols.back(), 4);
}

TEST(RotationOptimiser, NeverChangesConfigurationInsideAPieceAndSplitsInstead) {
  // The front configuration covers points 0..12, the flipped wrist points 8..19 only.
  const int n = 20;
  auto map = test::emptyMap(n, 4);
  for (int i = 0; i < n; ++i) {
    if (i <= 12) put(map, i, 1, q(0.3 * i, 0, 40), kFront);
    if (i >= 8) put(map, i, 1, q(0.3 * i, 180, -40, 180), kFlipped);
  }
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map);
  ASSERT_EQ(sol.pieces.size(), 2u) << sol.message;
  EXPECT_TRUE(sol.gaps.empty()) << sol.message;
  EXPECT_EQ(sol.pieces[0].first, 0);
  EXPECT_EQ(sol.pieces[1].last, n - 1);
  // the pieces meet at one point: the arc goes off and on there, nothing of the seam is left
  EXPECT_EQ(sol.pieces[0].last, sol.pieces[1].first);
  EXPECT_GE(sol.pieces[1].first, 8);
  EXPECT_LE(sol.pieces[1].first, 12);
  EXPECT_EQ(sol.pieces[0].configuration, kFront);
  EXPECT_EQ(sol.pieces[1].configuration, kFlipped);
  for (const auto& p : sol.pieces)
    for (const auto& qi : p.q) EXPECT_EQ(qi[4] < 0, p.configuration.axis5Negative);
  EXPECT_NE(sol.message.find("arc off at s = "), std::string::npos) << sol.message;
}

TEST(RotationOptimiser, JointStepsStayWithinTheBoundPerMillimetre) {
  const int n = 30;
  auto map = test::emptyMap(n, 6);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 6; ++j) put(map, i, j, q(0.7 * i * (j + 1)));  // column j moves (0.7 (j+1)) deg per 2 mm
  OptimiserSettings s;
  s.maxJointStepPerMm = degToRad(1.5);  // 3 deg per 2-mm step: columns 0..3 qualify
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map, s);
  ASSERT_TRUE(sol.whole(n)) << sol.message;
  const auto& p = sol.pieces.front();
  for (std::size_t k = 1; k < p.q.size(); ++k) EXPECT_LE((p.q[k] - p.q[k - 1]).cwiseAbs().maxCoeff(), degToRad(3.0) + 1e-12);
  EXPECT_EQ(p.rotationIndex.front(), 0);  // the least motion
}

TEST(RotationOptimiser, ReportsTheSpanNothingReachesWithItsReason) {
  const int n = 20;
  auto map = test::emptyMap(n, 4);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i >= 7 && i <= 11) map.at(i, j).state = CellState::Colliding;
      else put(map, i, j, q(0.2 * i));
    }
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map);
  ASSERT_EQ(sol.gaps.size(), 1u);
  EXPECT_EQ(sol.gaps[0].first, 7);
  EXPECT_EQ(sol.gaps[0].last, 11);
  EXPECT_NEAR(sol.gaps[0].sFrom, 0.014, 1e-12);
  EXPECT_NEAR(sol.gaps[0].sTo, 0.022, 1e-12);
  EXPECT_EQ(sol.gaps[0].reason, "colliding at every rotation");
  ASSERT_EQ(sol.pieces.size(), 2u);
  EXPECT_EQ(sol.pieces[0].last, 6);
  EXPECT_EQ(sol.pieces[1].first, 12);
  EXPECT_FALSE(sol.whole(n));
  EXPECT_NE(sol.message.find("not welded 14.0..22.0 mm: colliding at every rotation"), std::string::npos) << sol.message;
}

TEST(RotationOptimiser, MixedStatesAreCountedInTheReason) {
  const int n = 4;
  auto map = test::emptyMap(n, 4);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 4; ++j) map.at(i, j).state = j < 3 ? CellState::OutOfLimits : CellState::Colliding;
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map);
  ASSERT_EQ(sol.gaps.size(), 1u);
  EXPECT_TRUE(sol.pieces.empty());
  EXPECT_EQ(sol.gaps[0].reason, "no usable rotation: 25 % colliding, 75 % out_of_limits");
}

TEST(RotationOptimiser, TheWristTurnsThroughPlusMinus180AndStaysWithinItsLimits) {
  // Axis 6 runs 170 -> 190 deg: the IK reports it wrapped to (-180, 180]; the optimiser
  // follows the short way and unwraps it continuously (limits +-400 deg).
  const int n = 21;
  auto map = test::emptyMap(n, 2);
  for (int i = 0; i < n; ++i) {
    double a6 = 170.0 + i;
    if (a6 > 180.0) a6 -= 360.0;
    put(map, i, 0, q(0.1 * i, 0, 60, a6));
  }
  const auto sol = optimiseRotation(robot(), test::straightPath(n), map);
  ASSERT_TRUE(sol.whole(n)) << sol.message;
  const auto& p = sol.pieces.front();
  for (std::size_t k = 1; k < p.q.size(); ++k) EXPECT_NEAR(p.q[k][5] - p.q[k - 1][5], degToRad(1.0), 1e-9);
  for (const auto& qi : p.q) EXPECT_TRUE(robot().withinLimits(qi)) << qi.transpose();
}

TEST(RotationOptimiser, AnEmptyMapIsReportedNotCrashed) {
  const auto sol = optimiseRotation(robot(), test::straightPath(0), test::emptyMap(0, 4));
  EXPECT_TRUE(sol.pieces.empty());
  EXPECT_FALSE(sol.message.empty());
}

}  // namespace
}  // namespace weldcell::weld
