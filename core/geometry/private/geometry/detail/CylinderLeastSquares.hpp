#pragma once
/// @file
/// @brief An infinite cylinder and its least-squares fit to points (Levenberg-Marquardt on the
/// point-to-cylinder distance |(p - c) x a| - r), for TubeFit.

#include <Eigen/Core>
#include <vector>

namespace weldcell::geometry::detail {

struct Cylinder {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< [m] on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit
  double radius = 0.0;                              ///< [m]

  /// [m] signed distance of p to the surface (positive outside).
  [[nodiscard]] double distance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d v = p - point;
    return (v - v.dot(axis) * axis).norm() - radius;
  }
};

/// @brief The cylinder minimising the sum of squared distances of `points`, from `initial`
/// (LM, at most `iterations` steps; the axis point is kept the one nearest to the old point).
[[nodiscard]] Cylinder refineCylinder(const std::vector<Eigen::Vector3d>& points, const Cylinder& initial,
                                      int iterations = 40);

/// @brief [m] root mean square of the points' distances to the cylinder (0 for no points).
[[nodiscard]] double rmsDistance(const std::vector<Eigen::Vector3d>& points, const Cylinder& c);

}  // namespace weldcell::geometry::detail
