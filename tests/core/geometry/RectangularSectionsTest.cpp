// Rectangular hollow sections (RHS): the seam of a rectangular brace on a rectangular chord's
// face against the analytic polygon (the brace prism met with the face plane), its normals and
// dihedral angles, the joint checks (overhang, a turned brace, a matched flush brace), the
// sections found in meshes written here (T and Y, through STL), and the real third-party tee of
// two square tubes in ../shared/data (skipped when absent).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "TestData.hpp"
#include "common/Units.hpp"
#include "geometry/JointFromTubes.hpp"
#include "geometry/JointSeams.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/RectangularTubeFit.hpp"
#include "geometry/Seam.hpp"
#include "geometry/SeamGeometry.hpp"
#include "geometry/WeldSection.hpp"

namespace weldcell::geometry {
namespace rectangular_sections_test {

using units::degToRad;
using units::kPi;

/// The chord: 200 mm wide (y) x 150 mm high (z), 10 mm wall, 2 m along x.
constexpr double kChordHalfY = 0.1, kChordHalfZ = 0.075, kWall = 0.01, kChordHalfLength = 1.0;

FoundTube chordTube() {
  FoundTube t;
  t.section = TubeSection::Rectangular;
  t.axis = Eigen::Vector3d::UnitX();
  t.widthDirection = Eigen::Vector3d::UnitY();
  t.halfWidth = kChordHalfY;
  t.halfHeight = kChordHalfZ;
  t.radius = std::hypot(kChordHalfY, kChordHalfZ);
  t.halfLength = kChordHalfLength;
  t.wallThickness = kWall;
  return t;
}

/// A brace in the x-z plane at `angle` to the chord, its axis through (x, 0, top face), half
/// sides a (in the x-z plane, across its axis) and b (along y), `length` from the face along its axis.
struct BraceSpec {
  double x = 0.0, angle = kPi / 2, a = 0.05, b = 0.04, length = 0.4;
  [[nodiscard]] Eigen::Vector3d d() const { return {std::cos(angle), 0.0, std::sin(angle)}; }
  [[nodiscard]] Eigen::Vector3d w1() const { return {std::sin(angle), 0.0, -std::cos(angle)}; }
  [[nodiscard]] Eigen::Vector3d base() const { return {x, 0.0, kChordHalfZ}; }
};

FoundTube braceTube(const BraceSpec& s) {
  FoundTube t;
  t.section = TubeSection::Rectangular;
  t.axis = s.d();
  t.widthDirection = s.w1();
  t.halfWidth = s.a;
  t.halfHeight = s.b;
  t.radius = std::hypot(s.a, s.b);
  t.halfLength = 0.5 * s.length;
  t.axisPoint = s.base() + 0.5 * s.length * s.d();
  t.wallThickness = kWall;
  return t;
}

/// Signed distance of p's section coordinates to the brace's rectangle (0 on its boundary).
double offBracePrism(const BraceSpec& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d w = p - s.base();
  return std::max(std::abs(w.dot(s.w1())) - s.a, std::abs(w.y()) - s.b);
}

Result<JointGeometry> geometryOf(const std::vector<BraceSpec>& braces) {
  FoundJoint j{chordTube(), {}, TubeSource::Mesh};
  for (const auto& b : braces) j.braces.push_back(braceTube(b));
  return jointGeometry(j);
}

TEST(RectangularSectionsTest, TheSeamOfARectangularBraceIsItsPrismMetWithTheChordFace) {
  for (double angleDeg : {90.0, 60.0, 40.0}) {
    SCOPED_TRACE(angleDeg);
    BraceSpec s;
    s.x = 0.2;
    s.angle = degToRad(angleDeg);
    auto g = geometryOf({s});
    ASSERT_TRUE(g.ok()) << g.error().message;
    ASSERT_TRUE(g->chordRectangular());
    EXPECT_NEAR(g->chordHalfSides.x(), kChordHalfY, 1e-15);
    EXPECT_NEAR(g->chordHalfSides.y(), kChordHalfZ, 1e-15);
    auto seam = sampleSeam(*g, 0, 720);
    ASSERT_TRUE(seam.ok()) << seam.error().message;
    for (const SeamPoint& p : *seam) {
      EXPECT_NEAR(p.position.z(), kChordHalfZ, 1e-12);      // on the top face
      EXPECT_NEAR(offBracePrism(s, p.position), 0.0, 1e-12);  // on the brace's outer prism
      EXPECT_NEAR(p.chordNormal.z(), 1.0, 1e-12);
      EXPECT_NEAR(p.braceNormal.dot(s.d()), 0.0, 1e-12);
      EXPECT_NEAR(p.tangent.z(), 0.0, 1e-9);
    }
    // The polygon's perimeter: the sides along y as they are, those in the x-z plane stretched
    // by 1 / sin(angle) on the face.
    auto stations = sampleSeamByArcLength(*g, 0, 0.0, 2.0 * kPi, 0.002);
    ASSERT_TRUE(stations.ok()) << stations.error().message;
    const double perimeter = 4.0 * s.b + 4.0 * s.a / std::sin(s.angle);
    EXPECT_NEAR(stations->back().arcLength, perimeter, 1e-9);
    // Stations are 2 mm apart along the polygon.
    for (std::size_t k = 1; k + 1 < stations->size(); ++k)
      EXPECT_LE(((*stations)[k].point.position - (*stations)[k - 1].point.position).norm(), 0.002 + 1e-9);
  }
}

TEST(RectangularSectionsTest, MixedSectionsMeetAsTheirSurfacesDo) {
  // A round brace (radius 40 mm) at 60 deg on the rectangular chord: an ellipse on the face.
  BraceSpec s;
  s.angle = degToRad(60.0);
  FoundTube round = braceTube(s);
  round.section = TubeSection::Round;
  round.radius = 0.04;
  round.wallThickness = 0.005;
  auto onFace = jointGeometry(FoundJoint{chordTube(), {round}, TubeSource::Mesh});
  ASSERT_TRUE(onFace.ok()) << onFace.error().message;
  auto ellipse = sampleSeam(*onFace, 0, 360);
  ASSERT_TRUE(ellipse.ok());
  for (const SeamPoint& p : *ellipse) {
    EXPECT_NEAR(p.position.z(), kChordHalfZ, 1e-12);
    const Eigen::Vector3d w = p.position - s.base();
    EXPECT_NEAR((w - w.dot(s.d()) * s.d()).norm(), 0.04, 1e-12);  // on the brace cylinder
  }
  // A rectangular brace on a round chord (radius 150 mm): its faces' curves on the cylinder.
  FoundTube chord = chordTube();
  chord.section = TubeSection::Round;
  chord.radius = 0.15;
  BraceSpec onRound;
  onRound.angle = degToRad(75.0);
  auto onCylinder = jointGeometry(FoundJoint{chord, {braceTube(onRound)}, TubeSource::Mesh});
  ASSERT_TRUE(onCylinder.ok()) << onCylinder.error().message;
  auto curve = sampleSeam(*onCylinder, 0, 360);
  ASSERT_TRUE(curve.ok());
  for (const SeamPoint& p : *curve) {
    EXPECT_NEAR(std::hypot(p.position.y(), p.position.z()), 0.15, 1e-12);
    EXPECT_NEAR(offBracePrism(onRound, p.position), 0.0, 1e-12);
  }
}

TEST(RectangularSectionsTest, TheDihedralAngleIsTheBraceAngleAtTheHeelItsSupplementAtTheToeAndRightOnTheSides) {
  BraceSpec s;
  s.angle = degToRad(50.0);
  auto g = geometryOf({s});
  ASSERT_TRUE(g.ok()) << g.error().message;
  const BraceAxis& a = g->braces.front();
  const double corner = seamCorners(a).front();
  // t = 0: the middle of the heel face; pi: the toe face; pi/2 and 3 pi/2: the side faces
  const std::array<std::pair<double, double>, 4> expected{
      {{0.0, 50.0}, {kPi, 130.0}, {0.5 * kPi, 90.0}, {1.5 * kPi, 90.0}}};
  for (const auto& [t, psiDeg] : expected)
    EXPECT_NEAR(units::radToDeg(localDihedralAngle(toPartFrame(*g, outerSeamPoint(*g, a, t)))), psiDeg, 1e-9) << t;
  EXPECT_NEAR(corner, std::atan2(s.b, s.a), 1e-15);
  EXPECT_EQ(seamCorners(a).size(), 4u);
  // The weld sections of a rectangular brace start at its corners (four sections: one a face).
  WeldSectionSettings settings;
  settings.sectionsPerBrace = 4;
  auto sections = makeWeldSections(*g, settings);
  ASSERT_TRUE(sections.ok()) << sections.error().message;
  ASSERT_EQ(sections->size(), 4u);
}

TEST(RectangularSectionsTest, RoundOnRoundIsTheClosedFormSaddleBitForBit) {
  auto g = jointGeometry(TubularJointParameters::defaults(TubularJointType::K));
  ASSERT_TRUE(g.ok());
  for (const BraceAxis& a : g->braces)
    for (int k = -36; k <= 108; ++k) {
      const double t = 2.0 * kPi * k / 72.0;
      const SeamPoint p = outerSeamPoint(*g, a, t), q = seamPoint(a, a.outerRadius, g->chordRadius, t);
      EXPECT_EQ(p.position, q.position);
      EXPECT_EQ(p.tangent, q.tangent);
      EXPECT_EQ(p.chordNormal, q.chordNormal);
      EXPECT_EQ(p.braceNormal, q.braceNormal);
      EXPECT_EQ(outerSeamPointWithin(*g, a, t, t - 1.0, t).position, q.position);
    }
  // and the round braces' weld sections as they were always cut
  WeldSectionSettings settings;
  settings.sectionsPerBrace = 6;
  auto sections = makeWeldSections(*g, settings);
  ASSERT_TRUE(sections.ok());
  const double width = 2.0 * kPi / 6;
  for (int i = 0; i < 6; ++i) {
    const double centre = width * i;
    EXPECT_EQ((*sections)[static_cast<std::size_t>(i)].tStart, centre - 0.5 * width);
    EXPECT_EQ((*sections)[static_cast<std::size_t>(i)].tEnd, centre + 0.5 * width);
  }
}

TEST(RectangularSectionsTest, WeldSectionsOfARectangularBraceAreItsFacesWithoutACornerInside) {
  BraceSpec s;  // 100 x 80 mm: its corners are not at multiples of pi/4
  s.angle = degToRad(60.0);
  auto g = geometryOf({s});
  ASSERT_TRUE(g.ok()) << g.error().message;
  const auto corners = seamCorners(g->braces.front());
  for (int n : {4, 8, 6}) {
    SCOPED_TRACE(n);
    WeldSectionSettings settings;
    settings.sectionsPerBrace = n;
    auto sections = makeWeldSections(*g, settings);
    ASSERT_TRUE(sections.ok()) << sections.error().message;
    ASSERT_EQ(sections->size(), static_cast<std::size_t>(n));
    for (const WeldSection& w : *sections) {
      for (double c : corners)
        for (double turn : {-2.0 * kPi, 0.0, 2.0 * kPi})
          EXPECT_FALSE(c + turn > w.tStart + 1e-12 && c + turn < w.tEnd - 1e-12) << w.name << " holds a corner";
      // one face: the brace normal is the same at every station, the ends included
      auto stations = sampleSeamByArcLength(*g, 0, w.tStart, w.tEnd, 0.005);
      ASSERT_TRUE(stations.ok());
      for (const SeamStation& st : *stations)
        EXPECT_NEAR(st.point.braceNormal.dot(stations->front().point.braceNormal), 1.0, 1e-12) << w.name;
      EXPECT_NEAR(w.start.braceNormal.dot(stations->front().point.braceNormal), 1.0, 1e-12) << w.name;
    }
  }
  // the four faces' names, heel face first
  WeldSectionSettings four;
  auto sections = makeWeldSections(*g, four);
  ASSERT_TRUE(sections.ok());
  EXPECT_EQ((*sections)[0].name, "crown heel");
  EXPECT_EQ((*sections)[2].name, "crown toe");
  EXPECT_NEAR((*sections)[0].tEnd, corners[0], 1e-15);
}

TEST(RectangularSectionsTest, KJointsBracesOnSideFacesAndAnyTurnOfT) {
  // K: two braces on the top face; their seams on it, the joint's braces in order along x.
  BraceSpec heel, toe;
  heel.x = -0.3;
  heel.angle = degToRad(120.0);
  toe.x = 0.3;
  toe.angle = degToRad(50.0);
  auto k = jointFromTubes({chordTube(), braceTube(toe), braceTube(heel)}, TubeSource::Mesh);
  ASSERT_TRUE(k.ok()) << k.error().message;
  ASSERT_EQ(k->braces.size(), 2u);
  auto g = jointGeometry(*k);
  ASSERT_TRUE(g.ok());
  for (int b = 0; b < 2; ++b) {
    auto seam = sampleSeam(*g, b, 90);
    ASSERT_TRUE(seam.ok());
    const BraceSpec& spec = b == 0 ? heel : toe;
    for (const SeamPoint& p : *seam) {
      EXPECT_NEAR(p.position.z(), kChordHalfZ, 1e-12);
      EXPECT_NEAR(offBracePrism(spec, p.position), 0.0, 1e-12);
    }
  }
  // A brace standing on the +y face (its axis along +y): its seam lies on that face.
  FoundTube side;
  side.section = TubeSection::Rectangular;
  side.axis = Eigen::Vector3d::UnitY();
  side.widthDirection = Eigen::Vector3d::UnitX();
  side.halfWidth = 0.05;
  side.halfHeight = 0.04;
  side.radius = std::hypot(0.05, 0.04);
  side.halfLength = 0.2;
  side.axisPoint = Eigen::Vector3d(0.1, kChordHalfY + 0.2, 0.0);
  auto onSide = jointFromTubes({chordTube(), side}, TubeSource::Mesh);
  ASSERT_TRUE(onSide.ok()) << onSide.error().message;
  auto sideSeams = jointSeams(*onSide);
  ASSERT_TRUE(sideSeams.ok()) << sideSeams.error().message;
  for (const SeamPoint& p : sideSeams->seams.front()) {
    EXPECT_NEAR(p.position.y(), kChordHalfY, 1e-12);
    EXPECT_NEAR(std::max(std::abs(p.position.x() - 0.1) - 0.05, std::abs(p.position.z()) - 0.04), 0.0, 1e-12);
    EXPECT_NEAR(p.chordNormal.y(), 1.0, 1e-12);
  }
  EXPECT_NEAR(sideSeams->seamLengths.front(), 0.36, 1e-9);
  // Multiplanar: brace 0 on the top face (the chord frame's z), brace 1 on the +y face.
  BraceSpec top;
  top.x = -0.3;
  side.axisPoint.x() = 0.3;
  auto multiplanar = jointFromTubes({chordTube(), braceTube(top), side}, TubeSource::Mesh);
  ASSERT_TRUE(multiplanar.ok()) << multiplanar.error().message;
  auto both = jointSeams(*multiplanar);
  ASSERT_TRUE(both.ok()) << both.error().message;
  ASSERT_EQ(both->seams.size(), 2u);
  EXPECT_EQ(landingFaceAxis(both->geometry, both->geometry.braces[1]), 1);
  for (const SeamPoint& p : both->seams[0]) EXPECT_NEAR(p.position.z(), kChordHalfZ, 1e-12);
  for (const SeamPoint& p : both->seams[1]) {
    EXPECT_NEAR(p.position.y(), kChordHalfY, 1e-12);
    EXPECT_NEAR(p.chordNormal.y(), 1.0, 1e-12);
  }
  // The seam is periodic in t: two turns back give the same length.
  auto back = sampleSeamByArcLength(*g, 1, -4.0 * kPi, -2.0 * kPi, 0.01);
  ASSERT_TRUE(back.ok());
  EXPECT_NEAR(back->back().arcLength, 4.0 * toe.b + 4.0 * toe.a / std::sin(toe.angle), 1e-9);
}

TEST(RectangularSectionsTest, TheChordIsTheTubeTheOthersLandOnNotTheWidestAround) {
  // A 140 x 60 mm brace standing with its long side along a 100 x 100 mm chord: the circle
  // around the brace (76.2 mm) is wider than the chord's (70.7 mm).
  FoundTube chord = chordTube();
  chord.halfWidth = chord.halfHeight = 0.05;
  chord.radius = std::hypot(0.05, 0.05);
  chord.wallThickness = 0.005;
  BraceSpec s;
  s.a = 0.07;
  s.b = 0.03;
  FoundTube brace = braceTube(s);
  brace.axisPoint.z() += 0.05 - kChordHalfZ;  // on this chord's top face
  brace.wallThickness = 0.005;
  auto joint = jointFromTubes({brace, chord}, TubeSource::Mesh);
  ASSERT_TRUE(joint.ok()) << joint.error().message;
  EXPECT_NEAR(joint->chord.radius, std::hypot(0.05, 0.05), 1e-15);
  ASSERT_EQ(joint->braces.size(), 1u);
}

TEST(RectangularSectionsTest, AMatchedBraceAsWideAsTheFaceWeldsAlongTheChordEdges) {
  // A brace 200 mm across y on the 200 mm wide chord: its side seams run along the chord's
  // edges, where the chord normal is the mean of the top and side faces' (flare-bevel groove).
  BraceSpec s;
  s.b = kChordHalfY;
  auto joint = jointFromTubes({chordTube(), braceTube(s)}, TubeSource::Mesh);
  ASSERT_TRUE(joint.ok()) << joint.error().message;
  auto g = jointGeometry(*joint);
  ASSERT_TRUE(g.ok()) << g.error().message;
  const SeamPoint side = toPartFrame(*g, outerSeamPoint(*g, g->braces.front(), 0.5 * kPi));
  EXPECT_NEAR(std::abs(side.position.y()), kChordHalfY, 1e-12);
  EXPECT_NEAR(side.chordNormal.z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::abs(side.chordNormal.y()), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(units::radToDeg(localDihedralAngle(side)), 135.0, 1e-9);
}

TEST(RectangularSectionsTest, ABraceOverhangingTheFaceOrTurnedAgainstItIsRefusedByName) {
  BraceSpec wide;
  wide.b = kChordHalfY + 0.01;  // 10 mm beyond the chord's side on each side
  auto over = jointFromTubes({chordTube(), braceTube(wide)}, TubeSource::Mesh);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.error().message.find("overhangs the chord's face by 10"), std::string::npos) << over.error().message;

  BraceSpec s;
  FoundTube turned = braceTube(s);
  turned.widthDirection = Eigen::AngleAxisd(degToRad(60.0), turned.axis) * turned.widthDirection;
  auto twisted = jointFromTubes({chordTube(), turned}, TubeSource::Mesh);
  ASSERT_FALSE(twisted.ok());
  // 60 deg about its axis is 30 deg off square
  EXPECT_NE(twisted.error().message.find("turned 30 deg about its axis"), std::string::npos) << twisted.error().message;

  // Two braces landing on each other's footprint: refused as for round tubes.
  BraceSpec second = s;
  second.x = 0.06;
  auto overlap = jointFromTubes({chordTube(), braceTube(s), braceTube(second)}, TubeSource::Mesh);
  ASSERT_FALSE(overlap.ok());
  EXPECT_NE(overlap.error().message.find("overlap"), std::string::npos) << overlap.error().message;
}

// ---- meshes ----

/// Appends a hollow prism: outer and bore walls between the bottom and top rings, annular ends.
/// Each ring holds 4 corners, counter-clockwise.
void appendHollowPrism(TriangleMesh& m, const std::array<Eigen::Vector3d, 4>& outerBottom,
                       const std::array<Eigen::Vector3d, 4>& outerTop, const std::array<Eigen::Vector3d, 4>& innerBottom,
                       const std::array<Eigen::Vector3d, 4>& innerTop) {
  const int base = static_cast<int>(m.vertices.size());
  for (const auto* ring : {&outerBottom, &outerTop, &innerBottom, &innerTop})
    for (const auto& p : *ring) m.vertices.push_back(p);
  auto quad = [&](int a, int b, int c, int d) {
    m.triangles.emplace_back(base + a, base + b, base + c);
    m.triangles.emplace_back(base + a, base + c, base + d);
  };
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    quad(k, n, 4 + n, 4 + k);           // outer wall
    quad(8 + k, 12 + k, 12 + n, 8 + n);  // bore wall
    quad(k, 8 + k, 8 + n, n);            // bottom ring
    quad(4 + k, 4 + n, 12 + n, 12 + k);  // top ring
  }
}

void appendChord(TriangleMesh& m) {
  auto ring = [](double x, double hy, double hz) {
    return std::array<Eigen::Vector3d, 4>{Eigen::Vector3d(x, -hy, -hz), Eigen::Vector3d(x, hy, -hz),
                                          Eigen::Vector3d(x, hy, hz), Eigen::Vector3d(x, -hy, hz)};
  };
  appendHollowPrism(m, ring(-kChordHalfLength, kChordHalfY, kChordHalfZ), ring(kChordHalfLength, kChordHalfY, kChordHalfZ),
                    ring(-kChordHalfLength, kChordHalfY - kWall, kChordHalfZ - kWall),
                    ring(kChordHalfLength, kChordHalfY - kWall, kChordHalfZ - kWall));
}

/// The brace standing on the chord's top face: its bottom cut by the face plane, its top square
/// to its axis.
void appendBrace(TriangleMesh& m, const BraceSpec& s) {
  auto ring = [&](double a, double b, bool top) {
    std::array<Eigen::Vector3d, 4> r;
    const std::array<Eigen::Vector2d, 4> signs{Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1),
                                               Eigen::Vector2d(-1, 1)};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d g = s.base() + signs[k].x() * a * s.w1() + signs[k].y() * b * Eigen::Vector3d::UnitY();
      // on the face plane z = kChordHalfZ, or at the brace's length along its axis
      const double along = top ? s.length : (kChordHalfZ - g.z()) / s.d().z();
      r[static_cast<std::size_t>(k)] = g + along * s.d();
    }
    return r;
  };
  appendHollowPrism(m, ring(s.a, s.b, false), ring(s.a, s.b, true), ring(s.a - kWall, s.b - kWall, false),
                    ring(s.a - kWall, s.b - kWall, true));
}

