// The operator's rotation curve on maps built by hand: the curve's value between and beyond its
// control points, the checks of its points, the nearest column across the map's +-180 deg seam,
// the curve of a piece, and the followed joint path — the column nearest the curve at every
// point, one arm configuration (the least motion), refused where a cell on it is unusable, the
// configuration would change or a joint would step too fast, and a lazy map followed as the
// fully checked one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SyntheticMap.hpp"
#include "TestCell.hpp"
#include "common/Units.hpp"
#include "weld/CurveFollowing.hpp"

namespace weldcell::weld {
namespace {

using kinematics::ArmConfiguration;
using kinematics::JointVector;
using units::degToRad;

constexpr ArmConfiguration kCurveFront{false, false, false};
constexpr ArmConfiguration kCurveFlipped{false, false, true};

void add(RotationMap& m, int i, int j, const JointVector& q, ArmConfiguration c = kCurveFront, bool checked = true) {
  MapCell& cell = m.at(i, j);
  cell.state = CellState::Reachable;
  cell.solutions.push_back({q, c, checked});
}

/// Joint values in degrees: axis 1 carries the column's rotation, axis 5 keeps clear of the wrist singularity.
JointVector joints(double a1, double a5 = 60.0) { return test::deg({a1, 0.0, 0.0, 0.0, a5, 0.0}); }

const kinematics::RobotModel& curveRobot() {
  static const auto r = test::makeOpwRobot();
  return *r;
}

RotationCurve curve(std::initializer_list<std::pair<double, double>> mmDeg) {
  RotationCurve c;
  for (const auto& [mm, deg] : mmDeg) c.points.push_back({units::mmToM(mm), degToRad(deg)});
  return c;
}

/// A map every column of which is usable in both configurations at every point; column j's
/// front solution turns axis 1 by 0.1 deg per point plus j deg, the flipped one by 1 deg per point.
RotationMap everywhere(int n, int rotations) {
  auto m = test::emptyMap(n, rotations);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < rotations; ++j) {
      add(m, i, j, joints(0.1 * i + j), kCurveFront);
      add(m, i, j, joints(1.0 * i + j, -60.0), kCurveFlipped);
    }
  return m;
}

TEST(RotationCurve, IsLinearBetweenItsPointsAndConstantBeyond) {
  const auto c = curve({{10, 20}, {30, 60}, {40, 0}});
  EXPECT_NEAR(c.at(0.010), degToRad(20), 1e-12);
  EXPECT_NEAR(c.at(0.020), degToRad(40), 1e-12);
  EXPECT_NEAR(c.at(0.035), degToRad(30), 1e-12);
  EXPECT_NEAR(c.at(0.040), 0.0, 1e-12);
  EXPECT_NEAR(c.at(0.0), degToRad(20), 1e-12) << "before the first point: the first";
  EXPECT_NEAR(c.at(-1.0), degToRad(20), 1e-12);
  EXPECT_NEAR(c.at(0.5), 0.0, 1e-12) << "after the last point: the last";
  const auto one = curve({{5, -45}});
  EXPECT_NEAR(one.at(0.0), degToRad(-45), 1e-12);
  EXPECT_NEAR(one.at(1.0), degToRad(-45), 1e-12);
}

TEST(RotationCurve, ValidateNamesThePointAndTheProblem) {
  EXPECT_TRUE(validate(curve({{0, 0}, {10, 370 - 20}})).ok());
  const auto message = [](const RotationCurve& c) {
    const Status s = validate(c, "b0_crown_heel");
    return s ? std::string("ok") : s.error().message;
  };
  EXPECT_EQ(message(RotationCurve{}), "b0_crown_heel: needs at least one point");
  EXPECT_EQ(message(curve({{0, 0}, {-1, 0}})).rfind("b0_crown_heel: point 1: arc length: must not be negative", 0), 0u);
  EXPECT_NE(message(curve({{0, 0}, {10, 0}, {10, 5}})).find("point 2: arc length: must be greater than the previous"),
            std::string::npos);
  EXPECT_NE(message(curve({{0, 0}, {10, 361}})).find("point 1: rotation: must be in [-360, 360] deg"), std::string::npos);
  RotationCurve nan = curve({{0, 0}});
  nan.points[0].rotation = std::nan("");
  EXPECT_NE(message(nan).find("point 0: rotation: must be a finite number"), std::string::npos);
}

TEST(RotationCurve, NearestColumnWrapsAcrossTheMapsSeam) {
  const auto m = test::emptyMap(1, 72);  // -180, -175, ..., 175 deg
  EXPECT_EQ(nearestColumn(m, degToRad(-180.0)), 0);
  EXPECT_EQ(nearestColumn(m, degToRad(11.0)), 38);   // 10 deg
  EXPECT_EQ(nearestColumn(m, degToRad(176.0)), 71);  // 175 deg
  EXPECT_EQ(nearestColumn(m, degToRad(179.0)), 0) << "179 deg is 1 deg from -180";
  EXPECT_EQ(nearestColumn(m, degToRad(190.0)), 2) << "190 deg is -170";
  EXPECT_EQ(nearestColumn(m, degToRad(-350.0)), 38) << "-350 deg is 10";
}

TEST(RotationCurve, CurveOfAPieceSamplesItsRotationsUnwrapped) {
  const int n = 21;
  const auto path = test::straightPath(n);
  const auto m = test::emptyMap(n, 72);
  WeldPiece piece;
  piece.first = 0;
  piece.last = n - 1;
  for (int i = 0; i < n; ++i) piece.rotationIndex.push_back((66 + i / 2) % 72);  // 150 deg rising over the seam to 200 = -160
  const auto c = curveOf(path, m, piece, 5);
  ASSERT_EQ(c.points.size(), 5u);
  EXPECT_TRUE(validate(c).ok());
  EXPECT_NEAR(c.points.front().arcLength, 0.0, 1e-12);
  EXPECT_NEAR(c.points.back().arcLength, 0.040, 1e-12);
  EXPECT_NEAR(c.points[2].arcLength, 0.020, 1e-12);
  // continuous through +-180 deg: each point the rotation of its path point, up to whole turns
  for (const auto& p : c.points) {
    const int i = static_cast<int>(std::lround(p.arcLength / 0.002));
    EXPECT_EQ(nearestColumn(m, p.rotation), piece.rotationIndex[static_cast<std::size_t>(i)]);
  }
  for (std::size_t k = 1; k < c.points.size(); ++k)
    EXPECT_LT(std::abs(c.points[k].rotation - c.points[k - 1].rotation), degToRad(30.0)) << "no jump of a turn";
  // a piece of two points gives two control points, however many are asked for
  WeldPiece two;
  two.first = 3;
  two.last = 4;
  two.rotationIndex = {10, 11};
  EXPECT_EQ(curveOf(path, m, two, 5).points.size(), 2u);
}

TEST(RotationCurve, FollowsTheNearestColumnInTheConfigurationOfLeastMotion) {
  const int n = 20;
  const auto path = test::straightPath(n);
  auto m = everywhere(n, 36);  // 10 deg columns
  // from 0 deg at the start to 30 deg at 38 mm: columns 18 .. 21
  const auto c = curve({{0, 0}, {38, 30}});
  auto sol = followRotationCurve(curveRobot(), path, m, c);
  ASSERT_TRUE(sol.ok()) << sol.error().message;
  ASSERT_TRUE(sol->whole(n)) << sol->message;
  EXPECT_EQ(sol->message, "follows the operator's rotation curve");
  const auto& piece = sol->pieces.front();
  EXPECT_EQ(piece.configuration, kCurveFront) << "0.1 deg per point beats 1 deg per point";
  ASSERT_EQ(piece.rotationIndex.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int expected = nearestColumn(m, c.at(path.points[static_cast<std::size_t>(i)].station.arcLength));
    EXPECT_EQ(piece.rotationIndex[static_cast<std::size_t>(i)], expected) << "point " << i;
    EXPECT_TRUE(piece.q[static_cast<std::size_t>(i)].isApprox(m.at(i, expected).solutions.front().q)) << "point " << i;
  }
  EXPECT_EQ(piece.rotationIndex.front(), 18);
  EXPECT_EQ(piece.rotationIndex.back(), 21);
  EXPECT_GT(piece.cost, 0.0);
}

TEST(RotationCurve, AConfigurationMissingSomewhereIsNotTaken) {
  const int n = 12;
  const auto path = test::straightPath(n);
  auto m = everywhere(n, 36);
  // the front configuration (the cheaper) is missing at point 7 of the curve's column: the flipped one is followed
  auto& sols = m.at(7, 20).solutions;
  sols.erase(std::remove_if(sols.begin(), sols.end(), [](const MapSolution& s) { return s.configuration == kCurveFront; }),
             sols.end());
  auto sol = followRotationCurve(curveRobot(), path, m, curve({{0, 20}}));
  ASSERT_TRUE(sol.ok()) << sol.error().message;
  EXPECT_EQ(sol->pieces.front().configuration, kCurveFlipped);
  // without the flipped one at point 9 no configuration runs through: refused where the last one ends
  auto& more = m.at(9, 20).solutions;
  more.erase(std::remove_if(more.begin(), more.end(), [](const MapSolution& s) { return s.configuration == kCurveFlipped; }),
             more.end());
  auto refused = followRotationCurve(curveRobot(), path, m, curve({{0, 20}}));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "rotation curve: at s = 18 mm the rotation 20 deg changes the arm configuration");
}

