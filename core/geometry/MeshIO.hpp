#pragma once
/// @file
/// @brief Reading meshes (STL, PLY, OBJ and COLLADA by WeldCell's own readers, STEP through
/// OpenCASCADE) and writing STL/PLY.

#include <filesystem>

#include "common/Result.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry {

struct MeshLoadOptions {
  /// Scale applied to the vertices after loading (URDF `<mesh scale>`).
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  /// Merge vertices at exactly the same position (STL stores every triangle's corners apart,
  /// COLLADA may repeat positions), so closed meshes load watertight.
  /// Triangles that collapse to a repeated index are dropped.
  bool weldIdenticalVertices = true;
  /// Refuse files larger than this [bytes].
  std::size_t maxFileBytes = 256u << 20;
  /// Refuse meshes with more triangles than this (at most kMaxMeshTriangles, whatever is set).
  std::size_t maxTriangles = 20'000'000;
};

/// @brief The most triangles any mesh may have: three corners each are indexed by `int`.
inline constexpr std::size_t kMaxMeshTriangles = 700'000'000;

/// @brief Extensions loadMesh accepts (lower case, with the dot).
[[nodiscard]] const std::vector<std::string>& supportedMeshExtensions();

/// @brief Loads every triangle of a mesh file in its own units (metres for our files).
///
/// STL (binary and ASCII), PLY (ASCII, binary in either byte order), OBJ and COLLADA are read by
/// WeldCell's own bounded readers (core/geometry/private/geometry/detail/; COLLADA's XML by
/// tinyxml2, in metres by its <unit>, its up axis ignored as ROS tools do), STEP (.step, .stp) through
/// OpenCASCADE (readStep: tessellated at its default chord tolerance, in metres). Vertices no triangle uses are dropped;
/// with weldIdenticalVertices one vertex per position, in the file's order.
/// Errors name the file and where (line or byte offset): missing, empty, over a limit,
/// unsupported extension, malformed, no triangles, non-finite or absurd vertices.
Result<TriangleMesh> loadMesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});

/// @brief Writes a mesh atomically; format by extension: .stl (binary) or .ply (binary).
Status saveMesh(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace weldcell::geometry