TEST(RectangularSectionsTest, TheSectionsOfAMeshAreFoundWithTheirSidesWallsAndExtents) {
  TriangleMesh m;
  appendChord(m);
  BraceSpec s;
  s.x = -0.3;
  appendBrace(m, s);
  auto tubes = fitRectangularTubes(m);
  ASSERT_TRUE(tubes.ok()) << tubes.error().message;
  ASSERT_EQ(tubes->size(), 2u);
  const FoundTube& chord = tubes->front();
  EXPECT_EQ(chord.section, TubeSection::Rectangular);
  EXPECT_NEAR(chord.axis.x(), 1.0, 1e-12);
  const bool widthAlongY = std::abs(chord.widthDirection.y()) > 0.5;
  EXPECT_NEAR(widthAlongY ? chord.halfWidth : chord.halfHeight, kChordHalfY, 1e-9);
  EXPECT_NEAR(widthAlongY ? chord.halfHeight : chord.halfWidth, kChordHalfZ, 1e-9);
  EXPECT_NEAR(chord.halfLength, kChordHalfLength, 1e-9);
  EXPECT_NEAR(chord.wallThickness, kWall, 1e-9);
  EXPECT_LT(chord.axisPoint.norm(), 1e-9);
  EXPECT_LT(chord.residual, 1e-9);
  const FoundTube& brace = (*tubes)[1];
  EXPECT_NEAR(brace.axis.z(), 1.0, 1e-12);
  EXPECT_NEAR(brace.halfLength, 0.5 * s.length, 1e-9);
  EXPECT_LT((brace.axisPoint - (s.base() + 0.5 * s.length * s.d())).norm(), 1e-9);
  EXPECT_NEAR(brace.wallThickness, kWall, 1e-9);
}

