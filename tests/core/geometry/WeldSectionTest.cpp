// Weld sections cover each seam; approach poses sit at the stand-off on the normals' bisector.
#include "geometry/WeldSection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/Units.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;
using P = TubularJointParameters;

TEST(WeldSectionTest, FourNamedSectionsPerBraceByDefault) {
  auto sections = makeWeldSections(P::defaults(TubularJointType::K));
  ASSERT_TRUE(sections.ok()) << sections.error().message;
  ASSERT_EQ(sections->size(), 8u);
  const std::vector<std::string> names{"crown heel", "saddle +y", "crown toe", "saddle -y"};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ((*sections)[i].brace, static_cast<int>(i / 4));
    // brace 0 leans -x, so its e2 (the t = pi/2 saddle) points to -y
    std::string expected = names[i % 4];
    if (i < 4 && expected.starts_with("saddle")) expected = expected == "saddle +y" ? "saddle -y" : "saddle +y";
    EXPECT_EQ((*sections)[i].name, expected) << i;
  }
}

TEST(WeldSectionTest, SectionsCoverTheSeamWithoutGaps) {
  for (int n : {1, 3, 4, 8, 12}) {
    WeldSectionSettings s;
    s.sectionsPerBrace = n;
    auto sections = makeWeldSections(P::defaults(TubularJointType::Y), s);
    ASSERT_TRUE(sections.ok());
    ASSERT_EQ(sections->size(), static_cast<std::size_t>(n));
    std::set<std::string> names;
    double covered = 0;
    for (std::size_t i = 0; i < sections->size(); ++i) {
      const WeldSection& w = (*sections)[i];
      EXPECT_GT(w.tEnd, w.tStart);
      covered += w.tEnd - w.tStart;
      if (i + 1 < sections->size()) {
        EXPECT_NEAR((*sections)[i + 1].tStart, w.tEnd, 1e-12);
      }
      names.insert(w.name);
      EXPECT_NEAR(w.start.t, w.tStart, 0);
      EXPECT_NEAR(w.end.t, w.tEnd, 0);
    }
    EXPECT_NEAR(covered, 2 * kPi, 1e-12) << n;
    EXPECT_NEAR(sections->back().tEnd - 2 * kPi, sections->front().tStart, 1e-12);  // closes the loop
    EXPECT_EQ(names.size(), static_cast<std::size_t>(n)) << "names are unique";
    // the first section is centred on the crown heel
    EXPECT_NEAR(sections->front().tStart + sections->front().tEnd, 0.0, 1e-12);
    EXPECT_EQ(sections->front().name.rfind("crown heel", 0), 0u);
  }
  WeldSectionSettings eight;
  eight.sectionsPerBrace = 8;
  auto s8 = makeWeldSections(P::defaults(TubularJointType::Y), eight);
  ASSERT_TRUE(s8.ok());
  EXPECT_EQ((*s8)[1].name, "heel flank +y");
  EXPECT_EQ((*s8)[3].name, "toe flank +y");
}

void expectApproach(const WeldSection& w, double standoff) {
  const Pose& T = w.T_part_approach;
  const Eigen::Matrix3d R = T.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  const Eigen::Vector3d z = R.col(2), x = R.col(0);
  EXPECT_NEAR((w.start.position - T.translation()).norm(), standoff, 1e-12);
  // the torch z axis points from the TCP to the seam point
  EXPECT_LT((T.translation() + standoff * z - w.start.position).norm(), 1e-12);
  const Eigen::Vector3d bisector = (w.start.chordNormal + w.start.braceNormal).normalized();
  EXPECT_LT((z + bisector).norm(), 1e-12);
  EXPECT_LT((x - w.start.tangent).norm(), 1e-9);
}

TEST(WeldSectionTest, ApproachPosesAreOrthonormalAtTheStandoff) {
  for (auto type : {TubularJointType::T, TubularJointType::Y, TubularJointType::K})
    for (double standoff : {0.015, 0.0, 0.05}) {
      WeldSectionSettings s;
      s.standoff = standoff;
      s.sectionsPerBrace = 6;
      auto sections = makeWeldSections(P::defaults(type), s);
      ASSERT_TRUE(sections.ok());
      for (const WeldSection& w : *sections) {
        expectApproach(w, standoff);
        if (standoff > 0) {  // the TCP is out in the air, outside the chord and the brace
          const Eigen::Vector3d p = w.T_part_approach.translation();
          EXPECT_GT(std::hypot(p.y(), p.z()), 0.25);
        }
      }
    }
}

TEST(WeldSectionTest, WorkAndTravelAnglesTiltTheTorch) {
  const P p = P::defaults(TubularJointType::Y);
  auto plain = makeWeldSections(p);
  ASSERT_TRUE(plain.ok());
  WeldSectionSettings work;
  work.workAngle = units::degToRad(10);
  auto tilted = makeWeldSections(p, work);
  WeldSectionSettings travel;
  travel.travelAngle = units::degToRad(15);
  auto pushed = makeWeldSections(p, travel);
  ASSERT_TRUE(tilted.ok() && pushed.ok());
  for (std::size_t i = 0; i < plain->size(); ++i) {
    const Eigen::Vector3d z0 = (*plain)[i].T_part_approach.linear().col(2);
    const Eigen::Vector3d zw = (*tilted)[i].T_part_approach.linear().col(2);
    const Eigen::Vector3d zt = (*pushed)[i].T_part_approach.linear().col(2);
    const SeamPoint& s = (*plain)[i].start;
    EXPECT_NEAR(std::acos(std::clamp(z0.dot(zw), -1.0, 1.0)), units::degToRad(10), 1e-12);
    EXPECT_GT(zw.dot(-s.braceNormal), z0.dot(-s.braceNormal));  // aims more at the brace wall
    EXPECT_NEAR(zt.dot(s.tangent), std::sin(units::degToRad(15)), 1e-9);  // points ahead: push
    // still at the stand-off from the seam point, along the tilted axis
    const Pose& T = (*tilted)[i].T_part_approach;
    EXPECT_LT((T.translation() + work.standoff * zw - s.position).norm(), 1e-12);
  }
}

TEST(WeldSectionTest, BadSettingsAreNamed) {
  const P p = P::defaults(TubularJointType::T);
  WeldSectionSettings s;
  s.sectionsPerBrace = 0;
  auto r = makeWeldSections(p, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("sectionsPerBrace"), std::string::npos);
  s = {};
  s.standoff = -0.01;
  r = makeWeldSections(p, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("standoff"), std::string::npos);
  s = {};
  s.workAngle = units::degToRad(95);
  r = makeWeldSections(p, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("workAngle"), std::string::npos);
  P bad = p;
  bad.braces[0].outerDiameter = 0.7;
  r = makeWeldSections(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("braces[0].outerDiameter"), std::string::npos);
}

}  // namespace
}  // namespace weldcell::geometry
