// Parameters, validation (errors name the parameter) and brace axes of tubular joints.
#include "geometry/TubularJoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/Units.hpp"
#include "geometry/Seam.hpp"

namespace weldcell::geometry {
namespace {

using P = TubularJointParameters;

std::string errorOf(const P& p) {
  const Status s = validate(p);
  return s.ok() ? std::string("<ok>") : s.error().message;
}

TEST(TubularJointTest, DefaultsAreValidAndOfOffshoreProportions) {
  for (auto type : {TubularJointType::T, TubularJointType::Y, TubularJointType::K}) {
    const P p = P::defaults(type);
    EXPECT_EQ(p.type, type);
    EXPECT_TRUE(validate(p).ok()) << toString(type) << ": " << errorOf(p);
    EXPECT_NEAR(p.chordOuterDiameter, 0.5, 0.05);
    for (const auto& b : p.braces) {
      EXPECT_GE(b.outerDiameter, 0.25);
      EXPECT_LE(b.outerDiameter, 0.3);
    }
  }
  EXPECT_EQ(P::defaults(TubularJointType::K).braces.size(), 2u);
  EXPECT_NEAR(P::defaults(TubularJointType::T).braces[0].angle, units::degToRad(90), 1e-12);
}

TEST(TubularJointTest, TypeNamesRoundTrip) {
  for (auto type : {TubularJointType::T, TubularJointType::Y, TubularJointType::K}) {
    auto parsed = parseTubularJointType(toString(type));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, type);
  }
  EXPECT_TRUE(parseTubularJointType("k").ok());
  auto bad = parseTubularJointType("X");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'X'"), std::string::npos);
}

TEST(TubularJointTest, BraceWiderThanChordIsRejected) {
  P p = P::defaults(TubularJointType::Y);
  p.braces[0].outerDiameter = 0.6;
  EXPECT_NE(errorOf(p).find("braces[0].outerDiameter"), std::string::npos) << errorOf(p);
  p.braces[0].outerDiameter = p.chordOuterDiameter;  // equal: the seam would be degenerate
  EXPECT_NE(errorOf(p).find("braces[0].outerDiameter"), std::string::npos);
}

TEST(TubularJointTest, AnglesOutsideTheRangeAreRejected) {
  P p = P::defaults(TubularJointType::Y);
  for (double deg : {0.0, -30.0, 91.0, 180.0, 5.0}) {
    p.braces[0].angle = units::degToRad(deg);
    EXPECT_NE(errorOf(p).find("braces[0].angle"), std::string::npos) << deg << ": " << errorOf(p);
  }
  p.braces[0].angle = std::nan("");
  EXPECT_NE(errorOf(p).find("braces[0].angle"), std::string::npos);
  P t = P::defaults(TubularJointType::T);
  t.braces[0].angle = units::degToRad(60);
  EXPECT_NE(errorOf(t).find("braces[0].angle"), std::string::npos);
}

TEST(TubularJointTest, BadThicknessesAndLengthsAreRejected) {
  P p = P::defaults(TubularJointType::K);
  p.chordWallThickness = -0.01;
  EXPECT_NE(errorOf(p).find("chordWallThickness"), std::string::npos);
  p = P::defaults(TubularJointType::K);
  p.chordWallThickness = 0.25;  // no bore
  EXPECT_NE(errorOf(p).find("chordWallThickness"), std::string::npos);
  p = P::defaults(TubularJointType::K);
  p.braces[1].wallThickness = -0.001;
  EXPECT_NE(errorOf(p).find("braces[1].wallThickness"), std::string::npos);
  p = P::defaults(TubularJointType::K);
  p.braces[1].wallThickness = 0.0;
  EXPECT_NE(errorOf(p).find("braces[1].wallThickness"), std::string::npos);
  p = P::defaults(TubularJointType::Y);
  p.chordOuterDiameter = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf(p).find("chordOuterDiameter"), std::string::npos);
  p = P::defaults(TubularJointType::Y);
  p.braces[0].length = 0.3;  // the 45 deg brace's heel is ~0.49 m along the axis
  EXPECT_NE(errorOf(p).find("braces[0].length"), std::string::npos) << errorOf(p);
  p = P::defaults(TubularJointType::Y);
  p.chordLength = 0.5;
  EXPECT_NE(errorOf(p).find("chordLength"), std::string::npos) << errorOf(p);
  p = P::defaults(TubularJointType::Y);
  p.braces[0].position = 0.9;  // footprint beyond the chord end
  EXPECT_NE(errorOf(p).find("chordLength"), std::string::npos) << errorOf(p);
}