TEST(RectangularSectionsTest, TAndYJointsOfRectangularTubesGetTheirSeamsThroughStl) {
  for (double angleDeg : {90.0, 55.0}) {
    SCOPED_TRACE(angleDeg);
    TriangleMesh m;
    appendChord(m);
    BraceSpec s;
    s.x = 0.25;
    s.angle = degToRad(angleDeg);
    appendBrace(m, s);
    test::TempDir dir;
    const auto file = dir / "rhs.stl";
    ASSERT_TRUE(saveMesh(file, m).ok());
    auto found = findJointSeams(file);
    ASSERT_TRUE(found.ok()) << found.error().message;
    ASSERT_EQ(found->joint.braces.size(), 1u);
    EXPECT_TRUE(found->joint.chord.rectangular());
    for (const SeamPoint& p : found->seams.front()) {
      EXPECT_NEAR(p.position.z(), kChordHalfZ, 0.0005);
      EXPECT_NEAR(offBracePrism(s, p.position), 0.0, 0.0005);
    }
    EXPECT_NEAR(found->seamLengths.front(), 4.0 * s.b + 4.0 * s.a / std::sin(s.angle), 0.001);
  }
}

TEST(RectangularSectionsTest, AMeshOfRoundTubesHasNoRectangularSection) {
  // A closed cylinder (96-gon prism): its cuts are polygons that fill pi/4 of their box.
  TriangleMesh m;
  constexpr int n = 96;
  for (int k = 0; k < n; ++k)
    for (double x : {-0.5, 0.5})
      m.vertices.emplace_back(x, 0.1 * std::cos(2 * kPi * k / n), 0.1 * std::sin(2 * kPi * k / n));
  for (int k = 0; k < n; ++k) {
    const int a = 2 * k, b = 2 * ((k + 1) % n);
    m.triangles.emplace_back(a, b, b + 1);
    m.triangles.emplace_back(a, b + 1, a + 1);
  }
  auto tubes = fitRectangularTubes(m);
  ASSERT_FALSE(tubes.ok());
  EXPECT_NE(tubes.error().message.find("rectangular sections: none found"), std::string::npos) << tubes.error().message;
  EXPECT_NE(tubes.error().message.find(" 0 rectangular cuts"), std::string::npos) << tubes.error().message;
}

