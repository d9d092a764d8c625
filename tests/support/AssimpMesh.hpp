#pragma once
/// @file
/// @brief assimp 5.2 as the tests' and the benchmark's independent reference reader of meshes
/// (WeldCell itself reads every mesh format with its own readers). Good files only.

#include <cstddef>
#include <set>
#include <string>

#include "common/Result.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::test {

/// @brief Every triangle of a mesh file as assimp 5.2 reads it, with only the importers of
/// `extensions` registered ("stl", "ply", "obj", "dae"): node transforms and the COLLADA unit
/// applied, the COLLADA up axis ignored (as loadMesh does), identical vertices joined.
Result<geometry::TriangleMesh> readWithAssimp(const std::string& file, const std::set<std::string>& extensions,
                                              std::size_t maxTriangles = 20'000'000);

}  // namespace weldcell::test
