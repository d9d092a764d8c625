#pragma once
/// @file
/// @brief Weld sections of a tubular joint's seams and the torch's approach pose at each.
///
/// Each brace's seam (t in [0, 2 pi), see Seam.hpp) is cut into `sectionsPerBrace` equal
/// sections centred on t_c = 2 pi i / n, named as welders name the places they cover: with the
/// default four, "crown heel" (centred on t = 0), "saddle +y", "crown toe", "saddle -y" (the
/// saddle's side in the part frame); with more, the flanks in between ("heel flank +y", ...).
/// A section covers [tStart, tEnd] with tEnd > tStart; tStart may be negative (the seam is
/// periodic in t), e.g. the default crown heel covers [-pi/4, pi/4]. A rectangular brace's
/// sections (n >= 4) are its four faces, each cut into equal parts, the heel face centred on
/// t = 0: no section holds a corner (its start and end points take their own face's normals).
///
/// Approach pose (TCP frame in the part frame) at a section's start point p:
/// - bisector b = normalise(n_chord + n_brace), the two outward surface normals at p;
/// - torch z = -b (the approach direction, from the TCP towards the seam), torch x = the seam
///   tangent (the travel direction, increasing t; it is perpendicular to both normals),
///   y = z x x;
/// - optional work angle (rotation about the travel axis x; positive turns the torch axis z
///   towards the brace wall, i.e. the torch body towards the chord) and travel angle (rotation
///   about y; positive leans z towards +x, the torch pointing ahead: a push angle), applied in
///   that order in the TCP frame;
/// - the TCP is `standoff` from p back along the (tilted) torch axis: TCP = p - standoff z.

#include <string>
#include <vector>

#include "common/Result.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Pose.hpp"
#include "geometry/Seam.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {

struct WeldSectionSettings {
  int sectionsPerBrace = 4;  ///< >= 1
  double standoff = 0.015;   ///< [m] TCP to seam point along the torch axis (contact-tip stand-off class), >= 0
  double workAngle = 0.0;    ///< [rad] about the travel axis, z towards the brace wall when positive, |.| < pi/2
  double travelAngle = 0.0;  ///< [rad] about the torch y axis (push when positive), |.| < pi/2
};

struct WeldSection {
  std::string name;                         ///< "crown heel", "saddle +y", ...; unique within a brace
  int brace = 0;                            ///< index into the joint's braces (JointGeometry::braces)
  double tStart = 0;                        ///< [rad] seam parameter at the start
  double tEnd = 0;                          ///< [rad] > tStart
  SeamPoint start;                          ///< the seam at tStart
  SeamPoint end;                            ///< the seam at tEnd
  Pose T_part_approach = Pose::Identity();  ///< torch TCP at the start, in the part frame
};

/// @brief The approach pose at a seam point (see the file comment).
[[nodiscard]] Pose approachPose(const SeamPoint& p, const WeldSectionSettings& settings = {});

/// @brief Every brace's sections, brace by brace, in order of t.
/// Errors: invalid joint parameters; settings out of range (named).
[[nodiscard]] Result<std::vector<WeldSection>> makeWeldSections(const TubularJointParameters& params,
                                                                const WeldSectionSettings& settings = {});

/// @brief The same for any joint (parametric or found); seam points and approach poses in the
/// part frame, the names' "+y"/"-y" the side in the chord frame.
[[nodiscard]] Result<std::vector<WeldSection>> makeWeldSections(const JointGeometry& joint,
                                                                const WeldSectionSettings& settings = {});

}  // namespace weldcell::geometry