TEST(RectangularSectionsTest, TheRealTeeOfSquareTubesGetsItsSeam) {
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto file = test::sharedDataDir() / "scans/thillRobot_seam_detection/ply_images/table_tee/8in10in_tee_01.ply";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  // SolidWorks' mesh of the scene's tee (64 triangles): a 2 in x 2 in square chord (1/8 in
  // wall) along x from -3 in to 7.25 in, and a brace of the same section standing on its top
  // face (z = 1 in) up to 9.5 in: a matched connection, its seam the 2 in square on the face.
  constexpr double in = 0.0254;
  auto found = findJointSeams(file);
  ASSERT_TRUE(found.ok()) << found.error().message;
  const FoundJoint& j = found->joint;
  ASSERT_EQ(j.braces.size(), 1u);
  ASSERT_TRUE(j.chord.rectangular());
  ASSERT_TRUE(j.braces.front().rectangular());
  EXPECT_NEAR(j.chord.axis.x(), 1.0, 1e-9);
  EXPECT_NEAR(2.0 * j.chord.halfLength, 10.25 * in, 1e-6);
  EXPECT_NEAR(2.0 * j.chord.halfWidth, 2.0 * in, 1e-6);
  EXPECT_NEAR(2.0 * j.chord.halfHeight, 2.0 * in, 1e-6);
  EXPECT_NEAR(j.chord.wallThickness, 0.125 * in, 1e-6);
  EXPECT_NEAR(j.braces.front().axis.z(), 1.0, 1e-9);
  EXPECT_NEAR(2.0 * j.braces.front().halfLength, 8.5 * in, 1e-6);
  EXPECT_NEAR(j.braces.front().wallThickness, 0.125 * in, 1e-6);
  for (const SeamPoint& p : found->seams.front()) {
    EXPECT_NEAR(p.position.z(), 1.0 * in, 0.0005);
    EXPECT_NEAR(std::max(std::abs(p.position.x()), std::abs(p.position.y())), 1.0 * in, 0.0005);
  }
  EXPECT_NEAR(found->seamLengths.front(), 8.0 * in, 0.001);
  std::cout << "real tee: chord " << 2.0 * j.chord.halfWidth / in << " x " << 2.0 * j.chord.halfHeight / in
            << " in, brace seam " << found->seamLengths.front() / in << " in\n";
}

}  // namespace rectangular_sections_test
}  // namespace weldcell::geometry
