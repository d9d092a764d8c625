#pragma once
/// @file
/// @brief The free rotation about the torch axis chosen along a weld path by dynamic
/// programming over the rotation map (Descartes' ladder graph): the joint path with the least
/// joint motion plus penalties for joint-limit margin and wrist-singularity proximity, with no
/// change of arm configuration and no joint step over a bound per mm of seam inside one weld.
/// Where no continuous path covers the section it is split at the least bad place (the arc
/// goes off, the torch retracts, re-orients and re-approaches), and spans no solution reaches
/// are reported with their seam interval and reason.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "weld/RotationMap.hpp"

namespace weldcell::weld {

/// Between consecutive points the rotation may change by ceil(2 * (the joint-step bound over the
/// point spacing) / the sampling step) + 1 columns (3 columns, 15 deg, at 2 mm, 2 deg/mm, 5 deg): a
/// turn about the torch axis turns at least one joint by a comparable angle, and the window keeps
/// the DP linear in the rotations. The least joint motion is the least within that window.
struct OptimiserSettings {
  double maxJointStepPerMm = 0.0349065850398866;  ///< [rad per mm of seam] any joint (2 deg/mm)
  double limitMargin = 0.174532925199433;  ///< [rad] within this of a limit the margin penalty grows (10 deg)
  double limitWeight = 0.05;               ///< penalty weight [rad] at the limit itself
  double singularityMargin = 0.349065850398866;  ///< [rad] |q5| below this the singularity penalty grows (20 deg)
  double singularityWeight = 0.05;         ///< penalty weight [rad] at q5 = 0
  /// Joint weights of the motion cost (the wrist moves faster than the arm); empty: all 1.
  std::vector<double> jointWeights;
};

/// @brief A continuous piece of the weld: points first..last of the path, welded with the arc on.
struct WeldPiece {
  int first = 0;
  int last = 0;
  std::vector<int> rotationIndex;           ///< per point of the piece, a column of the map
  /// [rad] per point of the piece, the rotation `q` is solved at where it is not its column's
  /// (a followed operator curve, CurveFollowing.hpp); empty: the columns' own.
  std::vector<double> rotations;
  std::vector<kinematics::JointVector> q;   ///< per point of the piece
  kinematics::ArmConfiguration configuration;  ///< the same at every point
  double cost = 0.0;                        ///< motion + penalties [rad]
};

/// @brief Points of the path no usable solution covers (or that no piece could join).
struct UnweldedSpan {
  int first = 0;
  int last = 0;
  double sFrom = 0.0;  ///< [m] arc length of the first point
  double sTo = 0.0;    ///< [m] of the last
  std::string reason;  ///< e.g. "colliding at every rotation (tool - workpiece)"
};

/// @brief The rotation [rad] point k of `piece` is welded at: its own (a followed curve) or its column's.
[[nodiscard]] inline double pieceRotation(const RotationMap& map, const WeldPiece& piece, std::size_t k) {
  return k < piece.rotations.size() ? piece.rotations[k] : map.rotations[static_cast<std::size_t>(piece.rotationIndex[k])];
}

struct WeldSolution {
  std::vector<WeldPiece> pieces;     ///< in path order; one piece covering every point when whole
  std::vector<UnweldedSpan> gaps;    ///< spans not welded
  [[nodiscard]] bool whole(int pointCount) const {
    return gaps.empty() && pieces.size() == 1 && pieces.front().first == 0 && pieces.front().last == pointCount - 1;
  }
  std::string message;  ///< "welded whole", "split at s = 112 mm (configuration change)", ...
  /// @brief The map column each of `pointCount` path points is welded at, -1 where not welded.
  [[nodiscard]] std::vector<int> columns(int pointCount) const {
    std::vector<int> c(static_cast<std::size_t>(std::max(0, pointCount)), -1);
    for (const auto& p : pieces)
      for (int i = p.first; i <= p.last && i < pointCount; ++i)
        c[static_cast<std::size_t>(i)] = p.rotationIndex[static_cast<std::size_t>(i - p.first)];
    return c;
  }
};

/// @brief Optimises over `map` of `path` for `robot` (its limits; the map's solutions are its).
/// `near`: a configuration the first point should be close to (e.g. the previous section's
/// end); weighs in only as a tie-break.
[[nodiscard]] WeldSolution optimiseRotation(const kinematics::RobotModel& robot, const WeldPath& path,
                                            const RotationMap& map,
                                            const OptimiserSettings& settings = {},
                                            const std::optional<kinematics::JointVector>& near = std::nullopt);

/// @brief optimiseRotation over a map made with context.deferCollisions: checks collisions
/// (context.collisionFree) only at the optimal path's nodes; where one collides, every unchecked
/// solution of that path point is checked and marked in `map`, and the path is optimised again,
/// until every node of it is checked. The same answer as the fully checked map gives, at a
/// fraction of the checks where few rotations collide.
[[nodiscard]] WeldSolution optimiseRotationLazy(const kinematics::RobotModel& robot, const WeldPath& path, RotationMap& map,
                                                const ReachContext& context, const OptimiserSettings& settings = {},
                                                const std::optional<kinematics::JointVector>& near = std::nullopt);

}  // namespace weldcell::weld
