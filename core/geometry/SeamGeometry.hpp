#pragma once
/// @file
/// @brief The seam as a welder sees it: the local dihedral angle Psi between the two outside
/// surfaces at each seam point, its AWS D1.1 tubular zone, and the seam sampled along its arc
/// length (the weld path's stations).
///
/// Psi (AWS D1.1, tubular connections): the angle between the tangent planes of the chord's and
/// the brace's outside surfaces at a seam point, measured through the outside, in the plane
/// normal to the seam. With outward unit normals: cos Psi = -n_chord . n_brace, i.e. Psi is
/// 180 deg minus the angle between the normals. T/Y heel: Psi = theta (the brace angle), toe:
/// 180 deg - theta; at the saddle of a T, Psi -> 90 deg as beta = r/R -> 0.

#include <string_view>
#include <vector>

#include "common/Result.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Seam.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {

/// @brief The four local areas of a T-, Y- or K-connection's groove weld (AWS D1.1 Details A-D).
enum class AwsZone { Toe, Side, Transition, Heel };
[[nodiscard]] std::string_view toString(AwsZone zone);  ///< "toe", "side", "transition", "heel"

/// @brief The Psi range of a zone [rad], lower <= Psi <= upper. The ranges overlap.
struct PsiRange {
  double lower = 0.0;
  double upper = 0.0;
};
/// @brief The zone's Psi range (see SeamGeometry.cpp for the source of the bounds).
[[nodiscard]] PsiRange psiRange(AwsZone zone);

/// @brief Psi [rad] at a seam point: acos(-n_chord . n_brace), in [0, pi].
[[nodiscard]] double localDihedralAngle(const SeamPoint& p);

/// @brief The zone of a seam point from Psi and its place on the seam. Where Psi lies in one
/// zone's range that zone; where two ranges overlap, the zone nearer the crown the point is
/// nearer to: on the toe half of the seam (cos t < 0) the larger-Psi zone, on the heel half the
/// smaller-Psi one. Psi outside every range (below 15 deg or above 180 deg) takes the nearest zone.
[[nodiscard]] AwsZone awsZone(double psi, double t);

/// @brief A seam station: the seam point, its arc length from the section start, Psi and zone.
struct SeamStation {
  SeamPoint point;
  double arcLength = 0.0;  ///< [m] from the first station along the seam
  double psi = 0.0;        ///< [rad] local dihedral angle
  AwsZone zone = AwsZone::Side;
};

/// @brief The seam of `brace` from tStart to tEnd (tEnd > tStart) in stations `spacing` apart
/// along the arc length, the first at tStart and the last at tEnd (the last interval may be
/// shorter; at least two stations). Arc length integrated numerically to < 1e-6 relative error.
/// Errors: invalid joint parameters, a brace out of range, tEnd <= tStart, spacing not in (0, 1 m].
[[nodiscard]] Result<std::vector<SeamStation>> sampleSeamByArcLength(const TubularJointParameters& params, int brace,
                                                                     double tStart, double tEnd, double spacing);

/// @brief The same for any joint (parametric or found): the stations' points in the part frame.
[[nodiscard]] Result<std::vector<SeamStation>> sampleSeamByArcLength(const JointGeometry& joint, int brace,
                                                                     double tStart, double tEnd, double spacing);

}  // namespace weldcell::geometry