TEST(TubularJointTest, BraceCountMustMatchTheType) {
  P p = P::defaults(TubularJointType::Y);
  p.braces.push_back(p.braces[0]);
  EXPECT_NE(errorOf(p).find("braces:"), std::string::npos);
  p = P::defaults(TubularJointType::K);
  p.braces.pop_back();
  EXPECT_NE(errorOf(p).find("braces:"), std::string::npos);
}

TEST(TubularJointTest, KGapTooSmallIsRejected) {
  P p = P::defaults(TubularJointType::K);
  for (double gap : {0.0, -0.02, -0.3}) {
    p.gap = gap;
    EXPECT_NE(errorOf(p).find("gap"), std::string::npos) << gap << ": " << errorOf(p);
  }
  p.gap = 0.0005;  // positive, but below what the model resolves
  EXPECT_NE(errorOf(p).find("gap"), std::string::npos);
  p.gap = 0.005;  // legal, but the welds overlap: valid with a warning
  EXPECT_TRUE(validate(p).ok()) << errorOf(p);
}

TEST(TubularJointTest, KBracePositionsFollowFromTheGap) {
  for (double gap : {0.02, 0.06, 0.2}) {
    P p = P::defaults(TubularJointType::K);
    p.gap = gap;
    auto axes = resolveBraces(p);
    ASSERT_TRUE(axes.ok()) << axes.error().message;
    const double R = 0.5 * p.chordOuterDiameter;
    // crown toes (t = pi) on the chord's top line, gap apart, symmetric about x = 0
    const SeamPoint toe0 = seamPoint((*axes)[0], (*axes)[0].outerRadius, R, units::kPi);
    const SeamPoint toe1 = seamPoint((*axes)[1], (*axes)[1].outerRadius, R, units::kPi);
    EXPECT_NEAR(toe0.position.z(), R, 1e-12);
    EXPECT_NEAR(toe0.position.y(), 0.0, 1e-12);
    EXPECT_NEAR(toe0.position.x(), -gap / 2, 1e-12);
    EXPECT_NEAR(toe1.position.x(), gap / 2, 1e-12);
    // braces lean away from each other, rising in +z
    EXPECT_LT((*axes)[0].d.x(), 0.0);
    EXPECT_GT((*axes)[1].d.x(), 0.0);
    EXPECT_GT((*axes)[0].d.z(), 0.0);
  }
}

TEST(TubularJointTest, BraceFramesAreRightHandedAndFollowTheAngle) {
  P p = P::defaults(TubularJointType::Y);
  p.braces[0].angle = units::degToRad(55);
  p.braces[0].position = 0.1;
  p.braces[0].lean = BraceLean::MinusX;
  auto axes = resolveBraces(p);
  ASSERT_TRUE(axes.ok());
  const BraceAxis& a = (*axes)[0];
  EXPECT_NEAR(std::acos(std::abs(a.d.x())), units::degToRad(55), 1e-12);
  EXPECT_LT(a.d.x(), 0.0);
  EXPECT_NEAR(a.origin.x(), 0.1, 1e-15);
  EXPECT_NEAR(a.e1.cross(a.e2).dot(a.d), 1.0, 1e-12);
  EXPECT_NEAR(a.e1.dot(a.d), 0.0, 1e-12);
  EXPECT_NEAR(a.e2.norm(), 1.0, 1e-12);
  EXPECT_LT(a.e1.x(), 0.0);  // the heel is on the lean side
  EXPECT_NEAR(a.innerRadius, a.outerRadius - p.braces[0].wallThickness, 1e-15);
}

}  // namespace
}  // namespace weldcell::geometry
