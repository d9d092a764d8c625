#pragma once
// Shared by the kinematics tests: the bundled robot, the shared-data robots, random configs.
#include <gtest/gtest.h>

#include <random>

#include "TestData.hpp"
#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "kinematics/UrdfLoader.hpp"

namespace weldcell::test {

inline std::filesystem::path bundledRobotUrdf() {
  return sourceDir() / "resources/robots/abb_irb2600/abb_irb2600.urdf";
}
inline std::filesystem::path torchFile() {
  return sourceDir() / "resources/tools/swan_neck_torch/swan_neck_torch.tool.json";
}
inline std::filesystem::path irb2400Urdf() {
  return sharedDataDir() / "robots/ros-industrial_abb/abb_irb2400_support/urdf/irb2400.urdf";
}
inline std::filesystem::path kr16Urdf() {
  return sharedDataDir() / "robots/ros-industrial_kuka_experimental/kuka_kr16_support/urdf/kr16_2.urdf";
}

inline const kinematics::RobotModel& bundledRobot() {
  static const kinematics::RobotModel model = [] {
    auto r = kinematics::loadUrdf(bundledRobotUrdf());
    if (!r) ADD_FAILURE() << r.error().message;
    return r ? *r : kinematics::RobotModel{};
  }();
  return model;
}

/// Uniform in the limits (wide limits clamped to +-limitCap).
inline kinematics::JointVector randomConfig(const kinematics::RobotModel& m, std::mt19937_64& rng, double limitCap = 1e9) {
  kinematics::JointVector q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    std::uniform_real_distribution<double> d(std::max(m.limits(i).lower, -limitCap), std::min(m.limits(i).upper, limitCap));
    q[i] = d(rng);
  }
  return q;
}

/// Translation [m] and rotation [rad] between two poses, accurate near zero (the rotation
/// through the quaternion, not acos of the trace, whose resolution is only ~1e-8 rad).
struct PoseDiff {
  double translation, rotation;
};
inline PoseDiff poseDiff(const geometry::Pose& a, const geometry::Pose& b) {
  return {(a.translation() - b.translation()).norm(), Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle()};
}

}  // namespace weldcell::test
