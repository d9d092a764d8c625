// The analytic seam: on both cylinders to 1e-9 m, with consistent tangents and normals.
#include "geometry/Seam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/Units.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;
using P = TubularJointParameters;

double distanceToChordAxis(const Eigen::Vector3d& p) {
  return std::hypot(p.y(), p.z());
}
double distanceToBraceAxis(const Eigen::Vector3d& p, const BraceAxis& a) {
  const Eigen::Vector3d v = p - a.origin;
  return (v - v.dot(a.d) * a.d).norm();
}

/// Seeded random joints of every type, within the valid range.
std::vector<P> randomJoints(int count) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<P> out;
  while (static_cast<int>(out.size()) < count) {
    const auto type = static_cast<TubularJointType>(out.size() % 3);
    P p = P::defaults(type);
    p.chordOuterDiameter = 0.3 + 0.9 * u(rng);
    p.chordWallThickness = 0.01 + 0.03 * u(rng);
    p.chordLength = 6.0;
    p.gap = 0.01 + 0.2 * u(rng);
    for (auto& b : p.braces) {
      b.outerDiameter = p.chordOuterDiameter * (0.2 + 0.78 * u(rng));
      b.wallThickness = 0.2 * b.outerDiameter * (0.1 + 0.9 * u(rng));
      b.angle = type == TubularJointType::T ? kPi / 2 : units::degToRad(15.0 + 75.0 * u(rng));
      b.length = 5.0;
      b.position = 0.2 * (u(rng) - 0.5);
      b.lean = u(rng) < 0.5 ? BraceLean::PlusX : BraceLean::MinusX;
    }
    if (validate(p).ok()) out.push_back(p);
  }
  return out;
}

TEST(SeamTest, PointsLieOnBothCylinders) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-4 * kPi, 4 * kPi);
  int checked = 0;
  for (const P& p : randomJoints(60)) {
    auto axes = resolveBraces(p);
    ASSERT_TRUE(axes.ok()) << axes.error().message;
    const double R = p.chordOuterDiameter / 2;
    for (const BraceAxis& a : *axes)
      for (int i = 0; i < 200; ++i) {
        const double t = angle(rng);
        for (double radius : {a.outerRadius, a.innerRadius}) {
          const SeamPoint s = seamPoint(a, radius, R, t);
          ASSERT_NEAR(distanceToChordAxis(s.position), R, 1e-9) << "t = " << t;
          ASSERT_NEAR(distanceToBraceAxis(s.position, a), radius, 1e-9) << "t = " << t;
          // on the brace's side of the chord, between the chord axis and the brace end
          ASSERT_GT(s.position.z(), 0.0);
          const double along = (s.position - a.origin).dot(a.d);
          ASSERT_GT(along, 0.0);
          ASSERT_LT(along, a.length);
          ++checked;
        }
      }
  }
  EXPECT_EQ(checked, 60 * 200 * 2 + 20 * 200 * 2);  // K joints have two braces
}

TEST(SeamTest, MatchesTheClassicSaddleCurve) {
  // x = x_b + lean (a cos phi + r cos t sin phi), y = lean r sin t, z = sqrt(R^2 - r^2 sin^2 t),
  // a = (z + r cos t cos phi) / sin phi.
  P p = P::defaults(TubularJointType::Y);
  p.braces[0].angle = units::degToRad(50);
  p.braces[0].position = 0.07;
  p.braces[0].lean = BraceLean::MinusX;
  auto axes = resolveBraces(p);
  ASSERT_TRUE(axes.ok());
  const double R = 0.25, r = p.braces[0].outerDiameter / 2, phi = units::degToRad(50), lean = -1;
  for (int k = 0; k < 36; ++k) {
    const double t = 2 * kPi * k / 36;
    const double z = std::sqrt(R * R - r * r * std::sin(t) * std::sin(t));
    const double a = (z + r * std::cos(t) * std::cos(phi)) / std::sin(phi);
    const Eigen::Vector3d expected(0.07 + lean * (a * std::cos(phi) + r * std::cos(t) * std::sin(phi)),
                                   lean * r * std::sin(t), z);
    EXPECT_LT((seamPoint((*axes)[0], r, R, t).position - expected).norm(), 1e-12) << t;
  }
}

