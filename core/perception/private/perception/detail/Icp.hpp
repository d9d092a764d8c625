#pragma once
/// @file
/// @brief Internal: a lean ICP (point-to-plane or point-to-point) on a prebuilt kd-tree, used
/// by the global search (many short runs) and the final refinement.

#include <cstdint>
#include <vector>

#include "common/Progress.hpp"
#include "geometry/Pose.hpp"
#include "perception/PointCloud.hpp"
#include "perception/detail/KdTree.hpp"

namespace weldcell::perception::detail {

struct IcpOptions {
  int maxIterations = 30;
  double maxDistance = 0.05;   ///< correspondence distance at the start [m]
  double minDistance = 0.01;   ///< it shrinks to 3 x rmse, not below this [m]
  double epsilon = 1e-6;       ///< stop when the update is smaller [m, rad]
  bool pointToPlane = true;    ///< needs target normals
  /// Neighbours up to (1 + approximation) times farther than the nearest are accepted (0:
  /// exact): fast, and enough for a coarse alignment.
  float approximation = 0.0f;
};

struct IcpOutcome {
  geometry::Pose T_target_source = geometry::Pose::Identity();
  int iterations = 0;
  bool converged = false;
  double distance = 0.0;  ///< the correspondence distance reached [m]: a run continued from here starts at it
};

/// @brief The nearest of `points` (indexed by `tree`) to q within sqrt(maxDist2), as
/// KdTree::nearest, searching only inside the distance to `hint` (an index into `points`, or -1):
/// the same answer (up to ties) for far less work when the hint is close.
std::int64_t nearestFrom(const KdTree& tree, const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& q,
                         float maxDist2, std::int64_t hint, float& dist2, float approx = 0.0f);

/// @brief Aligns `source` to `target` (whose tree is `tree`) starting at `init`.
IcpOutcome icp(const std::vector<Eigen::Vector3f>& source, const PointCloud& target, const KdTree& tree,
               const geometry::Pose& init, const IcpOptions& options, const Progress& progress);

struct Score {
  double fitness = 0.0;      ///< mean squared distance of inliers
  double inlierRatio = 0.0;
  std::size_t inliers = 0;
  /// Truncated least squares: mean of min(d², inlierDistance²) over all points — ranks poses
  /// by overlap and residual together (lower is better).
  double truncatedCost = 0.0;
};
/// @brief Residuals of source mapped by T against the target tree, inliers within `inlierDistance`.
Score score(const std::vector<Eigen::Vector3f>& source, const KdTree& tree, const geometry::Pose& T,
            double inlierDistance);

}  // namespace weldcell::perception::detail
