#pragma once
/// @file
/// @brief Preprocessing of scene clouds: crop box in the work frame, voxel grid, normals
/// (parallel), and the Difference-of-Normals filter.

#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "perception/PointCloud.hpp"

namespace weldcell::perception {

/// @brief Axis-aligned box given in the work frame; T_world_work places it in the world.
struct CropBox {
  Eigen::AlignedBox3d box;  ///< [m], in the work frame
  geometry::Pose T_world_work = geometry::Pose::Identity();
};

/// @brief Keeps the points inside the box (cloud in the world frame).
[[nodiscard]] PointCloud cropBox(const PointCloud& cloud, const CropBox& crop);

/// @brief One point per occupied voxel of edge `leaf` [m]: the centroid (normals averaged).
[[nodiscard]] PointCloud voxelGrid(const PointCloud& cloud, double leaf);

/// @brief Unoriented PCA normals at `queries` from the `support` points within `radius`,
/// computed in parallel (TBB). Points with fewer than 3 neighbours get a zero normal.
[[nodiscard]] std::vector<Eigen::Vector3f> estimateNormals(const std::vector<Eigen::Vector3f>& queries,
                                                           const std::vector<Eigen::Vector3f>& support, double radius);

/// @brief Difference of Normals (Ioannou et al. 2012): Δn(p, r1, r2) = (n(p, r1) − n(p, r2)) / 2.
struct DonSettings {
  double r1 = 0.005;        ///< small support radius [m] (paper: 5 mm)
  double r2 = 0.05;         ///< large support radius [m] (paper: 50 mm)
  double threshold = 0.1;   ///< keep points with ‖Δn‖ >= threshold (paper: 0.1)
  double maxMagnitude = 1.0;///< and ‖Δn‖ <= this
  /// The large-scale normal is fitted once per voxel of this leaf (r2 / 5 by default) on the
  /// voxel centroids, and each point takes the one of its nearest centroid (it varies over r2,
  /// not over the leaf); 0 fits it at every point on every point.
  double largeScaleLeaf = -1.0;
};

struct DonResult {
  PointCloud kept;                 ///< the query points that passed, with their small-scale normals
  std::vector<float> magnitude;    ///< ‖Δn‖ of every query point (-1 where undefined)
  std::size_t removedFlat = 0;     ///< below threshold (planes at both scales)
  std::size_t removedSparse = 0;   ///< too few neighbours for a normal (isolated outliers)
};

/// @brief DoN filter of `queries` (e.g. a voxel-filtered cloud) against `support` (the dense
/// cloud the normals are fitted on; pass the same cloud for both). Normals are sign-agnostic:
/// ‖Δn‖ = sin(θ/2) for the angle θ between the two unoriented normals.
Result<DonResult> differenceOfNormals(const PointCloud& queries, const PointCloud& support, const DonSettings& settings,
                                      const Progress& progress = Progress::none());

}  // namespace weldcell::perception
