#pragma once
/// @file
/// @brief LinkFrames: world frames of every link of one robot, precomputed per joint so that
/// a configuration costs one rotation product per link (the collision check's inner loop).

#include <Eigen/Core>
#include <vector>

#include "kinematics/RobotModel.hpp"

namespace weldcell::kinematics {

/// @brief A rigid frame as rotation and origin (what FCL's setTransform takes).
struct Frame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// @brief World frames of every link of a model, the same values as
/// T_world_base * forwardKinematicsAll(model, q) (to rounding), computed faster.
///
/// Each revolute joint's T_parent_joint * Rot(axis, q) is expanded by Rodrigues' formula into
/// R_pj + sin q * R_pj [a]x + (1 - cos q) * R_pj [a]x^2 with the three matrices stored, so a joint
/// costs a sincos, a matrix sum and one product with its parent frame.
class LinkFrames {
 public:
  LinkFrames() = default;
  LinkFrames(const RobotModel& model, const Pose& T_world_base);

  /// @brief World frames of every link (index as in model.links). Requires q.size() == dof.
  void evaluate(const JointVector& q, std::vector<Frame>& T_world_links) const;

 private:
  struct Step {
    int parent = 0, child = 0, active = -1;   ///< active: index into q, -1 for a fixed joint
    bool prismatic = false;
    Eigen::Matrix3d R0, Rsin, Rcos;           ///< R_pj, R_pj [a]x, R_pj [a]x^2 (revolute)
    Eigen::Vector3d p0, dp;                   ///< t_pj; R_pj a (prismatic)
  };
  Frame base_;
  std::vector<Step> steps_;
  std::size_t links_ = 0;
};

/// @brief a * b for frames (inlined here: the generic Isometry3d product is not).
inline Frame compose(const Frame& a, const Frame& b) {
  Frame c;
  c.R.noalias() = a.R.lazyProduct(b.R);
  c.p.noalias() = a.R.lazyProduct(b.p);
  c.p += a.p;
  return c;
}

}  // namespace weldcell::kinematics
