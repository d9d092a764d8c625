#pragma once
/// @file
/// @brief The operator's rotation curve of a weld section: the free rotation about the torch
/// axis as a function of the seam position, given by control points and linear between them
/// (constant beyond the first and the last). It replaces the optimiser's choice where the
/// operator wants another (Robotmaster's hand-edited curve on the optimisation map) and is
/// stored in the project per section (project::Workpiece::rotationCurves); CurveFollowing.hpp
/// follows it on a section's map. A plain value: cheap to include (every Cell does).

#include <string_view>
#include <vector>

#include "common/Result.hpp"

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

}  // namespace weldcell::weld