TEST(RotationCurve, AnUnusableCellOnTheCurveIsRefusedWithItsState) {
  const int n = 12;
  const auto path = test::straightPath(n);
  auto m = everywhere(n, 36);
  MapCell& bad = m.at(5, 21);  // 30 deg at 10 mm
  bad.solutions.clear();
  bad.state = CellState::Colliding;
  bad.contact = "tool - workpiece";
  auto sol = followRotationCurve(curveRobot(), path, m, curve({{0, 30}}));
  ASSERT_FALSE(sol.ok());
  EXPECT_EQ(sol.error().message, "rotation curve: at s = 10 mm the rotation 30 deg is colliding (tool - workpiece)");
  m.at(3, 21) = MapCell{};  // Unreachable, earlier on the same column: named first
  m.at(3, 21).state = CellState::OutOfLimits;
  sol = followRotationCurve(curveRobot(), path, m, curve({{0, 30}}));
  ASSERT_FALSE(sol.ok());
  EXPECT_EQ(sol.error().message, "rotation curve: at s = 6 mm the rotation 30 deg is out of limits");
  // a curve that leaves that column before it is followed
  EXPECT_TRUE(followRotationCurve(curveRobot(), path, m, curve({{0, 0}, {4, 0}, {8, 40}})).ok());
}

