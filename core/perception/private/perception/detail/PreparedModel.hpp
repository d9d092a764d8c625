#pragma once
/// @file
/// @brief Internal: what RegistrationModel holds — the model at full and at coarse resolution,
/// each with normals and a kd-tree.

#include "perception/PointCloud.hpp"
#include "perception/RegistrationModel.hpp"
#include "perception/detail/KdTree.hpp"

namespace weldcell::perception::detail {

struct PreparedModel {
  PointCloud cloud;  ///< finite points with normals (part frame)
  KdTree tree;       ///< over cloud.points
  double coarseVoxel = 0.0;
  PointCloud coarse;  ///< cloud voxel-filtered at coarseVoxel, with normals
  KdTree coarseTree;  ///< over coarse.points
  Eigen::Vector3d coarseCentroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d longAxis = Eigen::Vector3d::UnitX();  ///< principal axis of `coarse` (unit)
};

/// The one way into a RegistrationModel's data, for the registration's internals.
struct RegistrationModelAccess {
  [[nodiscard]] static const PreparedModel& of(const RegistrationModel& m) { return *m.data_; }
};

/// @brief What `model` holds: the prepared clouds and their kd-trees.
[[nodiscard]] inline const PreparedModel& prepared(const RegistrationModel& model) {
  return RegistrationModelAccess::of(model);
}

}  // namespace weldcell::perception::detail
