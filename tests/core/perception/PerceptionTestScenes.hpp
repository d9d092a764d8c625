#pragma once
// Test scenes built in code: cylinders and boxes, a tubular-joint-like part (a chord with an
// inclined brace, so no yaw symmetry), a bench, a clamp, two perpendicular sensors.
#include <cmath>
#include <vector>

#include "common/Units.hpp"
#include "geometry/TriangleMesh.hpp"
#include "perception/ModelCloud.hpp"
#include "perception/Preprocess.hpp"
#include "perception/Sensor.hpp"
#include "perception/VirtualSensor.hpp"

namespace weldcell::perception::scenes {

/// Closed cylinder along +z from z = 0 to z = length, radius r, `segments` facets.
inline geometry::TriangleMesh cylinder(double r, double length, int segments = 64) {
  geometry::TriangleMesh m;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * units::kPi * i / segments;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), length);
  }
  const int c0 = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, 0);
  m.vertices.emplace_back(0, 0, length);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(c0, b1, b0);
    m.triangles.emplace_back(c0 + 1, t0, t1);
  }
  return m;
}

inline geometry::TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

/// A Y-joint-like part, frame at the chord centre: chord along x (r = 0.1 m, 0.8 m long),
/// brace r = 0.06 m inclined 60° from the chord toward +x, offset in x so nothing is symmetric.
inline geometry::TriangleMesh joint() {
  geometry::TriangleMesh chord = cylinder(0.1, 0.8, 96);
  geometry::Pose T = geometry::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(units::kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.4, 0, 0);
  chord.transform(T);
  geometry::TriangleMesh brace = cylinder(0.06, 0.4, 64);
  geometry::Pose B = geometry::Pose::Identity();
  B.linear() = Eigen::AngleAxisd(units::kPi / 6, Eigen::Vector3d::UnitY()).toRotationMatrix();  // 60° from chord
  B.translation() = Eigen::Vector3d(0.1, 0, 0.0);
  brace.transform(B);
  chord.append(brace);
  return chord;
}

/// The nominal pose of the part: resting on the bench (top at z = 0.75) at (0.0, 0.0).
inline geometry::Pose nominalPose() {
  geometry::Pose T = geometry::Pose::Identity();
  T.translation() = Eigen::Vector3d(0.0, 0.0, 0.85);
  return T;
}

inline std::vector<SceneObject> fixedObjects(bool withClamp = true) {
  std::vector<SceneObject> o;
  o.push_back({"bench", box({-1.5, -1.5, 0.0}, {1.5, 1.5, 0.75}), geometry::Pose::Identity()});
  if (withClamp) o.push_back({"clamp", box({-0.45, -0.16, 0.75}, {-0.36, 0.16, 0.80}), geometry::Pose::Identity()});
  return o;
}

inline std::vector<SensorSpec> sensors(NoiseModel::Type noise = NoiseModel::Type::Kinect) {
  std::vector<SensorSpec> s(2);
  s[0].name = "cam_a";
  s[0].T_world_sensor = lookAt({1.0, 0.2, 2.0}, {0.0, 0.0, 0.85});
  s[1].name = "cam_b";
  s[1].T_world_sensor = lookAt({-0.2, -1.0, 2.0}, {0.0, 0.0, 0.85});
  for (auto& x : s) x.noise.type = noise;
  return s;
}

/// Work-frame crop: above the bench top, around the bench centre.
inline CropBox benchCrop(double margin = 0.0) {
  CropBox c;
  c.box = Eigen::AlignedBox3d(Eigen::Vector3d(-1.2 - margin, -1.2 - margin, 0.76),
                              Eigen::Vector3d(1.2 + margin, 1.2 + margin, 1.8 + margin));
  return c;
}

inline const PointCloud& jointModelCloud() {
  static const PointCloud cloud = *makeModelCloud(joint());
  return cloud;
}

/// Captures of the scene with the part at T_world_part.
inline std::vector<PointCloud> capture(const geometry::Pose& T_world_part, std::uint64_t seed,
                                       NoiseModel::Type noise = NoiseModel::Type::Kinect, bool clamp = true) {
  auto objects = fixedObjects(clamp);
  objects.push_back({"workpiece", joint(), T_world_part});
  auto sensor = VirtualSensor::create(objects);
  std::vector<PointCloud> out;
  std::uint64_t k = 0;
  for (const auto& s : sensors(noise)) out.push_back(sensor->capture(s, seed + k++));
  return out;
}

}  // namespace weldcell::perception::scenes
