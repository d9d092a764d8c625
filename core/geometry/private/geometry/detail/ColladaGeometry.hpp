#pragma once
/// @file
/// @brief Private to core/geometry: what WeldCell's COLLADA reader shares between reading a
/// <geometry> (ColladaGeometry.cpp) and walking the scene (ColladaReader.cpp).
///
/// The document is parsed by tinyxml2 (a DOM, no DTD, no entity expansion); everything after is
/// WeldCell's: references resolved through the file's ids, every count checked against what the
/// file holds before anything is allocated from it, every number read whole.

#include <tinyxml2.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/Result.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry::detail {

/// @brief The file being read: its name for errors, the options, its ids, the budgets.
struct ColladaFile {
  std::string name;
  const MeshLoadOptions* options = nullptr;
  /// Every element with an id attribute, sorted by id (the first one of an id repeated): a
  /// sorted list, not a hash table, whose buckets chosen ids could flood.
  std::vector<std::pair<std::string_view, const tinyxml2::XMLElement*>> ids;
  EarClipBudget earClipping{};
  /// Triangles the file's geometries hold, summed (before instancing).
  std::uint64_t geometryTriangles = 0;
  /// The values of each <float_array> read so far: sources and geometries may share one (read
  /// once, not once per reader; positions are fetched from it as triangles use them).
  std::unordered_map<const tinyxml2::XMLElement*, std::shared_ptr<const std::vector<double>>> arrays;

  /// The element with this id, or null.
  [[nodiscard]] const tinyxml2::XMLElement* byId(std::string_view id) const;

  /// "NAME: malformed COLLADA: line L: <tag id="x">: problem".
  [[nodiscard]] Error malformed(const tinyxml2::XMLElement* at, const std::string& problem) const;
  /// The element a reference attribute ("#id") of `at` names, or an error naming the attribute.
  [[nodiscard]] Result<const tinyxml2::XMLElement*> resolve(const tinyxml2::XMLElement* at, const char* attribute,
                                                           const char* expectedTag) const;
};

/// @brief At most `limit` bytes of the file's text for a message, bytes outside printable ASCII
/// as \xNN (an error message stays one valid line whatever the file held).
[[nodiscard]] std::string printable(std::string_view text, std::size_t limit = 24);

/// @brief "line L: <tag id="x">" for an element (id, else name or sid, when it has one).
[[nodiscard]] std::string describe(const tinyxml2::XMLElement* e);

/// @brief The values of an element's text (every text child, split at XML white space), read as
/// decimal numbers; an error names the element and the first word that is not one.
[[nodiscard]] Result<std::vector<double>> readNumbers(const ColladaFile& file, const tinyxml2::XMLElement* e);

/// @brief The values of an element's text as whole numbers in [0, 2^32); an error names the
/// element and the first word that is not one.
[[nodiscard]] Result<std::vector<std::uint32_t>> readIndices(const ColladaFile& file, const tinyxml2::XMLElement* e);

/// @brief An attribute as a whole number in [0, limit], `fallback` when absent; an error when
/// present and not one.
[[nodiscard]] Result<std::uint64_t> wholeAttribute(const ColladaFile& file, const tinyxml2::XMLElement* e, const char* name,
                                                 std::uint64_t fallback, std::uint64_t limit);

/// @brief One <geometry>'s triangles over the positions they use (in the geometry's frame, in
/// the file's unit): the positions no triangle uses are left out, so instancing copies only what
/// it draws.
struct ColladaMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3i> triangles;
};

/// @brief Reads a <geometry>: its <mesh>'s sources, <vertices> and every primitive element
/// (<triangles>, <polylist>, <polygons>, <trifans>, <tristrips>; <lines> and <linestrips> hold
/// no triangle). A geometry of another kind (<convex_mesh>, <spline>, <brep>) holds none.
/// Adds its triangles to file.geometryTriangles and refuses the file past options.maxTriangles.
[[nodiscard]] Result<ColladaMesh> readColladaGeometry(ColladaFile& file, const tinyxml2::XMLElement* geometry);

}  // namespace weldcell::geometry::detail
