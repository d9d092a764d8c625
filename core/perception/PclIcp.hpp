#pragma once
/// @file
/// @brief PCL's point-to-point IterativeClosestPoint (the paper's registration) behind a
/// std + Eigen interface; also the reference the benchmark compares the pipeline with.

#include <vector>

#include "geometry/Pose.hpp"

namespace weldcell::perception {

struct PclIcpOptions {
  /// true: PCL's defaults untouched (10 iterations, unlimited correspondence distance,
  /// no epsilon) — the baseline of the benchmark. false: the fields below apply.
  bool pclDefaults = false;
  int maxIterations = 10;                 ///< paper: 10
  double maxCorrespondenceDistance = 0.05;///< [m]
  double transformationEpsilon = 1e-8;
  double euclideanFitnessEpsilon = 1e-10;
};

struct PclIcpOutcome {
  geometry::Pose T_target_source = geometry::Pose::Identity();
  bool converged = false;   ///< PCL's hasConverged()
  double pclFitness = 0.0;  ///< PCL's getFitnessScore() (mean squared distance, all pairs)
  int iterations = 0;       ///< the iterations PCL ran
};

/// @brief pcl::IterativeClosestPoint<PointXYZ, PointXYZ> with a FLANN kd-tree, from `init`.
PclIcpOutcome pclIcp(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target,
                     const geometry::Pose& init, const PclIcpOptions& options);

}  // namespace weldcell::perception
