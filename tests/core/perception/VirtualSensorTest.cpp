#include <gtest/gtest.h>

#include <cmath>

#include "PerceptionTestScenes.hpp"
#include "common/Units.hpp"
#include "perception/VirtualSensor.hpp"

namespace weldcell::perception {
namespace {

SensorSpec noiseless(const geometry::Pose& T) {
  SensorSpec s;
  s.name = "cam";
  s.T_world_sensor = T;
  s.noise.type = NoiseModel::Type::None;
  return s;
}

TEST(VirtualSensor, DepthOfAFrontoParallelPlaneIsItsDistance) {
  // Plane z = 0 (a large thin box top), camera 1.5 m above looking straight down.
  auto vs = VirtualSensor::create({{"plane", scenes::box({-5, -5, -0.1}, {5, 5, 0.0}), geometry::Pose::Identity()}});
  ASSERT_TRUE(vs.ok()) << vs.error().message;
  const auto cam = noiseless(lookAt({0.2, 0.1, 1.5}, {0.2, 0.1, 0.0}, Eigen::Vector3d::UnitY()));
  const DepthImage img = vs->renderDepth(cam);
  ASSERT_EQ(img.width, 512);
  ASSERT_EQ(img.height, 424);
  for (int v = 0; v < img.height; v += 37)
    for (int u = 0; u < img.width; u += 41) EXPECT_NEAR(img.at(u, v), 1.5, 1e-4) << u << "," << v;
}

TEST(VirtualSensor, DepthOfATiltedPlaneMatchesTheRayPlaneIntersection) {
  geometry::Pose T = geometry::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
  auto vs = VirtualSensor::create({{"tilted", scenes::box({-5, -5, -0.05}, {5, 5, 0.0}), T}});
  ASSERT_TRUE(vs.ok());
  const auto cam = noiseless(lookAt({0.3, -0.2, 2.0}, {0.0, 0.0, 0.3}));
  const DepthImage img = vs->renderDepth(cam);
  const Eigen::Vector3d n = T.linear() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p0 = T.translation();
  int checked = 0;
  for (int v = 0; v < img.height; v += 23)
    for (int u = 0; u < img.width; u += 29) {
      const Eigen::Vector3d dc((u - cam.intrinsics.cx) / cam.intrinsics.fx, (v - cam.intrinsics.cy) / cam.intrinsics.fy, 1.0);
      const Eigen::Vector3d dw = cam.T_world_sensor.linear() * dc;
      const Eigen::Vector3d o = cam.T_world_sensor.translation();
      const double t = (p0 - o).dot(n) / dw.dot(n);  // z-depth, since dc.z = 1
      if (t < cam.intrinsics.minRange || t > cam.intrinsics.maxRange) continue;
      EXPECT_NEAR(img.at(u, v), t, 2e-4) << u << "," << v;
      ++checked;
    }
  EXPECT_GT(checked, 200);
}

TEST(VirtualSensor, DepthOfACylinderMatchesTheRayCylinderIntersection) {
  const double r = 0.15;
  // Cylinder along world x (rotate +z onto +x), centred on the origin, 2 m long, fine facets.
  geometry::Pose T = geometry::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(units::kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-1.0, 0, 0);
  auto vs = VirtualSensor::create({{"cyl", scenes::cylinder(r, 2.0, 720), T}});
  ASSERT_TRUE(vs.ok());
  const auto cam = noiseless(lookAt({0.1, -0.4, 1.2}, {0.0, 0.0, 0.0}));
  const DepthImage img = vs->renderDepth(cam);
  const Eigen::Vector3d o = cam.T_world_sensor.translation();
  int hits = 0;
  for (int v = 0; v < img.height; v += 7)
    for (int u = 0; u < img.width; u += 7) {
      const Eigen::Vector3d dc((u - cam.intrinsics.cx) / cam.intrinsics.fx, (v - cam.intrinsics.cy) / cam.intrinsics.fy, 1.0);
      const Eigen::Vector3d d = cam.T_world_sensor.linear() * dc;
      // |(o + t d)_yz| = r  ->  a t^2 + b t + c = 0 in y, z.
      const double a = d.y() * d.y() + d.z() * d.z();
      const double b = 2 * (o.y() * d.y() + o.z() * d.z());
      const double c = o.y() * o.y() + o.z() * o.z() - r * r;
      const double disc = b * b - 4 * a * c;
      const double depth = img.at(u, v);
      if (disc < 0) {
        EXPECT_EQ(depth, 0.0f) << u << "," << v;
        continue;
      }
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const double x = o.x() + t * d.x();
      if (std::abs(x) > 0.99 || disc < 1e-4 * a) continue;  // end caps and grazing rays
      ASSERT_GT(depth, 0.0f) << u << "," << v;
      EXPECT_NEAR(depth, t, 5e-4) << u << "," << v;  // facet error of a 720-gon <= 1.5e-6 m
      ++hits;
    }
  EXPECT_GT(hits, 300);
}

TEST(VirtualSensor, KinectNoiseHasTheModelledAxialSpread) {
  auto vs = VirtualSensor::create({{"plane", scenes::box({-5, -5, -0.1}, {5, 5, 0.0}), geometry::Pose::Identity()}});
  ASSERT_TRUE(vs.ok());
  for (double z : {1.0, 2.0, 3.0}) {
    SensorSpec cam = noiseless(lookAt({0, 0, z}, {0, 0, 0}, Eigen::Vector3d::UnitY()));
    cam.noise.type = NoiseModel::Type::Kinect;
    DepthImage img = vs->renderDepth(cam);
    VirtualSensor::applyNoise(img, cam.noise, 42);
    double s = 0, s2 = 0;
    std::size_t n = 0;
    for (float d : img.depth) {
      if (d <= 0) continue;
      s += d - z;
      s2 += (d - z) * (d - z);
      ++n;
    }
    ASSERT_GT(n, 100000u);
    const double mean = s / static_cast<double>(n);
    const double sd = std::sqrt(s2 / static_cast<double>(n) - mean * mean);
    const double expected = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
    EXPECT_NEAR(mean, 0.0, 3 * expected / std::sqrt(static_cast<double>(n)) + 1e-6) << z;
    EXPECT_NEAR(sd, expected, 0.02 * expected) << "sigma_z(" << z << ")";
  }
}

TEST(VirtualSensor, NoiseIsReproducibleFromTheSeed) {
  auto vs = VirtualSensor::create({{"joint", scenes::joint(), scenes::nominalPose()}});
  ASSERT_TRUE(vs.ok());
  const auto cams = scenes::sensors();
  const PointCloud a = vs->capture(cams[0], 7), b = vs->capture(cams[0], 7), c = vs->capture(cams[0], 8);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, c.points);
}

TEST(VirtualSensor, FlyingPixelsAppearBetweenForegroundAndBackground) {
  // A small box 0.5 m in front of a wall: its silhouette is a depth jump of 0.5 m.
  auto vs = VirtualSensor::create({{"wall", scenes::box({-5, -5, -0.1}, {5, 5, 0.0}), geometry::Pose::Identity()},
                                   {"box", scenes::box({-0.2, -0.2, 0.0}, {0.2, 0.2, 0.5}), geometry::Pose::Identity()}});
  ASSERT_TRUE(vs.ok());
  SensorSpec cam = noiseless(lookAt({0, 0, 2.0}, {0, 0, 0}, Eigen::Vector3d::UnitY()));
  DepthImage img = vs->renderDepth(cam);
  cam.noise.type = NoiseModel::Type::Kinect;
  cam.noise.sigmaA = cam.noise.sigmaB = 0.0;  // isolate the flying pixels
  cam.noise.flyingPixelProbability = 1.0;
  VirtualSensor::applyNoise(img, cam.noise, 3);
  int between = 0;
  for (float d : img.depth)
    if (d > 1.51f && d < 1.99f) ++between;
  EXPECT_GT(between, 100);  // the box outline is ~4 x 73 px
  const PointCloud cloud = VirtualSensor::toCloud(img, cam);
  EXPECT_EQ(cloud.frame, "world");
  EXPECT_EQ(cloud.sourceWidth, 512u);
}

TEST(VirtualSensor, CloudsAreInTheWorldFrame) {
  auto vs = VirtualSensor::create({{"plane", scenes::box({-5, -5, -0.1}, {5, 5, 0.25}), geometry::Pose::Identity()}});
  const PointCloud c = vs->capture(noiseless(lookAt({1, 1, 2}, {0, 0, 0})), 1);
  ASSERT_GT(c.size(), 1000u);
  for (std::size_t i = 0; i < c.size(); i += 97) EXPECT_NEAR(c.points[i].z(), 0.25, 1e-4);
}

TEST(VirtualSensor, RefusesAMeshWithNoFaces) {
  auto vs = VirtualSensor::create({{"fixture_3", geometry::TriangleMesh{}, geometry::Pose::Identity()}});
  ASSERT_FALSE(vs.ok());
  EXPECT_NE(vs.error().message.find("fixture_3"), std::string::npos);
  EXPECT_NE(vs.error().message.find("no faces"), std::string::npos);
  EXPECT_FALSE(VirtualSensor::create({}).ok());
}

}  // namespace
}  // namespace weldcell::perception
