// From cylindrical faces to tubes and a joint, on hand-made faces (no file, no OpenCASCADE).
#include "geometry/StepTubes.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/Seam.hpp"

namespace weldcell::geometry {
namespace step_tubes_test {

CylinderFace face(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double r, double from, double to,
                  bool concave = false) {
  CylinderFace f;
  f.axisPoint = point;
  f.axis = axis;
  f.radius = r;
  f.from = from;
  f.to = to;
  f.concave = concave;
  return f;
}

bool anyNote(const std::vector<std::string>& notes, const std::string& words) {
  for (const auto& n : notes)
    if (n.find(words) != std::string::npos) return true;
  return false;
}

TEST(StepTubesTest, CoaxialFacesOfOneRadiusAreOneTubeBoresLeftOut) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  std::vector<CylinderFace> faces{
      face({-1, 0, 0}, x, 0.25, 0.0, 1.0),          // two halves of the chord, one reversed
      face({1, 0, 0}, -x, 0.25, 0.0, 1.0),
      face({0, 0, 0}, x, 0.23, -1.0, 1.0, true),    // its bore (concave)
      face({0, 0, 0}, x, 0.2, -0.5, 0.5, false),    // an inner cylinder inside the wider one
  };
  std::vector<std::string> notes;
  const auto tubes = groupCylinderFaces(faces, {}, &notes);
  ASSERT_EQ(tubes.size(), 1u);
  EXPECT_NEAR(tubes[0].radius, 0.25, 1e-12);
  EXPECT_NEAR(tubes[0].halfLength, 1.0, 1e-12);
  EXPECT_LT(tubes[0].axisPoint.norm(), 1e-12);
  EXPECT_LT((tubes[0].axis - x).norm(), 1e-12);
  EXPECT_EQ(tubes[0].support, 2u);
  EXPECT_EQ(tubes[0].residual, 0.0);
  EXPECT_TRUE(anyNote(notes, "bore"));
  EXPECT_EQ(notes.size(), 2u);
}

TEST(StepTubesTest, TubesOnOneLineApartAreTwoTubes) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const auto tubes = groupCylinderFaces({face({0, 0, 0}, z, 0.1, 0.2, 0.9), face({0, 0, 0}, -z, 0.1, 0.2, 0.9)}, {});
  ASSERT_EQ(tubes.size(), 2u);
  EXPECT_NEAR(std::abs(tubes[0].axisPoint.z()), 0.55, 1e-12);
  EXPECT_NEAR(tubes[0].axisPoint.z(), -tubes[1].axisPoint.z(), 1e-12);
}

TEST(StepTubesTest, JointOfAChordAndBracesWithTubesThatAreNoBraces) {
  std::vector<FoundTube> tubes(5);
  tubes[0] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.25, 1.0, 0.0, 1};
  tubes[1] = {Eigen::Vector3d(0.3, 0, 0.6), Eigen::Vector3d::UnitZ(), 0.1, 0.4, 0.0, 1};    // brace on top
  tubes[2] = {Eigen::Vector3d(-0.3, 0, -0.6), Eigen::Vector3d::UnitZ(), 0.1, 0.4, 0.0, 1};  // brace below (axis sense flipped)
  tubes[3] = {Eigen::Vector3d(0, 0, 2.0), Eigen::Vector3d::UnitZ(), 0.1, 0.4, 0.0, 1};      // floating above the chord
  tubes[4] = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::UnitX(), 0.1, 0.4, 0.0, 1};        // parallel to it
  std::vector<std::string> notes;
  auto joint = findJoint(tubes, TubeSource::Mesh, {}, &notes);
  ASSERT_TRUE(joint.ok()) << joint.error().message;
  EXPECT_EQ(joint->source, TubeSource::Mesh);
  ASSERT_EQ(joint->braces.size(), 2u);
  // along the chord: the one at x = -0.3 first; axes point away from the chord
  EXPECT_NEAR(joint->braces[0].axisPoint.x(), -0.3, 1e-12);
  EXPECT_LT((joint->braces[0].axis + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((joint->braces[1].axis - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_TRUE(anyNote(notes, "off the chord's surface"));
  EXPECT_TRUE(anyNote(notes, "parallel"));

  auto axis = braceAxis(*joint, 1);
  ASSERT_TRUE(axis.ok());
  EXPECT_LT((axis->origin - Eigen::Vector3d(0.3, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(axis->length, 1.0, 1e-12);
  EXPECT_NEAR(axis->angle, std::numbers::pi / 2, 1e-12);
  // the analytic seam point agrees with Seam.hpp's for a chord along x
  for (double t : {0.0, 1.0, 2.5, 4.0}) {
    const auto q = analyticSeamPoint(joint->chord, *axis, 0.1, t);
    ASSERT_TRUE(q.has_value());
    EXPECT_LT((*q - seamPoint(*axis, 0.1, 0.25, t).position).norm(), 1e-12);
  }
  EXPECT_FALSE(braceAxis(*joint, 2).ok());
}

TEST(StepTubesTest, NoTubeOrNoBraceIsAnError) {
  EXPECT_FALSE(findJoint({}, TubeSource::Step).ok());
  std::vector<FoundTube> alone{{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.25, 1.0, 0.0, 1}};
  auto joint = findJoint(alone, TubeSource::Step);
  ASSERT_FALSE(joint.ok());
  EXPECT_NE(joint.error().message.find("no brace"), std::string::npos);
}

}  // namespace step_tubes_test
}  // namespace weldcell::geometry
