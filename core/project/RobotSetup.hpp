#pragma once
/// @file
/// @brief RobotSetup: which robot the cell holds and where it stands.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Pose.hpp"

namespace weldcell::project {

/// @brief The robot of the cell: a URDF with its package search paths, and its base pose.
///
/// Paths are absolute in memory; the project file stores them relative to itself.
struct RobotSetup {
  std::filesystem::path urdf;                      ///< the robot's URDF file
  std::vector<std::filesystem::path> packagePaths; ///< folders holding packages (ROS_PACKAGE_PATH style)
  std::string baseLink;                            ///< chain base link; empty: the URDF's root
  std::string tipLink;                             ///< chain tip (flange) link; empty: the chain's end
  geometry::Pose T_world_base = geometry::Pose::Identity();  ///< robot base link in the world
  /// The pedestal the robot stands on: a box of these edge lengths [m], along the base frame's
  /// axes, its top face centred on the base origin. Drawn, seen by the sensors and in the
  /// collision world (the base link may touch it). None: no pedestal.
  std::optional<Eigen::Vector3d> pedestal;

  /// @brief Pose of the pedestal box's centre (meaningful when `pedestal` is set).
  [[nodiscard]] geometry::Pose T_world_pedestal() const {
    geometry::Pose T = T_world_base;
    if (pedestal) T.translate(Eigen::Vector3d(0, 0, -pedestal->z() / 2));
    return T;
  }
};

}  // namespace weldcell::project
