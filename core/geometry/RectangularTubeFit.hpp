#pragma once
/// @file
/// @brief The rectangular hollow sections (RHS, square included) of a mesh: tubes found where
/// slices across a candidate axis cut the mesh in the same rectangle over a length, for parts
/// whose tubes are not round (TubeFit.hpp finds the round ones).
///
/// Method: the candidate axes are the cross products of perpendicular pairs of the mesh's
/// dominant face-normal directions (flat faces: an RHS's four sides give two). Along each axis
/// the mesh is cut by `slices` planes; each cut's segments are chained into closed loops (open
/// chains, where the mesh has a hole, are dropped); a loop whose area fills its bounding
/// rectangle (in the two face directions across the axis) is a rectangle. The same rectangle in
/// consecutive cuts is a run; two runs of one rectangle join across cuts where its centre stays
/// inside the part's material outline (a brace joining the chord there), not across empty space
/// (the two braces of an X joint). A run at least `minLengthRatio` times its wider side long is
/// a tube when it is hollow: a rectangle inside it along at least half its run is its bore (the
/// wall thickness); a solid one (a bar, a plate, a box) is not a tube. Its extent along the axis
/// comes from the mesh vertices on its faces. (A mesh of the outer skin alone, without walls,
/// has no bore: not supported.)

#include <cstddef>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry {

struct RectangularTubeFitSettings {
  int slices = 160;                ///< cuts along each candidate axis, 16..4096
  double minLengthRatio = 0.5;     ///< a tube is at least this times its wider side long, > 0
  double minSide = 0.003;          ///< [m] narrower sections are not tubes
  double fill = 0.97;              ///< a rectangle's loop fills at least this part of its bounding rectangle, (0.5, 1]
  double tolerance = 0.0005;       ///< [m] two cuts' rectangles are the same within this (plus 0.5 % of the side)
  double directionTolerance = 0.035;  ///< [rad] normals within this share a direction (2 deg)
};

/// @brief The share of the mesh's area on its eight largest flat-face directions (normals within
/// `directionTolerance`, unsigned): near 1 for a part of rectangular tubes, small for round ones
/// (a faceted cylinder spreads its area over many directions). JointSeams tries the rectangular
/// sections first when it is above 0.8.
[[nodiscard]] double flatFaceShare(const TriangleMesh& mesh, double directionTolerance = 0.035);

/// @brief Every rectangular tube's outer prism: TubeSection::Rectangular, axisPoint the middle
/// of its extent, axis unit (largest component positive), halfWidth along widthDirection (a
/// face normal), halfHeight across it, radius = hypot of the two, residual the RMS distance of
/// its cut loops' points to the rectangle, support the number of cuts, wallThickness from its
/// bore (always found: solid sections are left out). Widest first. Errors: an empty mesh, settings out of range (named), "no rectangular
/// section" (with what was seen), cancelled.
[[nodiscard]] Result<std::vector<FoundTube>> fitRectangularTubes(const TriangleMesh& mesh,
                                                                 const RectangularTubeFitSettings& settings = {},
                                                                 const Progress& progress = Progress::none());

}  // namespace weldcell::geometry
