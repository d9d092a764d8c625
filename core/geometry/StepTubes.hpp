#pragma once
/// @file
/// @brief From cylindrical faces to tubes, from tubes to a tubular joint (one chord, any number of
/// braces ending on it: T, Y, K, KT, X), and a found brace as a BraceAxis (the frame of Seam.hpp).
///
/// Plain geometry on FoundTube values, no OpenCASCADE: readStep (StepReader.hpp) feeds it the
/// cylindrical faces of a B-rep. Its findJoint accepts what CAD assemblies hold: braces butted on
/// the chord or reaching into it (separate solids, not fused). The mesh fit's JointFromTubes refuses
/// a tube reaching into the chord (a through-tube); the two classifiers are to become one.
///
/// Tubes: faces are grouped by axis line (parallel within angleTolerance, within
/// coaxialTolerance of each other's line), then by radius (within radiusTolerance) and extent
/// (overlapping or touching extents along the axis: two braces of an X joint on one line are two
/// tubes). Bores are left out: concave faces (their material outside), and on one axis line a
/// smaller radius whose extent lies within a larger one's.
///
/// Joint: the chord is the widest tube (the longest of equal radii). A brace is a narrower tube
/// at least minBraceAngle off the chord axis whose axis passes within R - r of the chord's (it
/// crosses, or nearly crosses, it), whose near end is on the chord's surface (between the
/// chord axis and the highest point of its seam: butted on the chord or reaching into it), whose
/// far end stands out of the chord, and whose footprint lies within the chord's length. Other
/// tubes are left out (a note says why). Two braces whose footprints on the chord overlap make
/// an error naming both.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {

/// @brief One cylindrical face of a B-rep, in the part frame [m].
struct CylinderFace {
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();  ///< on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();      ///< unit
  double radius = 0.0;
  double from = 0.0;  ///< the face's extent along `axis`, measured from axisPoint: [from, to]
  double to = 0.0;
  bool concave = false;  ///< the material is outside the cylinder (a bore)
  std::size_t part = 0;  ///< index of the solid, shell or face group it belongs to
};

struct TubeFindOptions {
  double coaxialTolerance = 1e-5;  ///< [m] distance between axis lines of one tube
  double angleTolerance = 1e-5;    ///< [rad] between axis directions of one tube
  double radiusTolerance = 1e-6;   ///< [m] between radii of one tube
  double surfaceTolerance = 1e-4;  ///< [m] a brace end "on" the chord surface, footprint ends
  double minBraceAngle = 0.0872664625997165;  ///< [rad] 5 deg: a tube closer to the chord axis is no brace
};

/// @brief The tubes of a set of cylindrical faces, in a stable order (by axis, then position);
/// each with residual 0 and support = its number of faces. Notes say what was left out.
[[nodiscard]] std::vector<FoundTube> groupCylinderFaces(const std::vector<CylinderFace>& faces,
                                                        const TubeFindOptions& options,
                                                        std::vector<std::string>* notes = nullptr);

/// @brief The joint of a set of tubes (see the file comment); braces ordered along the chord axis,
/// then around it. Errors: no tube; no brace on the chord; two braces overlapping (named).
[[nodiscard]] Result<FoundJoint> findJoint(const std::vector<FoundTube>& tubes, TubeSource source,
                                           const TubeFindOptions& options = {},
                                           std::vector<std::string>* notes = nullptr);

/// @brief Brace `brace` of a found joint in the frame of Seam.hpp: origin = the point of its axis
/// nearest the chord axis (on it when they cross), d its axis away from the chord, e1 towards
/// the heel (the chord-axis direction it leans to, +chord axis for a brace at 90 deg), e2 = d x e1,
/// length from origin to its far end, angle to the chord axis; innerRadius 0 (not found).
/// Then geometry::seamPoint(axis, r, R, t) is the analytic seam point at t for a chord along x
/// through the origin. Errors: index out of range, a brace parallel to the chord.
[[nodiscard]] Result<BraceAxis> braceAxis(const FoundJoint& joint, std::size_t brace);

/// @brief The point where the line of brace cylinder `axis` (radius `radius`) at angle t around
/// it meets the chord cylinder on the brace's side: the larger root a of |Q(a, t) - chord axis|
/// = R. For any chord axis (not only x). Empty when the line misses the chord cylinder.
[[nodiscard]] std::optional<Eigen::Vector3d> analyticSeamPoint(const FoundTube& chord, const BraceAxis& axis,
                                                               double radius, double t);

}  // namespace weldcell::geometry
