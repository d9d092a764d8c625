#pragma once
/// @file
/// @brief Points on a mesh's surface, area-weighted, with the normals of their triangles: the
/// input of the cylinder fit (TubeFit.hpp). Deterministic for a seed (own 64-bit generator, no
/// std distribution whose output differs between standard libraries).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry {

struct SurfaceSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] on a triangle
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit, the triangle's (its winding's side)
};

/// @brief `count` samples, each on a triangle drawn with probability proportional to its area,
/// uniform on it. Degenerate triangles are never drawn; an empty mesh gives none.
[[nodiscard]] std::vector<SurfaceSample> sampleSurface(const TriangleMesh& mesh, std::size_t count,
                                                       std::uint64_t seed = 1);

}  // namespace weldcell::geometry
