// One seam code for both joints: the parametric joint through JointGeometry bit for bit as
// before, and a found joint made of the parametric joint's exact tubes with the same seams,
// sections and weld-section names, in any file frame.
#include "geometry/JointGeometry.hpp"

#include <gtest/gtest.h>

#include "FoundJointFixtures.hpp"
#include "common/Units.hpp"
#include "geometry/SeamGeometry.hpp"
#include "geometry/WeldSection.hpp"

namespace weldcell::geometry {
namespace joint_geometry_test {

using P = TubularJointParameters;

/// The parametric joint's tubes as a cylinder fit or a STEP reader would report them.
FoundJoint exactTubes(const P& p) {
  FoundJoint j;
  j.chord.axisPoint = Eigen::Vector3d::Zero();
  j.chord.axis = Eigen::Vector3d::UnitX();
  j.chord.radius = 0.5 * p.chordOuterDiameter;
  j.chord.halfLength = 0.5 * p.chordLength;
  j.chord.wallThickness = p.chordWallThickness;
  auto axes = resolveBraces(p);
  EXPECT_TRUE(axes.ok());
  for (std::size_t i = 0; i < axes->size(); ++i) {
    const BraceAxis& a = (*axes)[i];
    double lo = 1e300;
    for (int k = 0; k < 3600; ++k) lo = std::min(lo, seamAxialCoordinate(a, a.outerRadius, j.chord.radius, 2 * units::kPi * k / 3600));
    FoundTube t;
    t.axis = a.d;
    t.radius = a.outerRadius;
    t.halfLength = 0.5 * (a.length - lo);
    t.axisPoint = a.origin + (lo + t.halfLength) * a.d;
    t.wallThickness = p.braces[i].wallThickness;
    j.braces.push_back(t);
  }
  return j;
}

FoundJoint movedJoint(FoundJoint j, const Pose& T) {
  for (FoundTube* t : {&j.chord}) {
    t->axisPoint = T * t->axisPoint;
    t->axis = T.linear() * t->axis;
  }
  for (auto& t : j.braces) {
    t.axisPoint = T * t.axisPoint;
    t.axis = T.linear() * t.axis;
  }
  return j;
}

void expectSamePoint(const SeamPoint& a, const SeamPoint& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.tangent, b.tangent);
  EXPECT_EQ(a.chordNormal, b.chordNormal);
  EXPECT_EQ(a.braceNormal, b.braceNormal);
}

TEST(JointGeometryTest, ParametricGeometryIsTheResolvedBracesInThePartFrame) {
  const P p = P::defaults(TubularJointType::K);
  auto g = jointGeometry(p);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_TRUE(g->chordFrameIsPartFrame());
  EXPECT_EQ(g->chordRadius, 0.25);
  EXPECT_EQ(g->chordLength, p.chordLength);
  ASSERT_EQ(g->braces.size(), 2u);
  ASSERT_EQ(g->braceWalls.size(), 2u);
  EXPECT_EQ(g->braceWalls[1], p.braces[1].wallThickness);
  auto axes = resolveBraces(p);
  EXPECT_EQ(g->braces[1].origin, (*axes)[1].origin);
  P bad = p;
  bad.gap = -1;
  EXPECT_FALSE(jointGeometry(bad).ok());
}

TEST(JointGeometryTest, ParametricOverloadsGiveTheGeometryOnesResultsBitForBit) {
  for (auto type : {TubularJointType::T, TubularJointType::Y, TubularJointType::K}) {
    const P p = P::defaults(type);
    auto g = jointGeometry(p);
    ASSERT_TRUE(g.ok());
    auto a = sampleSeam(p, 0, 97);
    auto b = sampleSeam(*g, 0, 97);
    ASSERT_TRUE(a && b);
    for (std::size_t k = 0; k < a->size(); ++k) expectSamePoint((*a)[k], (*b)[k]);
    auto sa = makeWeldSections(p, {.sectionsPerBrace = 6, .standoff = 0.01, .workAngle = 0.1, .travelAngle = 0.05});
    auto sb = makeWeldSections(*g, {.sectionsPerBrace = 6, .standoff = 0.01, .workAngle = 0.1, .travelAngle = 0.05});
    ASSERT_TRUE(sa && sb);
    ASSERT_EQ(sa->size(), sb->size());
    for (std::size_t k = 0; k < sa->size(); ++k) {
      EXPECT_EQ((*sa)[k].name, (*sb)[k].name);
      EXPECT_EQ((*sa)[k].T_part_approach.matrix(), (*sb)[k].T_part_approach.matrix());
    }
    auto ta = sampleSeamByArcLength(p, 0, -0.3, 1.2, 0.004);
    auto tb = sampleSeamByArcLength(*g, 0, -0.3, 1.2, 0.004);
    ASSERT_TRUE(ta && tb);
    ASSERT_EQ(ta->size(), tb->size());
    for (std::size_t k = 0; k < ta->size(); ++k) {
      expectSamePoint((*ta)[k].point, (*tb)[k].point);
      EXPECT_EQ((*ta)[k].arcLength, (*tb)[k].arcLength);
      EXPECT_EQ((*ta)[k].psi, (*tb)[k].psi);
    }
  }
}

TEST(JointGeometryTest, TheExactTubesOfAParametricJointGiveItsSeamsAndSectionNames) {
  for (auto type : {TubularJointType::T, TubularJointType::Y, TubularJointType::K}) {
    const P p = P::defaults(type);
    auto g = jointGeometry(exactTubes(p));
    ASSERT_TRUE(g.ok()) << g.error().message;
    EXPECT_TRUE(g->T_part_chord.isApprox(Pose::Identity(), 1e-12));
    for (int b = 0; b < static_cast<int>(p.braces.size()); ++b) {
      auto want = sampleSeam(p, b, 180);
      auto got = sampleSeam(*g, b, 180);
      ASSERT_TRUE(want && got);
      for (std::size_t k = 0; k < want->size(); ++k) {
        EXPECT_LT(((*want)[k].position - (*got)[k].position).norm(), 1e-9);
        EXPECT_LT(((*want)[k].chordNormal - (*got)[k].chordNormal).norm(), 1e-9);
        EXPECT_LT(((*want)[k].braceNormal - (*got)[k].braceNormal).norm(), 1e-9);
      }
    }
    auto sa = makeWeldSections(p);
    auto sb = makeWeldSections(*g);
    ASSERT_TRUE(sa && sb);
    ASSERT_EQ(sa->size(), sb->size());
    for (std::size_t k = 0; k < sa->size(); ++k) EXPECT_EQ((*sa)[k].name, (*sb)[k].name) << toString(type) << k;
  }
}

TEST(JointGeometryTest, AFoundJointInAnotherFrameHasTheMovedSeams) {
  const P p = P::defaults(TubularJointType::Y);
  const Pose T = test::found_joint::someFileFrame();
  auto g = jointGeometry(movedJoint(exactTubes(p), T));
  ASSERT_TRUE(g.ok()) << g.error().message;
  auto want = sampleSeam(p, 0, 120);
  auto got = sampleSeam(*g, 0, 120);
  ASSERT_TRUE(want && got);
  // The same curve; t starts at the same heel (an intrinsic place), so point by point.
  for (std::size_t k = 0; k < want->size(); ++k) {
    EXPECT_LT((T * (*want)[k].position - (*got)[k].position).norm(), 1e-9) << k;
    EXPECT_LT((T.linear() * (*want)[k].tangent - (*got)[k].tangent).norm(), 1e-9) << k;
  }
  auto stations = sampleSeamByArcLength(*g, 0, 0.0, 2 * units::kPi, 0.01);
  auto analytic = sampleSeamByArcLength(p, 0, 0.0, 2 * units::kPi, 0.01);
  ASSERT_TRUE(stations && analytic);
  EXPECT_NEAR(stations->back().arcLength, analytic->back().arcLength, 1e-9);
  EXPECT_NEAR(stations->back().psi, analytic->back().psi, 1e-9);
}

TEST(JointGeometryTest, RefusesFoundJointsItCannotUse) {
  FoundJoint j = exactTubes(P::defaults(TubularJointType::Y));
  FoundJoint none = j;
  none.braces.clear();
  EXPECT_FALSE(jointGeometry(none).ok());
  FoundJoint wide = j;
  wide.braces[0].radius = 0.3;
  auto e = jointGeometry(wide);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("braces[0].radius"), std::string::npos) << e.error().message;
  FoundJoint parallel = j;
  parallel.braces[0].axis = Eigen::Vector3d::UnitX();
  EXPECT_FALSE(jointGeometry(parallel).ok());
  FoundJoint nan = j;
  nan.chord.radius = std::nan("");
  e = jointGeometry(nan);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("chord.radius"), std::string::npos);
}

}  // namespace joint_geometry_test
}  // namespace weldcell::geometry
