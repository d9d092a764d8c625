#pragma once
/// @file
/// @brief The weld seam of a tubular joint: the analytic intersection curve of a brace's outer
/// cylinder with the chord's outer cylinder (the saddle curve), with tangents and normals; and
/// for rectangular hollow sections (outerSeamPoint) the brace's flat faces met with the chord's
/// face (a polygon on the face).
///
/// For a brace with axis origin O on the chord axis, direction d and frame (e1, e2, d) (see
/// BraceAxis), a point of the brace cylinder of radius r is Q(a, t) = O + a d + r (cos t e1 +
/// sin t e2). The seam is where Q lies on the chord cylinder y^2 + z^2 = R^2 on the brace side:
/// with u = r (cos t e1 + sin t e2) and the y-z parts d', u', a(t) is the larger root of
/// |a d' + u'|^2 = R^2. For a brace at angle phi in the x-z plane this is the classic saddle curve
///   y = lean r sin t,  z = sqrt(R^2 - r^2 sin^2 t),  a(t) = (z + r cos t cos phi) / sin phi,
///   x = x_brace + lean (a(t) cos phi + r cos t sin phi).
/// t = 0 is the crown heel, t = pi/2 and 3 pi/2 the saddles, t = pi the crown toe.

#include <Eigen/Core>
#include <vector>

#include "common/Result.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {

/// @brief One point of a seam, everything in the part frame.
struct SeamPoint {
  double t = 0.0;                                          ///< [rad] angle around the brace
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< [m]
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();      ///< unit, direction of increasing t
  Eigen::Vector3d chordNormal = Eigen::Vector3d::UnitZ();  ///< unit, outward from the chord
  Eigen::Vector3d braceNormal = Eigen::Vector3d::UnitX();  ///< unit, outward from the brace
};

/// @brief a(t): distance along the brace axis from its origin to the curve where the brace
/// cylinder of `radius` meets the chord cylinder of `chordRadius`. Needs radius < chordRadius.
[[nodiscard]] double seamAxialCoordinate(const BraceAxis& brace, double radius, double chordRadius, double t);

/// @brief The seam point at t of a brace cylinder of `radius` on a chord of `chordRadius`.
[[nodiscard]] SeamPoint seamPoint(const BraceAxis& brace, double radius, double chordRadius, double t);

/// @brief The seam point at t of `brace` (one of joint.braces) on the outer surfaces, in the
/// chord frame, for any section. A round brace on a round chord: seamPoint(brace,
/// brace.outerRadius, joint.chordRadius, t), bit for bit. A rectangular brace: its generator
/// through the boundary point of its section in the direction cos t e1 + sin t e2 (t = 0 the
/// middle of the heel face), braceNormal its face's normal (the mean of two at an edge). A
/// rectangular chord: the generator meets the plane of the face the brace lands on (the face
/// whose normal is nearest d); chordNormal that face's, or along the face's edge where the brace's
/// face is flush with the chord's side face (within 0.5 mm: a brace as wide as the face, the
/// flare-bevel seam of a matched connection) the mean of the two faces' normals. The tangent is across both normals (the mean of the sides' at a corner).
[[nodiscard]] SeamPoint outerSeamPoint(const JointGeometry& joint, const BraceAxis& brace, double t);

/// @brief outerSeamPoint at t in [from, to], its normals and tangent those of the side of the
/// range it lies on: at a corner that ends the range (a weld section starting at a rectangular
/// brace's edge) the side's own, not the mean of the two. Round on round: outerSeamPoint.
[[nodiscard]] SeamPoint outerSeamPointWithin(const JointGeometry& joint, const BraceAxis& brace, double t, double from,
                                             double to);

/// @brief The t in [0, 2 pi), ascending, where the seam of `brace` has a corner: a rectangular
/// brace's four edges (atan2(b, a) and its mirrors for half sides a, b); none for a round brace.
[[nodiscard]] std::vector<double> seamCorners(const BraceAxis& brace);

/// @brief The chord-frame axis (1: y, 2: z) along the normal of the rectangular chord's face that
/// `brace` lands on: the face its direction d points through (d's y and z parts weighed by the
/// chord's half sides). Only for a rectangular chord.
[[nodiscard]] int landingFaceAxis(const JointGeometry& joint, const BraceAxis& brace);

/// @brief The seam's position alone, cheaper: no normals, no tangent (for round on round by the
/// general intersection, so its last bits may differ from seamPoint's closed form).
[[nodiscard]] Eigen::Vector3d outerSeamPosition(const JointGeometry& joint, const BraceAxis& brace, double t);

/// @brief True when the brace and the chord are both round (the closed-form saddle curve).
[[nodiscard]] inline bool roundOnRound(const JointGeometry& joint, const BraceAxis& brace) {
  return !joint.chordRectangular() && !brace.rectangular();
}

/// @brief `count` seam points of brace `brace` (outer surfaces), t = 2 pi k / count.
/// Errors: invalid parameters, brace index out of range, count < 3.
[[nodiscard]] Result<std::vector<SeamPoint>> sampleSeam(const TubularJointParameters& params, int brace, int count);

/// @brief The same for any joint (parametric or found): the points in the part frame.
[[nodiscard]] Result<std::vector<SeamPoint>> sampleSeam(const JointGeometry& joint, int brace, int count);

/// @brief A seam point computed in the chord frame (seamPoint of joint.braces[i]), in the part
/// frame: unchanged (bit for bit) when the chord frame is the part frame.
[[nodiscard]] SeamPoint toPartFrame(const JointGeometry& joint, const SeamPoint& chordFramePoint);

/// @brief "seam: brace 3 does not exist (the joint has 2)" when `brace` is out of range.
[[nodiscard]] Status checkBraceIndex(const JointGeometry& joint, int brace);

}  // namespace weldcell::geometry
