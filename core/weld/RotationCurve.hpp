#pragma once
/// @file
/// @brief The operator's rotation curve of a weld section: the free rotation about the torch
/// axis as a function of the seam position, given by control points and linear between them
/// (constant beyond the first and the last). It replaces the optimiser's choice where the
/// operator wants another (Robotmaster's hand-edited curve on the optimisation map), is stored
/// in the project per section (project::Workpiece::rotationCurves) and is followed on the map:
/// at each path point the map column nearest to the curve, one arm configuration throughout,
/// the least weighted joint motion among that column's solutions. A curve that crosses a cell
/// no solution can use, changes the arm configuration or steps a joint faster than the
/// optimiser allows is refused with the seam position and the reason.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/Result.hpp"
#include "weld/RotationMap.hpp"
#include "weld/RotationOptimiser.hpp"

namespace weldcell::weld {

/// @brief One control point of a rotation curve.
struct CurvePoint {
  double arcLength = 0.0;  ///< [m] along the section's seam from its start
  double rotation = 0.0;   ///< [rad] about the torch axis, as the map's columns
  friend bool operator==(const CurvePoint&, const CurvePoint&) = default;
};

struct RotationCurve {
  std::vector<CurvePoint> points;  ///< strictly increasing arcLength; empty: no curve
  [[nodiscard]] bool empty() const { return points.empty(); }
  /// @brief The rotation at seam position `arcLength` [m] (see the file comment). Requires !empty().
  [[nodiscard]] double at(double arcLength) const;
  friend bool operator==(const RotationCurve&, const RotationCurve&) = default;
};

/// @brief Checks the control points: at least one, finite, arc lengths >= 0 and strictly
/// increasing, rotations within [-2 pi, 2 pi]. The error names `<context>: point <i>: <field>`.
[[nodiscard]] Status validate(const RotationCurve& curve, std::string_view context = "rotation_curve");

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
/// `context`: when given and the map's solutions are unchecked (a lazy map), the chosen
/// solutions are collision-checked with it (and the map's cells updated), and every cell on the
/// curve is checked before an error is given: a lazy map is followed, or refused, as the fully
/// checked one.
[[nodiscard]] Result<WeldSolution> followRotationCurve(const kinematics::RobotModel& robot, const WeldPath& path,
                                                       RotationMap& map, const RotationCurve& curve,
                                                       const ReachContext* context = nullptr,
                                                       const OptimiserSettings& settings = {},
                                                       const std::optional<kinematics::JointVector>& near = std::nullopt);

}  // namespace weldcell::weld
