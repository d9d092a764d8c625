#pragma once
/// @file
/// @brief The seam of a found brace computed exactly by OpenCASCADE: BRepAlgoAPI_Section of the
/// brace's outer cylinder with the chord's outer cylinder, sampled at the angles around the brace
/// of Seam.hpp (t = 2 pi k / count, t = 0 at the crown heel), with the normals of both cylinders.
///
/// The faces intersected are the found cylinders themselves (the exact axes and radii of the
/// file's faces): the chord's over its length, the brace's from the point of its axis nearest the
/// chord axis to its far end. So the section is the whole closed saddle curve whether the file's
/// solids were fused (the brace trimmed at the seam), butted or overlapping (an assembly), and
/// the same function serves tubes fitted to a mesh.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/Seam.hpp"

namespace weldcell::geometry {

/// @brief `count` seam points of brace `brace`, t = 2 pi k / count around the brace (BraceAxis of
/// StepTubes.hpp): position on the section curve, chordNormal outward from the chord axis,
/// braceNormal outward from the brace axis, tangent along both surfaces towards increasing t.
///
/// Errors: brace index out of range, count < 3 or > 100000, a brace parallel to the chord, the
/// section failed or is not one closed curve around the brace (the brace misses the chord).
[[nodiscard]] Result<std::vector<SeamPoint>> stepSeam(const FoundJoint& joint, std::size_t brace, int count);

/// @brief The positions of stepSeam, in the same order.
[[nodiscard]] Result<std::vector<Eigen::Vector3d>> stepSeamPoints(const FoundJoint& joint, std::size_t brace,
                                                                  int count);

}  // namespace weldcell::geometry