TEST(SeamTest, NamedPointsOfATJoint) {
  const P p = P::defaults(TubularJointType::T);
  auto axes = resolveBraces(p);
  ASSERT_TRUE(axes.ok());
  const BraceAxis& a = (*axes)[0];
  const double R = 0.25, r = a.outerRadius;
  EXPECT_LT((seamPoint(a, r, R, 0).position - Eigen::Vector3d(r, 0, R)).norm(), 1e-12);     // crown heel
  EXPECT_LT((seamPoint(a, r, R, kPi).position - Eigen::Vector3d(-r, 0, R)).norm(), 1e-12);  // crown toe
  const Eigen::Vector3d saddle(0, r, std::sqrt(R * R - r * r));
  EXPECT_LT((seamPoint(a, r, R, kPi / 2).position - saddle).norm(), 1e-12);
  EXPECT_LT((seamPoint(a, r, R, 3 * kPi / 2).position - Eigen::Vector3d(0, -r, saddle.z())).norm(), 1e-12);
}

TEST(SeamTest, TangentsAndNormalsAreConsistent) {
  for (const P& p : randomJoints(15)) {
    auto axes = resolveBraces(p);
    ASSERT_TRUE(axes.ok());
    const double R = p.chordOuterDiameter / 2;
    for (const BraceAxis& a : *axes)
      for (int k = 0; k < 64; ++k) {
        const double t = 2 * kPi * k / 64 + 0.01;
        const SeamPoint s = seamPoint(a, a.outerRadius, R, t);
        EXPECT_NEAR(s.tangent.norm(), 1.0, 1e-12);
        EXPECT_NEAR(s.chordNormal.norm(), 1.0, 1e-12);
        EXPECT_NEAR(s.braceNormal.norm(), 1.0, 1e-12);
        // the tangent lies in both surfaces
        EXPECT_NEAR(s.tangent.dot(s.chordNormal), 0.0, 1e-9);
        EXPECT_NEAR(s.tangent.dot(s.braceNormal), 0.0, 1e-9);
        // outward normals: away from the chord axis, away from the brace axis
        EXPECT_NEAR(s.chordNormal.dot(Eigen::Vector3d(0, s.position.y(), s.position.z()) / R), 1.0, 1e-12);
        EXPECT_NEAR(s.braceNormal.dot(a.d), 0.0, 1e-12);
        EXPECT_GT(s.braceNormal.dot(s.position - a.origin), 0.0);
        // the tangent is the derivative of the position (central difference)
        const double dt = 1e-6;
        const Eigen::Vector3d fd =
            (seamPoint(a, a.outerRadius, R, t + dt).position - seamPoint(a, a.outerRadius, R, t - dt).position) /
            (2 * dt);
        EXPECT_GT(fd.normalized().dot(s.tangent), 1.0 - 1e-8);
      }
  }
}

TEST(SeamTest, SamplesAreClosedAndOrderedByT) {
  const P p = P::defaults(TubularJointType::K);
  for (int brace : {0, 1}) {
    auto seam = sampleSeam(p, brace, 48);
    ASSERT_TRUE(seam.ok()) << seam.error().message;
    ASSERT_EQ(seam->size(), 48u);
    for (std::size_t k = 0; k < seam->size(); ++k)
      EXPECT_NEAR((*seam)[k].t, 2 * kPi * static_cast<double>(k) / 48, 1e-15);
    auto axes = resolveBraces(p);
    const SeamPoint wrap = seamPoint((*axes)[static_cast<std::size_t>(brace)],
                                     (*axes)[static_cast<std::size_t>(brace)].outerRadius, 0.25, 2 * kPi);
    EXPECT_LT((wrap.position - seam->front().position).norm(), 1e-12);
  }
}

TEST(SeamTest, BadRequestsAreNamed) {
  const P p = P::defaults(TubularJointType::Y);
  auto few = sampleSeam(p, 0, 2);
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().message.find("count"), std::string::npos);
  auto none = sampleSeam(p, 1, 16);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("brace 1"), std::string::npos);
  P bad = p;
  bad.braces[0].angle = 0;
  auto invalid = sampleSeam(bad, 0, 16);
  ASSERT_FALSE(invalid.ok());
  EXPECT_NE(invalid.error().message.find("braces[0].angle"), std::string::npos);
}

}  // namespace
}  // namespace weldcell::geometry
