#pragma once
/// @file
/// @brief The geometry every seam, weld-section and weld-path function works on: one chord and
/// its braces, made from the parametric joint's parameters or from a joint found in an imported
/// part (FoundJoint).
///
/// Chord frame: the chord axis is its x axis, the chord is centred on its origin (x in
/// [-L/2, L/2]); the brace axes (BraceAxis, see TubularJoint.hpp) are given in it, so the seam
/// formulas of Seam.hpp apply unchanged. `T_part_chord` places the chord frame in the part frame:
/// the identity for a parametric joint, whatever the file's frame makes it for a found one.
/// Every result (seam points, sections, approach poses, weld paths) is in the part frame.

#include <vector>

#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/Pose.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {

struct JointGeometry {
  double chordRadius = 0.0;       ///< [m] outer radius R
  double chordInnerRadius = 0.0;  ///< [m] bore radius; 0 when unknown (no bore found)
  double chordLength = 0.0;       ///< [m] along the chord axis, centred on the chord frame's origin
  Pose T_part_chord = Pose::Identity();
  /// In the chord frame. A brace's origin is on the chord axis, or for an eccentric brace the
  /// point of its axis closest to the chord axis; innerRadius 0 when the bore is unknown.
  std::vector<BraceAxis> braces;
  /// [m] per brace: its wall thickness (outer minus bore radius), 0 when unknown.
  std::vector<double> braceWalls;
  /// [m] a rectangular chord's half outer sides along the chord frame's y and z (its faces'
  /// normals are then +-y and +-z); zero for a round chord (chordRadius).
  Eigen::Vector2d chordHalfSides = Eigen::Vector2d::Zero();

  [[nodiscard]] bool chordRectangular() const { return chordHalfSides.x() > 0.0; }

  /// @brief True when the chord frame is the part frame (a parametric joint).
  [[nodiscard]] bool chordFrameIsPartFrame() const { return T_part_chord.matrix() == Pose::Identity().matrix(); }
};

/// @brief The parametric joint's geometry: T_part_chord = identity, the braces of resolveBraces.
/// Errors: invalid parameters (see validate).
[[nodiscard]] Result<JointGeometry> jointGeometry(const TubularJointParameters& params);

/// @brief A found joint's geometry. The chord frame: origin at the chord's axisPoint, x along its
/// axis (the sign making the axis' largest part-frame component positive), z towards brace 0
/// (perpendicular to the chord axis; for a rectangular chord the normal of the face brace 0
/// leans to most, y and z then along its faces' normals). Each brace: d = its axis (away from the chord), e1 towards
/// its heel (in the plane of d and the chord axis, on the side d leans to; +x for a brace at
/// 90 deg), e2 = d x e1, length from its origin to its far end.
/// A rectangular brace's halfSides follow its faces: e1 and e2 must be its faces' normals (within
/// 2 deg: a brace turned about its own axis against the chord's faces is refused).
/// Errors: no brace, a brace parallel to the chord or not narrower than it, non-finite values,
/// a rectangular section with a non-positive side or a width direction along its axis.
[[nodiscard]] Result<JointGeometry> jointGeometry(const FoundJoint& joint);

}  // namespace weldcell::geometry
