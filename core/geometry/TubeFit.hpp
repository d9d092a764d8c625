#pragma once
/// @file
/// @brief The tubes of a mesh: their outer cylinders found by RANSAC on surface samples and
/// refined by least squares, for parts imported as meshes (STL, PLY, OBJ, DAE).
///
/// Method: the mesh surface is sampled (area-weighted, seeded: the result is deterministic), each
/// sample with its triangle's normal. A cylinder hypothesis comes from two samples: its axis
/// direction is n1 x n2, its axis where the two normal lines meet in the plane across it, its
/// radius their distances to it. The hypothesis with the most support (samples within
/// `inlierDistance` of it whose normal is radial within `normalTolerance`; normals are used
/// unsigned, so a mesh's winding does not matter) is refined by Levenberg-Marquardt on the
/// point-to-cylinder distance, its inliers taken again, refined again; its inliers are split
/// where they leave a gap along the axis (two coaxial braces of an X joint), each part a tube
/// with its extent along the axis from its inliers; they are removed and the search repeats
/// until no cylinder has `minSupport`. Bores (a smaller cylinder coaxial with a tube and within
/// its extent) are dropped; their radius gives the tube's wall thickness.

#include <cstdint>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry {

struct TubeFitSettings {
  std::size_t samples = 40000;      ///< surface samples, >= 1000
  std::uint64_t seed = 1;           ///< of the sampling and of RANSAC
  double inlierDistance = 0.002;    ///< [m] a sample within this of a cylinder supports it, > 0
  double normalTolerance = 0.349;   ///< [rad] a supporting sample's normal is radial within this (20 deg)
  /// A cylinder needs at least max(minSupport, minSupportFraction * samples) supporting samples.
  std::size_t minSupport = 150;
  double minSupportFraction = 0.004;
  int hypotheses = 2500;            ///< RANSAC hypotheses per cylinder, >= 10
  int maxCylinders = 32;            ///< stop after this many cylinders (outer and bores)
  double minRadius = 0.003;         ///< [m] smaller cylinders are not tubes
  /// [rad] a tube's supporting samples must cover this much of the angle around its axis (in
  /// 10 deg bins): a square section's flats support a cylinder over less (4 x 40 deg).
  double minCoverage = 4.712;  // 270 deg
};

/// @brief Every tube's outer cylinder, widest first (then by support): axisPoint the middle of
/// its extent, axis unit (its largest component positive), radius, halfLength, RMS residual of
/// its supporting samples, support, wallThickness from its bore (0 if none was found).
/// Errors: an empty mesh, settings out of range (named), "no cylinder with enough support"
/// (with the numbers), "no round tube" (candidates covering too little of their axis' angle),
/// cancelled.
[[nodiscard]] Result<std::vector<FoundTube>> fitTubes(const TriangleMesh& mesh, const TubeFitSettings& settings = {},
                                                      const Progress& progress = Progress::none());

}  // namespace weldcell::geometry
