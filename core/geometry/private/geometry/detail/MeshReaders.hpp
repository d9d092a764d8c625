#pragma once
/// @file
/// @brief Private to core/geometry: WeldCell's own mesh readers (STL, PLY, OBJ and
/// COLLADA).
///
/// Each reader takes the whole file, is bounded by the load options (triangles, polygon size)
/// and returns the mesh as the file holds it (every vertex, polygons triangulated); loadMesh
/// scales, checks and welds it. Every error starts with the file's name and says where: the
/// line (text formats) or the byte offset (binary ones), and the problem.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/Result.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry::detail {

/// @brief Binary STL (84-byte header, 50 bytes per triangle) or ASCII STL ("solid ..."), told
/// apart by the size the binary header announces, then by the "solid" keyword.
Result<TriangleMesh> readStl(const std::string& file, std::string_view bytes, const MeshLoadOptions& options);

/// @brief PLY, ASCII or binary (either byte order): the vertex element's x, y, z (any scalar
/// type; other properties skipped), the face element's vertex_indices (or vertex_index) lists,
/// polygons triangulated; every other element skipped.
Result<TriangleMesh> readPlyMesh(const std::string& file, std::string_view bytes, const MeshLoadOptions& options);

/// @brief Wavefront OBJ: v, vn, vt, f with every index form (v, v/vt, v/vt/vn, v//vn, negative
/// indices relative to the vertices read so far), polygons triangulated; groups, objects,
/// smoothing groups, materials, lines and points ignored (one note to the diagnostics sink).
Result<TriangleMesh> readObj(const std::string& file, std::string_view bytes, const MeshLoadOptions& options);

/// @brief COLLADA 1.4/1.5 (ColladaReader.cpp, ColladaGeometry.cpp): the visual scene's nodes
/// (matrix, translate, rotate, scale, lookat; instance_node, instance_geometry, a skin's bind
/// shape, a morph's base) placing each <geometry>'s <mesh> (<triangles>, <polylist>,
/// <polygons>, <trifans>, <tristrips>; polygons triangulated) in metres by the file's <unit>;
/// its up axis ignored, as ROS tools do. Every geometry of the file is read, placed or not.
Result<TriangleMesh> readCollada(const std::string& file, std::string_view bytes, const MeshLoadOptions& options);

/// @brief Concave faces with more corners are refused.
inline constexpr std::size_t kMaxConcaveCorners = 1024;

/// @brief The ear clipping's work left for one file: corners tried as ears and corners tested
/// against an ear's triangle. Ear clipping is O(n^2 r) per concave face of n corners, r of them
/// reflex, and a file
/// of many large hostile faces (fuzz_mesh: 195 concave 1024-gons in 1 MB) would otherwise take
/// seconds; 10^8 is ~0.3 s, some thousand concave 100-corner faces.
struct EarClipBudget {
  std::uint64_t steps = 100'000'000;
};

enum class Triangulation { Done, TooManyCorners, OverBudget };

/// @brief Triangles of a polygon given by vertex indices into `vertices`: a triangle as is, a
/// convex polygon as a fan from its first corner (as assimp's triangulation does), a concave one
/// by ear clipping in its Newell plane (a self-intersecting rest, or a degenerate polygon, as a
/// fan: its zero-area triangles stay, as assimp's do). Appends to `out`; nothing appended for a
/// concave polygon of more than kMaxConcaveCorners corners or one that `budget` cannot pay for.
Triangulation triangulatePolygon(const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& polygon,
                                 std::vector<Eigen::Vector3i>& out, EarClipBudget& budget);

/// @brief The error for a polygon triangulatePolygon refused: "<where>: a concave face of ...".
std::string triangulationError(Triangulation why, const std::string& where, std::size_t corners);

}  // namespace weldcell::geometry::detail
