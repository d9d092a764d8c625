#pragma once
/// @file
/// @brief Following the operator's rotation curve (RotationCurve.hpp) on a section's map: at
/// each path point the map column nearest to the curve, one arm configuration throughout, the
/// least weighted joint motion among that column's solutions. A curve that crosses a cell no
/// solution can use, changes the arm configuration or steps a joint faster than the optimiser
/// allows is refused with the seam position and the reason.

#include <optional>

#include "common/Result.hpp"
#include "weld/RotationCurve.hpp"
#include "weld/RotationMap.hpp"
#include "weld/RotationOptimiser.hpp"

namespace weldcell::weld {

/// @brief A curve through `count` (>= 2) evenly spaced points of `piece` of a solution on `path`
/// and `map` (the rotations the piece uses there): where the editor's control points start.
[[nodiscard]] RotationCurve curveOf(const WeldPath& path, const RotationMap& map, const WeldPiece& piece,
                                    int count = 5);

/// @brief The map column nearest to `rotation` (wrapped by 2 pi into the map's range).
[[nodiscard]] int nearestColumn(const RotationMap& map, double rotation);

/// @brief The joint path that follows `curve` over `map` of `path` (see the file comment): one
/// piece covering every point, or an error whose message gives the seam position in mm and the
/// reason ("rotation curve: at s = 112 mm the rotation 35 deg is colliding (tool - workpiece)",
/// "... is out of limits", "... changes the arm configuration", "...: joint 4 steps 3.1 deg/mm
/// (limit 2 deg/mm)"; the rotation is the map column's). Of the arm configurations the curve's
/// cells offer at every point, the one of least cost as the optimiser counts it (weighted joint
/// motion plus its limit and singularity penalties; `near` a tie-break as there) is taken.
/// `context`: when given, the joint path is solved at the curve's own rotation at each point
/// (the analytic solution of the chosen configuration nearest to the column's: columns are 5 deg
/// apart, and a curve between two would otherwise turn the wrist a whole column in one step);
/// those solutions are within a half column of the map's checked ones and the program's dense
/// check covers them. When the map's solutions are unchecked (a lazy map), the column solutions
/// on the curve are collision-checked with context->collisionFree (and the map's cells updated),
/// and every cell on the curve is checked before an error is given: a lazy map is followed, or
/// refused, as the fully checked one.
[[nodiscard]] Result<WeldSolution> followRotationCurve(const kinematics::RobotModel& robot, const WeldPath& path,
                                                       RotationMap& map, const RotationCurve& curve,
                                                       const ReachContext* context = nullptr,
                                                       const OptimiserSettings& settings = {},
                                                       const std::optional<kinematics::JointVector>& near = std::nullopt);

}  // namespace weldcell::weld
