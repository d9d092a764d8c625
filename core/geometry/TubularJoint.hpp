#pragma once
/// @file
/// @brief Parametric tubular T, Y and K joints (offshore jacket nodes): parameters, validation,
/// the resolved brace axes, and the watertight triangle mesh of the welded joint.
///
/// Part frame convention (every length in metres, every angle in radians):
/// - the chord axis is the x axis, the chord is centred at the origin (x in [-L/2, L/2]);
/// - the braces lie in the x-z plane and rise in +z (they stand on the chord's top, z > 0);
/// - a brace's `angle` is the acute angle between its axis and the chord axis, in (0, pi/2];
///   a brace *leans* towards +x or -x: its axis direction is d = (lean cos(angle), 0, sin(angle));
/// - a brace's `position` is the x where its axis crosses the chord axis;
/// - the brace's *heel* is on its lean side (acute dihedral angle between brace and chord), its
///   *toe* on the other side (obtuse dihedral angle), as in AWS D1.1 / API RP 2A.
///
/// K joints: two braces leaning away from each other (brace 0 on the -x side leaning -x, brace 1
/// on the +x side leaning +x), toes facing each other across the gap. As offshore engineers
/// specify K joints, the `gap` (distance between the two crown toes along the chord's top line)
/// is given and the brace positions are derived from it: the toes sit at x = -gap/2 and +gap/2.
/// For K joints, `BraceParameters::position` and `lean` are therefore ignored.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "common/Result.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry {

enum class TubularJointType { T, Y, K };

/// @brief "T", "Y" or "K".
[[nodiscard]] std::string_view toString(TubularJointType type);
/// @brief Parses "T", "Y", "K" (either case); the error names the value.
[[nodiscard]] Result<TubularJointType> parseTubularJointType(std::string_view text);

/// @brief Which way a brace leans along the chord (sign of its axis' x component).
enum class BraceLean { PlusX, MinusX };

struct BraceParameters {
  double outerDiameter = 0.273;       ///< [m] brace outer diameter d (< chord outer diameter)
  double wallThickness = 0.0127;      ///< [m] brace wall t, 0 < t < d/2
  double length = 0.9;                ///< [m] along the brace axis, from the chord axis to the brace end
  double angle = 0.785398163397448;   ///< [rad] to the chord axis, in [10 deg, 90 deg] (default 45 deg)
  double position = 0.0;              ///< [m] x where the brace axis crosses the chord axis (T, Y only)
  BraceLean lean = BraceLean::PlusX;  ///< T, Y only; derived for K
};

/// @brief Everything that defines a joint. Plain aggregate; the project file serialises it.
struct TubularJointParameters {
  TubularJointType type = TubularJointType::Y;
  double chordOuterDiameter = 0.5;   ///< [m] chord outer diameter D
  double chordWallThickness = 0.02;  ///< [m] chord wall T, 0 < T < D/2
  double chordLength = 2.0;          ///< [m] chord length L, centred at x = 0
  /// One brace for T and Y joints, two for K joints.
  std::vector<BraceParameters> braces{BraceParameters{}};
  double gap = 0.06;  ///< [m] K only: distance between the crown toes along the chord top, > 0

  /// @brief Offshore-proportion defaults: chord 0.5 m x 20 mm x 2 m; braces 0.273 m x 12.7 mm;
  /// T: 90 deg, Y: 45 deg, K: 45 deg and 60 deg with a 60 mm gap.
  [[nodiscard]] static TubularJointParameters defaults(TubularJointType type);
};

/// @brief Checks every parameter; the error names it ("braces[1].angle: ...", "gap: ...").
///
/// Rejects: non-finite or non-positive sizes, walls not thinner than the radius, a brace not
/// narrower than the chord, angles outside [10 deg, 90 deg], a T brace that is not at 90 deg,
/// the wrong brace count for the type, a brace too short to clear its heel, a footprint beyond
/// the chord ends, braces whose footprints on the chord overlap (K gap too small, or T/Y braces
/// too close).
[[nodiscard]] Status validate(const TubularJointParameters& params);

/// @brief A brace's axis and frame in the part frame, after deriving K positions.
///
/// Right-handed frame (e1, e2, d): d along the axis (away from the chord), e1 towards the heel
/// (perpendicular to d in the x-z plane), e2 = d x e1 = (0, lean, 0). The angle around the brace
/// t = 0 points along e1 (crown heel), t = pi/2 along e2 (saddle), t = pi to the crown toe.
struct BraceAxis {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< [m] on the chord axis
  Eigen::Vector3d d = Eigen::Vector3d::UnitZ();      ///< axis direction, unit
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();     ///< towards the heel, unit
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();     ///< towards the t = pi/2 saddle, unit
  double outerRadius = 0.0;                          ///< [m] (a rectangular section: the circle around it)
  double innerRadius = 0.0;                          ///< [m]
  double length = 0.0;                               ///< [m] from origin to the brace end along d
  double angle = 0.0;                                ///< [rad] to the chord axis
  /// [m] a rectangular section's half outer sides along e1 and e2; zero for a round one (the
  /// parametric joint's braces are round).
  Eigen::Vector2d halfSides = Eigen::Vector2d::Zero();

  [[nodiscard]] bool rectangular() const { return halfSides.x() > 0.0; }
};

/// @brief The brace axes of valid parameters (K positions derived from the gap).
[[nodiscard]] Result<std::vector<BraceAxis>> resolveBraces(const TubularJointParameters& params);

/// @brief How finely the joint is triangulated.
struct TubularJointTessellation {
  int segmentsAround = 96;  ///< around the chord and around each brace (also the seam's points), >= 12
  int segmentsAlong = 16;   ///< along the chord and along each brace, >= 1
};

/// @brief The joint as one welded solid: a closed, outward-oriented triangle mesh.
///
/// Model: the chord is a tube (outer and bore cylinders, annular end faces). Each brace is a
/// tube standing on the chord's outer surface: its outer and inner cylinders are trimmed by the
/// chord's outer cylinder along the exact intersection curves (the seam for the outer one), so
/// the brace wall closes on the chord; the chord wall is not cut, and the chord surface inside
/// the brace's inner curve is the bottom of the brace bore. The chord surface is meshed in
/// (x, angle) coordinates with the seam points as shared vertices, so the mesh is watertight.
/// Errors: invalid parameters (see validate) or tessellation settings, named.
[[nodiscard]] Result<TriangleMesh> makeTubularJointMesh(const TubularJointParameters& params,
                                                        const TubularJointTessellation& tessellation = {});

}  // namespace weldcell::geometry
