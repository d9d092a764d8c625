// WeldCell's PLY mesh reader: the strict header (common/PlyHeader), then the body value by
// value (common/PlyValueReader), ASCII or binary in either byte order.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "common/PlyHeader.hpp"
#include "common/PlyValueReader.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry::detail {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// What a property of an item is to the mesh.
enum class Role { Skip, X, Y, Z, Indices };

struct Field {
  PlyValueType type;
  PlyValueType countType;
  bool list;
  Role role;
};

}  // namespace

Result<TriangleMesh> readPlyMesh(const std::string& file, std::string_view bytes, const MeshLoadOptions& options) {
  auto header = parsePlyHeader(bytes.substr(0, 64u << 10), bytes.size(), 3ull * options.maxTriangles, file);
  if (!header) return header.error();
  const PlyHeader& ply = *header;
  const PlyElement* vertex = ply.element("vertex");
  const PlyElement* face = ply.element("face");
  if (face == nullptr || face->count == 0)
    return Error::parse(file + ": PLY has no faces (a point cloud? load it as a cloud, not as a mesh)");
  if (face->count > options.maxTriangles)
    return Error::invalid(file + ": PLY announces " + std::to_string(face->count) + " faces, more than the limit of " +
                          std::to_string(options.maxTriangles));
  if (vertex == nullptr) return Error::parse(file + ": PLY has faces but no 'vertex' element");
  for (const char* axis : {"x", "y", "z"})
    if (!vertex->hasProperty(axis)) return Error::parse(file + ": PLY vertices have no property '" + axis + "' (a mesh needs x, y and z)");
  const PlyProperty* indices = nullptr;
  for (const PlyProperty& p : face->properties)
    if (p.isList() && (p.name == "vertex_indices" || p.name == "vertex_index") && indices == nullptr) indices = &p;
  if (indices == nullptr) return Error::parse(file + ": PLY faces have no 'vertex_indices' list");

  const std::uint64_t bodyOffset = ply.headerBytes;
  PlyValueReader in(ply.format, bytes.substr(ply.headerBytes));
  const auto vertexCount = static_cast<double>(vertex->count);
  TriangleMesh mesh;
  // no more than the body can hold (every value takes a byte at least: ASCII ones two), whatever
  // the header announces
  const std::uint64_t body = bytes.size() - ply.headerBytes;
  const auto atMost = [&](std::uint64_t count, std::uint64_t valuesEach) {
    return static_cast<std::size_t>(std::min<std::uint64_t>(count, body / valuesEach));
  };
  const std::size_t faces = atMost(face->count, 4);
  mesh.vertices.reserve(atMost(vertex->count, 3));
  mesh.triangles.reserve(faces);
  std::vector<int> polygon;
  std::vector<std::uint32_t> sizes;  // corners of each face, in order
  std::vector<int> corners;          // every face's vertex indices, one after the other
  sizes.reserve(faces);
  corners.reserve(3 * faces);
  std::uint64_t triangles = 0;
  const bool ascii = ply.format == PlyHeader::Format::Ascii;
  auto ended = [&](const PlyElement& e, std::uint64_t item) {
    if (ascii && !in.peekToken().empty())
      return Error::parse(file + ": malformed ASCII PLY: " + e.name + " " + std::to_string(item) + " holds '" +
                          std::string(in.peekToken()) + "', which is not a number (offset " + std::to_string(bodyOffset + in.offset()) + ")");
    return Error::parse(file + ": truncated PLY: the body ends in " + e.name + " " + std::to_string(item) + " of " +
                        std::to_string(e.count) + " (offset " + std::to_string(bodyOffset + in.offset()) + ")");
  };
  for (const PlyElement& e : ply.elements) {
    const bool isVertex = &e == vertex, isFace = &e == face;
    std::vector<Field> fields;
    for (const PlyProperty& p : e.properties) {
      Role role = Role::Skip;
      if (isVertex && !p.isList()) role = p.name == "x" ? Role::X : p.name == "y" ? Role::Y : p.name == "z" ? Role::Z : Role::Skip;
      if (isFace && &p == indices) role = Role::Indices;
      if (isVertex && p.isList() && (p.name == "x" || p.name == "y" || p.name == "z"))
        return Error::parse(file + ": PLY vertex property '" + p.name + "' is a list, not a coordinate");
      fields.push_back({PlyValueType(p.type), PlyValueType(p.isList() ? p.countType : p.type), p.isList(), role});
    }
    for (std::uint64_t item = 0; item < e.count; ++item) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      for (const Field& f : fields) {
        std::uint64_t n = 1;
        if (f.list) {
          const auto c = in.next(f.countType);
          if (!c) return ended(e, item);
          if (*c < 0 || *c != std::floor(*c) || *c > 1e6)
            return Error::parse(file + ": malformed PLY: " + e.name + " " + std::to_string(item) + " has a list count of " + number(*c) +
                                " (offset " + std::to_string(bodyOffset + in.offset()) + ")");
          n = static_cast<std::uint64_t>(*c);
          if (f.role == Role::Indices) {
            if (n < 3)
              return Error::parse(file + ": malformed PLY mesh: face " + std::to_string(item) + " has " + std::to_string(n) +
                                  " vertex indices (a face needs at least 3)");
            polygon.clear();
          }
        }
        for (std::uint64_t k = 0; k < n; ++k) {
          const auto value = in.next(f.type);
          if (!value) return ended(e, item);
          switch (f.role) {
            case Role::X: v.x() = *value; break;
            case Role::Y: v.y() = *value; break;
            case Role::Z: v.z() = *value; break;
            case Role::Indices:
              if (!(*value >= 0 && *value < vertexCount && *value == std::floor(*value)))
                return Error::parse(file + ": malformed PLY mesh: face " + std::to_string(item) + " names vertex " + number(*value) +
                                    ", the file has " + std::to_string(vertex->count));
              polygon.push_back(static_cast<int>(*value));
              break;
            case Role::Skip: break;
          }
        }
        if (f.role == Role::Indices) {
          triangles += polygon.size() - 2;
          if (triangles > options.maxTriangles)
            return Error::invalid(file + ": PLY faces make more than " + std::to_string(options.maxTriangles) +
                                  " triangles, over the limit");
          sizes.push_back(static_cast<std::uint32_t>(polygon.size()));
          corners.insert(corners.end(), polygon.begin(), polygon.end());
        }
      }
      if (isVertex) {
        if (!v.allFinite())
          return Error::parse(file + ": PLY vertex " + std::to_string(item) + " is not finite (NaN or Inf) (before offset " +
                              std::to_string(bodyOffset + in.offset()) + ")");
        mesh.vertices.push_back(v);
      }
    }
  }
  // triangulated once every vertex is read (the vertex element may follow the faces)
  EarClipBudget budget;
  std::size_t at = 0;
  for (std::size_t f = 0; f < sizes.size(); ++f) {
    const std::uint32_t n = sizes[f];
    if (n == 3) {
      mesh.triangles.emplace_back(corners[at], corners[at + 1], corners[at + 2]);
    } else {
      polygon.assign(corners.begin() + static_cast<std::ptrdiff_t>(at), corners.begin() + static_cast<std::ptrdiff_t>(at + n));
      if (const auto t = triangulatePolygon(mesh.vertices, polygon, mesh.triangles, budget); t != Triangulation::Done)
        return Error::invalid(triangulationError(t, file + ": PLY face " + std::to_string(f), n));
    }
    at += n;
  }
  return mesh;
}

}  // namespace weldcell::geometry::detail
