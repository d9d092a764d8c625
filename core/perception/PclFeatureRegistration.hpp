#pragma once
/// @file
/// @brief PCL's feature-based global registration — FPFH features, SampleConsensusPrerejective
/// (RANSAC on feature correspondences with the polygonal prerejection), then PCL's ICP — behind
/// a std + Eigen interface: the stronger baseline the benchmark compares the pipeline with
/// (PCL's tutorial "Robust pose estimation of rigid objects", tuned for Kinect-scale scenes).

#include <cstdint>
#include <vector>

#include "geometry/Pose.hpp"

namespace weldcell::perception {

struct PclFeatureRegistrationOptions {
  double voxel = 0.01;              ///< both clouds voxel-filtered at this leaf first [m]
  double normalRadius = 0.03;       ///< [m] (3 voxels: Kinect noise is 3-6 mm at 1.5-2 m)
  double featureRadius = 0.075;     ///< FPFH support [m] (7.5 voxels)
  int maxIterations = 50000;        ///< RANSAC iterations
  int samples = 3;                  ///< correspondences per hypothesis
  int correspondenceRandomness = 5; ///< nearest features to choose from
  double similarityThreshold = 0.9; ///< polygonal edge-length similarity of the prerejection
  double maxCorrespondenceDistance = 0.025;   ///< inlier distance of the RANSAC [m] (2.5 voxels)
  double inlierFraction = 0.25;     ///< of the source points, for a hypothesis to be accepted
  int icpIterations = 40;           ///< the ICP after it (PCL point-to-point)
  double icpMaxCorrespondenceDistance = 0.03;  ///< [m]
  std::uint64_t seed = 1;           ///< std::srand before the RANSAC (PCL draws with std::rand)
};

struct PclFeatureRegistrationOutcome {
  geometry::Pose T_target_source = geometry::Pose::Identity();
  bool converged = false;       ///< SampleConsensusPrerejective found a hypothesis
  double inlierFraction = 0.0;  ///< of its best hypothesis
  double featureSeconds = 0.0;  ///< voxel, normals and FPFH of both clouds [s]
  double ransacSeconds = 0.0;   ///< SampleConsensusPrerejective [s]
  double icpSeconds = 0.0;      ///< the ICP after it [s]
};

/// @brief Aligns `source` (e.g. the cropped scene) to `target` (the model) with no initial
/// guess: FPFH + SampleConsensusPrerejective, then ICP from its pose.
PclFeatureRegistrationOutcome pclFeatureRegistration(const std::vector<Eigen::Vector3f>& source,
                                                     const std::vector<Eigen::Vector3f>& target,
                                                     const PclFeatureRegistrationOptions& options = {});

}  // namespace weldcell::perception
