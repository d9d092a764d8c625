#include "geometry/MeshIO.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <vector>

#include "common/AtomicFile.hpp"
#include "common/InputFile.hpp"
#include "geometry/StepReader.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

std::string binaryStl(const TriangleMesh& mesh) {
  std::string s(80, '\0');
  const std::string header = "WeldCell binary STL";
  std::memcpy(s.data(), header.data(), header.size());
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  auto put = [&s](const Eigen::Vector3d& v) {
    const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
    s.append(reinterpret_cast<const char*>(f), sizeof f);
  };
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    put(mesh.triangleNormal(i));
    for (int k = 0; k < 3; ++k) put(mesh.vertices[static_cast<std::size_t>(mesh.triangles[i][k])]);
    s.append(2, '\0');
  }
  return s;
}

std::string binaryPly(const TriangleMesh& mesh) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment WeldCell\nelement vertex " << mesh.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string s = h.str();
  for (const auto& v : mesh.vertices) s.append(reinterpret_cast<const char*>(v.data()), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) {
    s.push_back(static_cast<char>(3));
    const int idx[3] = {t[0], t[1], t[2]};
    s.append(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  return s;
}

/// A vertex position's exact bits (-0 read as +0) and its index, for the weld's sort.
struct PositionKey {
  std::uint64_t bits[3];
  std::uint32_t index;
  PositionKey(const Eigen::Vector3d& v, std::size_t i) : index(static_cast<std::uint32_t>(i)) {
    for (int k = 0; k < 3; ++k) {
      const double c = v[k] + 0.0;  // -0.0 + 0.0 == +0.0: the same corner
      std::memcpy(&bits[k], &c, sizeof c);
    }
  }
  [[nodiscard]] bool samePosition(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
  bool operator<(const PositionKey& o) const {
    if (bits[0] != o.bits[0]) return bits[0] < o.bits[0];
    if (bits[1] != o.bits[1]) return bits[1] < o.bits[1];
    if (bits[2] != o.bits[2]) return bits[2] < o.bits[2];
    return index < o.index;
  }
};

/// Keeps the vertices the triangles use, in the file's order; with `merge`, one vertex per
/// position (STL stores every triangle's corners apart), dropping the triangles that collapse to
/// a repeated corner. Positions are matched by sorting, O(n log n) whatever the coordinates (a
/// hash table's buckets can be flooded by coordinates chosen to collide).
void compact(TriangleMesh& mesh, bool merge) {
  const std::size_t n = mesh.vertices.size();
  std::vector<int> remap(n, -1);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) remap[static_cast<std::size_t>(t[k])] = 0;
  std::vector<std::uint32_t> first(merge ? n : 0);  // the first vertex in file order at i's position
  if (merge) {
    std::vector<PositionKey> keys;
    keys.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (remap[i] == 0) keys.emplace_back(mesh.vertices[i], i);
    std::sort(keys.begin(), keys.end());
    for (std::size_t k = 0; k < keys.size(); ++k)
      first[keys[k].index] = k > 0 && keys[k].samePosition(keys[k - 1]) ? first[keys[k - 1].index] : keys[k].index;
  }
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (remap[i] < 0) continue;  // no triangle uses it
    if (merge && first[i] != i) {
      remap[i] = remap[first[i]];  // an earlier vertex at this position, already kept
      continue;
    }
    remap[i] = static_cast<int>(kept.size());
    kept.push_back(mesh.vertices[i]);
  }
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i u(remap[static_cast<std::size_t>(t[0])], remap[static_cast<std::size_t>(t[1])], remap[static_cast<std::size_t>(t[2])]);
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) triangles.push_back(u);
  }
  mesh.vertices = std::move(kept);
  mesh.triangles = std::move(triangles);
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> e{".stl", ".obj", ".ply", ".dae", ".step", ".stp"};
  return e;
}

Result<TriangleMesh> loadMesh(const std::filesystem::path& path, const MeshLoadOptions& requested) {
  MeshLoadOptions options = requested;
  options.maxTriangles = std::min(options.maxTriangles, kMaxMeshTriangles);
  const std::string name = path.string();
  const std::string ext = lowerExtension(path);
  const auto& ok = supportedMeshExtensions();
  if (std::find(ok.begin(), ok.end(), ext) == ok.end())
    return Error::unsupported(name + ": unsupported mesh format '" + ext + "' (use STL, OBJ, PLY, DAE or STEP)");
  if (ext == ".step" || ext == ".stp") {  // the B-rep through OpenCASCADE, tessellated, in metres
    auto part = readStep(path, StepReadOptions{.maxFileBytes = options.maxFileBytes, .maxTriangles = options.maxTriangles});
    if (!part) return part.error();
    for (auto& v : part->mesh.vertices) v = v.cwiseProduct(options.scale);
    return std::move(part->mesh);
  }
  auto bytes = readInputFile(path, "mesh", options.maxFileBytes);
  if (!bytes) return bytes.error();
  Result<TriangleMesh> read = Error::failed(name + ": no reader");
  if (ext == ".stl") {
    read = detail::readStl(name, *bytes, options);
  } else if (ext == ".ply") {
    read = detail::readPlyMesh(name, *bytes, options);
  } else if (ext == ".obj") {
    if (const auto nul = bytes->find('\0'); nul != std::string::npos)
      return Error::parse(name + ": not a text OBJ file (a NUL byte at offset " + std::to_string(nul) + ")");
    read = detail::readObj(name, *bytes, options);
  } else {
    read = detail::readCollada(name, *bytes, options);  // the ROS-Industrial robots' meshes
  }
  if (!read) return read.error();
  TriangleMesh mesh = std::move(*read);
  if (mesh.triangles.empty()) return Error::parse(name + ": mesh has no triangles");
  if (mesh.triangles.size() > options.maxTriangles)
    return Error::invalid(name + ": mesh has " + std::to_string(mesh.triangles.size()) + " triangles, over the limit");
  if (!std::all_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const Eigen::Vector3i& t) {
        return t.minCoeff() >= 0 && static_cast<std::size_t>(t.maxCoeff()) < mesh.vertices.size();
      }))
    return Error::parse(name + ": mesh has bad vertex indices");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    auto& v = mesh.vertices[i];
    v = v.cwiseProduct(options.scale);
    if (!v.allFinite()) return Error::parse(name + ": mesh vertex " + std::to_string(i) + " is not finite (NaN or Inf)");
    if (v.cwiseAbs().maxCoeff() > kAbsurdMagnitude)
      return Error::invalid(name + ": mesh vertex " + std::to_string(i) + " lies " + std::to_string(v.cwiseAbs().maxCoeff()) +
                            " from the origin: absurd magnitude (limit 1e6)");
  }
  compact(mesh, options.weldIdenticalVertices);
  if (mesh.triangles.empty()) return Error::parse(name + ": mesh has only degenerate triangles");
  if (!mesh.isValid()) return Error::parse(name + ": mesh has non-finite vertices or bad indices");
  return mesh;
}

Status saveMesh(const std::filesystem::path& path, const TriangleMesh& mesh) {
  if (mesh.empty()) return Error::invalid(path.string() + ": refusing to write an empty mesh");
  const std::string ext = lowerExtension(path);
  if (ext == ".stl") return writeFileAtomically(path, binaryStl(mesh));
  if (ext == ".ply") return writeFileAtomically(path, binaryPly(mesh));
  return Error::unsupported(path.string() + ": cannot write mesh format '" + ext + "' (use .stl or .ply)");
}

}  // namespace weldcell::geometry
