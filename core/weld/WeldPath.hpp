#pragma once
/// @file
/// @brief A weld section's path: the seam sampled along its arc length and, at each station,
/// the torch's TCP pose of one pass by the procedure's rules, before the free rotation about
/// the torch axis is chosen (that is the rotation map's and optimiser's work).
///
/// TCP frame at a station (part frame), as geometry::approachPose does for the goals:
/// - torch z = -normalise(n_chord + n_brace) (the bisector of Psi, pointing into the groove),
///   x = the seam tangent (travel direction), y = z x x — the seam frame;
/// - the pass's lateral offset moves the seam point along y, its normal offset along -z;
/// - work angle (procedure offset + pass offset) about x, then the travel angle about y
///   (positive leans z towards +x: push), in that order in the TCP frame;
/// - TCP = offset seam point - standoff * z.
/// The rotation about the torch axis is 0 here: T_part_tcp(phi) = T_part_tcp * Rz(phi).

#include <string>
#include <vector>

#include "common/Result.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Pose.hpp"
#include "geometry/SeamGeometry.hpp"
#include "geometry/TubularJoint.hpp"
#include "geometry/WeldSection.hpp"
#include "weld/WeldProcedure.hpp"

namespace weldcell::weld {

struct WeldPathPoint {
  geometry::SeamStation station;                     ///< the seam there (arc length, Psi, zone)
  geometry::Pose T_part_tcp = geometry::Pose::Identity();  ///< TCP at rotation 0, part frame
};

struct WeldPath {
  std::string section;  ///< the weld section's name, e.g. "b0_crown_heel"
  int brace = 0;
  int pass = 0;         ///< index into procedure.passes
  std::vector<WeldPathPoint> points;  ///< >= 2, procedure.pathSpacing apart along the seam
  [[nodiscard]] double length() const { return points.empty() ? 0.0 : points.back().station.arcLength; }
};

/// @brief The TCP pose at a seam station for one pass (see the file comment).
[[nodiscard]] geometry::Pose torchPose(const geometry::SeamStation& station, const WeldProcedure& procedure,
                                       const WeldPass& pass);

/// @brief The path of pass `pass` along section `section` of the joint, named `name`.
/// Errors name the section and the field: an invalid procedure (validate), a pass index out of
/// range, a pass offset outside the groove (|lateral| or normal offset beyond the brace wall
/// thickness, or a negative normal offset), a stand-off that puts the TCP inside the chord or
/// the brace (closer than 1 mm to either outside surface).
[[nodiscard]] Result<WeldPath> makeWeldPath(const geometry::TubularJointParameters& joint,
                                            const geometry::WeldSection& section, const std::string& name,
                                            const WeldProcedure& procedure, int pass = 0);

/// @brief The same for any joint (parametric or found), poses in the part frame. Where a
/// brace's wall thickness is unknown (a found tube without a bore) the pass offsets must be 0.
[[nodiscard]] Result<WeldPath> makeWeldPath(const geometry::JointGeometry& joint, const geometry::WeldSection& section,
                                            const std::string& name, const WeldProcedure& procedure, int pass = 0);

}  // namespace weldcell::weld
