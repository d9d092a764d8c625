#pragma once
/// @file
/// @brief Internal: the global first guess for an upright workpiece — yaw hypotheses around
/// the scene centroid, each polished by a short coarse ICP, the best kept.

#include <cmath>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "common/Units.hpp"
#include "perception/PointCloud.hpp"
#include "perception/detail/PreparedModel.hpp"

namespace weldcell::perception::detail {

struct GlobalSearchOptions {
  int yawHypotheses = 24;
  Eigen::Matrix3d uprightRotation = Eigen::Matrix3d::Identity();
  std::size_t maxPoints = 400;  ///< scene points per hypothesis
  int keep = 4;                 ///< distinct hypotheses (one per basin) refined at full resolution
  /// Refined hypotheses whose truncated cost is within this factor of the best's are returned
  /// (for the caller's final ICP to decide); the others are clearly worse and dropped.
  double ambiguity = 1.5;
  /// Poses tilted further from upright than this [rad] are dropped while an upright one is
  /// left (tiltFromUpright); π keeps every pose.
  double maxTilt = units::kPi;
  std::uint64_t seed = 1;
};

/// @brief The angle [rad] between the vertical and the upright axis of the part at
/// `T_model_scene` (scene → model; the part is upright at rotation Rz(yaw) * uprightRotation).
[[nodiscard]] double tiltFromUpright(const geometry::Pose& T_model_scene, const Eigen::Matrix3d& uprightRotation);

struct GlobalSearchResult {
  /// The refined hypotheses, one per basin, best first (at most `keep`, only those within
  /// `ambiguity` of the best). A nearly symmetric
  /// part (a K joint turned by 180 deg) can score almost alike in two basins at this stage;
  /// the caller's final ICP decides between them.
  std::vector<geometry::Pose> T_model_scene;
  double inlierRatio = 0.0;  ///< of the best, at the refinement's inlier distance
  int hypotheses = 0;
};

/// @brief Starts beside a refined pose `T_model_scene` for one more ICP each: the part turned by
/// ±`angle` [rad] about its long (principal) axis through its top (the highest point when
/// upright, `uprightRotation` as in the options). A tubular joint's long chord and its braces'
/// tips hold ICP in a near basin ~20 mm / 2 deg off, a turn about such an axis away (seen in the
/// demo-cell sweep); from these starts ICP finds the true one.
std::vector<geometry::Pose> chordTurnStarts(const PreparedModel& model, const Eigen::Matrix3d& uprightRotation,
                                            const geometry::Pose& T_model_scene, double angle);

/// @brief Starts beside a refined pose `T_model_scene` for one more ICP each: the part shifted
/// by ±`step` [m] along each axis of the scene frame (six starts). A tubular joint on its
/// saddles also holds ICP in a near basin a shift away: the demo part 600 mm along -x was found
/// 20 mm beside and 7 mm above the truth (1.7 deg tilted, 83 % inliers against the truth's 85 %)
/// from every other start; from the start 20 mm below, ICP finds the true pose.
std::vector<geometry::Pose> shiftStarts(const geometry::Pose& T_model_scene, double step);

/// @brief A start for one more ICP: the part at `T_model_scene` turned by 180 deg about the
/// vertical through its frame's origin (the chord's centre for a tubular joint), and set upright
/// (`uprightRotation`) at that yaw. A K joint's two braces swap places under that turn and the
/// chord fits either way: the coarse search can settle turned round and miss the true basin
/// (with fewer inliers than the true pose, but enough to pass). A coarse pose
/// turned round is often tilted too (the demo part 400 mm up, cut by the crop: 16-26 deg), and
/// from that tilt the turned start settled tilted; upright, it finds the part.
geometry::Pose halfTurnStart(const Eigen::Matrix3d& uprightRotation, const geometry::Pose& T_model_scene);

/// `scene` drives the yaw hypotheses (e.g. DoN-filtered), `refineScene` the refinement of the
/// best; the hypotheses run on the model's coarse copy (at its coarse voxel), the refinement on
/// the full model.
Result<GlobalSearchResult> globalSearch(const PointCloud& scene, const PointCloud& refineScene,
                                        const PreparedModel& model, const GlobalSearchOptions& options,
                                        const Progress& progress);

}  // namespace weldcell::perception::detail
