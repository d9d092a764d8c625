// The support plane: found by RANSAC only when it is the largest horizontal plane, at the
// bottom and wider than the part; removed with its margin. Synthetic scenes, seeded noise.
#include <gtest/gtest.h>

#include <random>

#include "perception/SupportPlane.hpp"

namespace weldcell::perception {
namespace {

/// Points on the axis-aligned rectangle [x0, x1] x [y0, y1] at height z, spacing `step`,
/// with seeded Gaussian noise `sigma` along z.
void addPlane(PointCloud& c, double x0, double x1, double y0, double y1, double z, double step, double sigma,
              std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, sigma);
  for (double x = x0; x <= x1; x += step)
    for (double y = y0; y <= y1; y += step) c.points.emplace_back(Eigen::Vector3d(x, y, z + n(rng)).cast<float>());
}

/// The visible surfaces of a box on [lo, hi]: its top and its four sides (no bottom).
void addBox(PointCloud& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double step) {
  for (double x = lo.x(); x <= hi.x(); x += step)
    for (double y = lo.y(); y <= hi.y(); y += step) c.points.emplace_back(Eigen::Vector3d(x, y, hi.z()).cast<float>());
  for (double z = lo.z(); z < hi.z(); z += step) {
    for (double x = lo.x(); x <= hi.x(); x += step) {
      c.points.emplace_back(Eigen::Vector3d(x, lo.y(), z).cast<float>());
      c.points.emplace_back(Eigen::Vector3d(x, hi.y(), z).cast<float>());
    }
    for (double y = lo.y(); y <= hi.y(); y += step) {
      c.points.emplace_back(Eigen::Vector3d(lo.x(), y, z).cast<float>());
      c.points.emplace_back(Eigen::Vector3d(hi.x(), y, z).cast<float>());
    }
  }
}

const Eigen::Vector3d kBoxLo(-0.1, -0.15, 0.0), kBoxHi(0.1, 0.15, 0.12);
double boxDiagonal() { return (kBoxHi - kBoxLo).norm(); }

TEST(SupportPlane, TheTableUnderThePartIsFoundAndRemovedWithItsMargin) {
  std::mt19937 rng(7);
  PointCloud c;
  addPlane(c, -0.5, 0.5, -0.4, 0.4, -0.002, 0.01, 0.002, rng);  // the table top, 2 mm under the part
  addBox(c, kBoxLo, kBoxHi, 0.01);
  const auto r = findSupportPlane(c, boxDiagonal(), {});
  ASSERT_TRUE(r.plane.has_value()) << r.note;
  EXPECT_NEAR(r.plane->offset, -0.002, 0.002);
  EXPECT_GT(r.plane->normal.z(), std::cos(units::degToRad(1.0)));
  EXPECT_GE(r.planePoints, 8000u);
  const PointCloud kept = removeSupportPlane(c, *r.plane, 0.01);
  for (const auto& p : kept.points) {  // only the box above the margin is left
    EXPECT_GT(p.z(), 0.006);
    EXPECT_LE(std::abs(p.x()), 0.1001);
  }
  std::size_t boxAbove = 0;  // every box point above the margin survived
  for (const auto& p : c.points)
    if (std::abs(p.x()) <= 0.1001 && std::abs(p.y()) <= 0.1501 && r.plane->signedDistance(p.cast<double>()) > 0.01)
      ++boxAbove;
  EXPECT_EQ(kept.size(), boxAbove);
}

TEST(SupportPlane, APartAloneKeepsItsFaces) {
  // A tight crop: no table, the part (lying on its side or not) is all there is. Its top is
  // the largest horizontal plane but no wider than the part: nothing is removed.
  PointCloud c;
  addBox(c, kBoxLo, kBoxHi, 0.005);
  const auto r = findSupportPlane(c, boxDiagonal(), {});
  EXPECT_FALSE(r.plane.has_value()) << r.note;
  EXPECT_NE(r.note.find("kept"), std::string::npos) << r.note;
  EXPECT_EQ(removeSupportPlane(c, Plane{Eigen::Vector3d::UnitZ(), -1.0}, 0.01).size(), c.size());
}

TEST(SupportPlane, APlaneAboveMostOfTheSceneIsNotTheSupport) {
  // A wide shelf over the part (the crop reaching up to a roof or a gantry): the largest
  // horizontal plane, wide, but the part lies under it.
  std::mt19937 rng(3);
  PointCloud c;
  addPlane(c, -0.5, 0.5, -0.4, 0.4, 0.4, 0.02, 0.001, rng);
  addBox(c, kBoxLo, kBoxHi, 0.005);
  const auto r = findSupportPlane(c, boxDiagonal(), {});
  EXPECT_FALSE(r.plane.has_value()) << r.note;
  EXPECT_NE(r.note.find("not at the bottom"), std::string::npos) << r.note;
}

TEST(SupportPlane, AKnownPlaneIsTakenAsGivenAndNothingWhenDisabled) {
  PointCloud c;
  addBox(c, kBoxLo, kBoxHi, 0.01);
  SupportPlaneSettings s;
  s.known = Plane{Eigen::Vector3d(0, 0, 2.0), 0.05};  // 2z = 0.05: the plane z = 0.025
  auto r = findSupportPlane(c, boxDiagonal(), s);
  ASSERT_TRUE(r.plane.has_value());
  EXPECT_NEAR(r.plane->normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(r.plane->offset, 0.025, 1e-12);
  const PointCloud kept = removeSupportPlane(c, *r.plane, 0.01);
  EXPECT_FALSE(kept.empty());
  for (const auto& p : kept.points) EXPECT_GT(p.z(), 0.035 - 1e-6);
  s.enabled = false;
  EXPECT_FALSE(findSupportPlane(c, boxDiagonal(), s).plane.has_value());
}

}  // namespace
}  // namespace weldcell::perception