TEST(RotationCurve, AJointSteppingOverTheBoundIsRefused) {
  const int n = 10;
  const auto path = test::straightPath(n);
  auto m = test::emptyMap(n, 36);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 36; ++j) add(m, i, j, joints(0.2 * i + 2.0 * j));  // a column further is 2 deg of axis 1
  // 0 deg until 8 mm, 30 deg from 10 mm: three columns in 2 mm, 6 deg of axis 1 = 3 deg/mm
  auto sol = followRotationCurve(curveRobot(), path, m, curve({{8, 0}, {10, 30}}));
  ASSERT_FALSE(sol.ok());
  EXPECT_EQ(sol.error().message, "rotation curve: at s = 10 mm the rotation 30 deg: joint 1 steps 3.1 deg/mm (limit 2 deg/mm)");
  OptimiserSettings loose;
  loose.maxJointStepPerMm = degToRad(4.0);
  EXPECT_TRUE(followRotationCurve(curveRobot(), path, m, curve({{8, 0}, {10, 30}}), nullptr, loose).ok());
}

TEST(RotationCurve, ALazyMapIsFollowedAsTheFullyCheckedOne) {
  // "Collisions": the front configuration at 20 deg from point 4 on, and everything at 40 deg from point 6.
  const int n = 12;
  const auto path = test::straightPath(n);
  // The map's solutions carry their point and column in axes 2 and 3 (degrees), so the check can tell.
  const auto make = [&](bool lazy) {
    auto m = test::emptyMap(n, 36);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 36; ++j) {
        const JointVector f = test::deg({0.1 * i + j, static_cast<double>(i), static_cast<double>(j), 0, 60, 0});
        const JointVector b = test::deg({1.0 * i + j, static_cast<double>(i), static_cast<double>(j), 0, -60, 0});
        const bool fHits = (j == 20 && i >= 4) || (j == 22 && i >= 6);
        const bool bHits = j == 22 && i >= 6;
        if (lazy || !fHits) add(m, i, j, f, kCurveFront, !lazy);
        if (lazy || !bHits) add(m, i, j, b, kCurveFlipped, !lazy);
        if (!lazy && m.at(i, j).solutions.empty()) {
          m.at(i, j).state = CellState::Colliding;
          m.at(i, j).contact = "torch - fixture";
        }
      }
    return m;
  };
  int checks = 0;
  ReachContext ctx;
  ctx.collisionFree = [&](const JointVector& q) {
    ++checks;
    const int i = static_cast<int>(std::lround(units::radToDeg(q[1])));
    const int j = static_cast<int>(std::lround(units::radToDeg(q[2])));
    const bool front = q[4] > 0;
    return !((front && j == 20 && i >= 4) || (j == 22 && i >= 6));
  };
  ctx.contactAt = [](const JointVector&) { return std::string("torch - fixture"); };
  for (const auto& c : {curve({{0, 20}}), curve({{0, 0}, {22, 20}}), curve({{0, 40}}), curve({{0, 30}, {22, 40}})}) {
    auto full = make(false);
    auto lazy = make(true);
    const auto a = followRotationCurve(curveRobot(), path, full, c, &ctx);
    checks = 0;
    const auto b = followRotationCurve(curveRobot(), path, lazy, c, &ctx);
    ASSERT_EQ(a.ok(), b.ok()) << (a.ok() ? b.error().message : a.error().message);
    if (!a.ok()) {
      EXPECT_EQ(a.error().message, b.error().message);
      continue;
    }
    const auto& pa = a->pieces.front();
    const auto& pb = b->pieces.front();
    EXPECT_EQ(pa.configuration, pb.configuration);
    EXPECT_EQ(pa.rotationIndex, pb.rotationIndex);
    ASSERT_EQ(pa.q.size(), pb.q.size());
    for (std::size_t k = 0; k < pa.q.size(); ++k) EXPECT_TRUE(pa.q[k].isApprox(pb.q[k]));
    EXPECT_NEAR(pa.cost, pb.cost, 1e-12);
    EXPECT_LE(checks, 3 * n) << "checks only along the curve";
    for (int i = 0; i < n; ++i)  // the followed solutions are now checked in the lazy map
      for (const auto& s : lazy.at(i, pb.rotationIndex[static_cast<std::size_t>(i)]).solutions)
        if (s.configuration == pb.configuration) {
          EXPECT_TRUE(s.collisionChecked);
        }
  }
  // the first curve (constant 20 deg) is followed in the flipped configuration: the front one collides
  auto lazy = make(true);
  const auto sol = followRotationCurve(curveRobot(), path, lazy, curve({{0, 20}}), &ctx);
  ASSERT_TRUE(sol.ok()) << sol.error().message;
  EXPECT_EQ(sol->pieces.front().configuration, kCurveFlipped);
  // 40 deg is refused at 12 mm, colliding, with the contact
  auto again = make(true);
  const auto refused = followRotationCurve(curveRobot(), path, again, curve({{0, 40}}), &ctx);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "rotation curve: at s = 12 mm the rotation 40 deg is colliding (torch - fixture)");
}

TEST(RotationCurve, BadInputIsRefused) {
  const auto path = test::straightPath(5);
  auto m = everywhere(5, 36);
  EXPECT_FALSE(followRotationCurve(curveRobot(), path, m, RotationCurve{}).ok());
  auto small = everywhere(4, 36);
  const auto r = followRotationCurve(curveRobot(), path, small, curve({{0, 0}}));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("does not cover the path"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace weldcell::weld
