// The joint from a list of tubes: chord, braces in order, what is left out and why, eccentric
// braces, and the refusals (one tube, an overhanging brace, braces landing on each other).
#include "geometry/JointFromTubes.hpp"

#include <gtest/gtest.h>

#include "common/Units.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Seam.hpp"

namespace weldcell::geometry {
namespace joint_from_tubes_test {

FoundTube chordTube() {
  FoundTube t;
  t.axisPoint = Eigen::Vector3d(0.1, 0.0, 0.0);
  t.axis = Eigen::Vector3d::UnitX();
  t.radius = 0.25;
  t.halfLength = 1.2;
  return t;
}

/// A brace standing on the chord (chord axis = x through the origin), its axis through
/// (x, offset along the side) in direction `d`, from near its seam to `length` along d.
FoundTube brace(double x, const Eigen::Vector3d& d, double radius, double offset = 0.0, double length = 0.9) {
  FoundTube t;
  t.axis = d.normalized();
  t.radius = radius;
  const Eigen::Vector3d origin(x, offset, 0.0);
  // From the lowest point of its seam on the chord to `length`.
  BraceAxis a;
  a.origin = origin;
  a.d = t.axis;
  a.e1 = (std::abs(a.d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(a.d).normalized();
  a.e2 = a.d.cross(a.e1);
  double nearEnd = 1e300;
  for (int k = 0; k < 720; ++k) nearEnd = std::min(nearEnd, seamAxialCoordinate(a, radius, 0.25, 2 * units::kPi * k / 720));
  t.halfLength = 0.5 * (length - nearEnd);
  t.axisPoint = origin + (nearEnd + t.halfLength) * t.axis;
  return t;
}

Eigen::Vector3d up() { return Eigen::Vector3d::UnitZ(); }
Eigen::Vector3d leaning(double deg, double lean) {
  return {lean * std::cos(units::degToRad(deg)), 0.0, std::sin(units::degToRad(deg))};
}

TEST(JointFromTubesTest, TheWidestIsTheChordAndTheBracesComeInOrderAlongIt) {
  // An X (above and below) and a multiplanar brace on the side, given out of order.
  std::vector<FoundTube> tubes{brace(0.6, -up(), 0.1), brace(-0.5, up(), 0.1), chordTube(), brace(0.6, up(), 0.1),
                               brace(-0.5, Eigen::Vector3d::UnitY(), 0.08)};
  auto j = jointFromTubes(tubes, TubeSource::Step);
  ASSERT_TRUE(j.ok()) << j.error().message;
  EXPECT_EQ(j->source, TubeSource::Step);
  EXPECT_EQ(j->chord.radius, 0.25);
  ASSERT_EQ(j->braces.size(), 4u);
  EXPECT_NEAR(j->braces[0].axisPoint.x(), -0.5, 1e-12);
  EXPECT_NEAR(j->braces[2].axisPoint.x(), 0.6, 1e-12);
  // Every brace's axis points away from the chord.
  for (const auto& b : j->braces)
    EXPECT_GT(b.axis.dot(Eigen::Vector3d(0, b.axisPoint.y(), b.axisPoint.z())), 0.0);
  auto g = jointGeometry(*j);
  ASSERT_TRUE(g.ok());
  for (int b = 0; b < 4; ++b) ASSERT_TRUE(sampleSeam(*g, b, 36).ok());
}

TEST(JointFromTubesTest, AnEccentricBraceThatLandsOnTheChordIsABrace) {
  auto j = jointFromTubes({chordTube(), brace(0.0, up(), 0.1, 0.12)}, TubeSource::Mesh);
  ASSERT_TRUE(j.ok()) << j.error().message;
  auto g = jointGeometry(*j);
  ASSERT_TRUE(g.ok());
  EXPECT_NEAR(std::hypot(g->braces[0].origin.y(), g->braces[0].origin.z()), 0.12, 1e-9);
  // Its seam lies on both cylinders.
  auto seam = sampleSeam(*g, 0, 72);
  ASSERT_TRUE(seam.ok());
  for (const auto& p : *seam) {
    EXPECT_NEAR(std::hypot(p.position.y(), p.position.z()), 0.25, 1e-9);
    EXPECT_NEAR(std::hypot(p.position.x(), p.position.y() - 0.12), 0.1, 1e-9);
  }
  auto over = jointFromTubes({chordTube(), brace(0.0, up(), 0.1, 0.2)}, TubeSource::Mesh);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.error().message.find("eccentric by 200 mm and overhangs the chord"), std::string::npos)
      << over.error().message;
}

TEST(JointFromTubesTest, RefusesOneTubeAndBracesOnBraces) {
  auto one = jointFromTubes({chordTube()}, TubeSource::Mesh);
  ASSERT_FALSE(one.ok());
  EXPECT_NE(one.error().message.find("only one tube found"), std::string::npos) << one.error().message;
  EXPECT_NE(jointFromTubes({}, TubeSource::Mesh).error().message.find("no tube found"), std::string::npos);

  // Two braces whose footprints cross: an upright one and a 45 deg one leaning onto it.
  auto k = jointFromTubes({chordTube(), brace(0.0, up(), 0.1), brace(-0.2, leaning(45, 1.0), 0.1)}, TubeSource::Mesh);
  ASSERT_FALSE(k.ok());
  EXPECT_NE(k.error().message.find("brace 0 (tube 2"), std::string::npos) << k.error().message;
  EXPECT_NE(k.error().message.find("brace 1 (tube 1"), std::string::npos) << k.error().message;
  EXPECT_NE(k.error().message.find("overlap"), std::string::npos) << k.error().message;
}

TEST(JointFromTubesTest, TubesThatAreNotBracesAreLeftOutOrNamedWhenNothingIsLeft) {
  FoundTube parallel = chordTube();
  parallel.radius = 0.05;
  parallel.axisPoint = Eigen::Vector3d(0, 0.6, 0);
  FoundTube far = brace(0.0, up(), 0.1);
  far.axisPoint += Eigen::Vector3d(0, 2.0, 0);
  FoundTube floating = brace(0.0, up(), 0.1);
  floating.axisPoint += 0.5 * up();
  auto j = jointFromTubes({chordTube(), parallel, far, floating, brace(0.5, up(), 0.1)}, TubeSource::Mesh);
  ASSERT_TRUE(j.ok()) << j.error().message;
  EXPECT_EQ(j->braces.size(), 1u);
  auto none = jointFromTubes({chordTube(), parallel, far, floating}, TubeSource::Mesh);
  ASSERT_FALSE(none.ok());
  const std::string& m = none.error().message;
  EXPECT_NE(m.find("no tube ends on the chord"), std::string::npos) << m;
  EXPECT_NE(m.find("tube 1 (radius 50 mm) is parallel to the chord"), std::string::npos) << m;
  EXPECT_NE(m.find("tube 2 (radius 100 mm) does not touch the chord"), std::string::npos) << m;
  EXPECT_NE(m.find("tube 3 (radius 100 mm) ends"), std::string::npos) << m;
}

}  // namespace joint_from_tubes_test
}  // namespace weldcell::geometry
