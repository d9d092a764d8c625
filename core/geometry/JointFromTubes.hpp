#pragma once
/// @file
/// @brief The tubular joint the tubes of an imported part make (from a mesh's cylinder fit or a
/// STEP file's cylindrical faces): the widest tube is the chord, a brace is a tube whose axis
/// crosses the chord axis (or passes it eccentrically, landing whole on the chord) and that ends
/// on the chord surface. Any number of braces: T, Y, K, KT, X, multiplanar.

#include <vector>

#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/JointGeometry.hpp"

namespace weldcell::geometry {

struct JointFromTubesSettings {
  /// [m] a brace's near end may lie this far beyond its seam's range along its axis (a coarse
  /// mesh, a hole at the seam), plus `endToleranceFraction` of its radius.
  double endTolerance = 0.003;
  double endToleranceFraction = 0.15;
  /// [rad] a tube closer than this to the chord's direction is parallel to it, not a brace.
  double minBraceAngle = 0.1745;  // 10 deg
};

/// @brief The joint of `tubes` (in any order): chord = the widest (then the longest); every
/// other tube that is a brace, its axis turned to point away from the chord, in order along the
/// chord axis (then around it). Tubes that are not braces (parallel to the chord, not touching
/// it, ending off its surface) are left out with a warning (diagnostics, "geometry").
/// Errors: fewer than two tubes ("only one tube found"); no brace (each tube's reason); an
/// eccentric brace that overhangs the chord (its offset plus radius beyond the chord radius);
/// a brace not narrower than the chord; two braces whose footprints on the chord overlap
/// (naming both).
/// @brief How far [m] a brace's generators pass outside the chord of `joint` (positive: it
/// overhangs, and jointFromTubes refuses it beyond endTolerance): for a round chord the generator
/// lines' distance from the chord axis beyond its radius, for a rectangular one the seam's
/// distance across the landing face beyond the face's half side.
[[nodiscard]] double braceOverhang(const JointGeometry& joint, const BraceAxis& brace);

[[nodiscard]] Result<FoundJoint> jointFromTubes(const std::vector<FoundTube>& tubes, TubeSource source,
                                                const JointFromTubesSettings& settings = {});

}  // namespace weldcell::geometry
