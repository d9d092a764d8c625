#include "geometry/MeshIO.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "common/AtomicFile.hpp"
#include "common/InputFile.hpp"
#include "geometry/detail/MeshContentChecks.hpp"

namespace weldcell::geometry {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d M;
  M << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return M;
}

/// Walks the node tree; indices are checked against the scene (assimp validates too, this is
/// the second line of defence). Returns false when the scene is inconsistent.
bool collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent, TriangleMesh& out, int depth) {
  if (node == nullptr || depth > 256) return false;
  const Eigen::Matrix4d T = parent * toEigen(node->mTransformation);
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    if (node->mMeshes[i] >= scene->mNumMeshes) return false;
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const Eigen::Vector4d p = T * Eigen::Vector4d(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z, 1.0);
      out.vertices.emplace_back(p.head<3>());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines after triangulation
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= m->mNumVertices) return false;
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    if (!collect(scene, node->mChildren[c], T, out, depth + 1)) return false;
  return true;
}

/// Triangles (after instancing) the node tree would produce; stops counting above `limit`.
std::uint64_t countFaces(const aiScene* scene, const aiNode* node, std::uint64_t limit, int depth) {
  if (node == nullptr || depth > 256) return 0;
  std::uint64_t n = 0;
  for (unsigned i = 0; i < node->mNumMeshes && n <= limit; ++i)
    if (node->mMeshes[i] < scene->mNumMeshes) n += scene->mMeshes[node->mMeshes[i]]->mNumFaces;
  for (unsigned c = 0; c < node->mNumChildren && n <= limit; ++c) n += countFaces(scene, node->mChildren[c], limit, depth + 1);
  return n;
}

/// Only the importers of the formats we accept stay registered: assimp otherwise tries every
/// reader it has (dozens, some rarely fuzzed) on a file its own reader refused.
void restrictImporters(Assimp::Importer& importer) {
  std::vector<Assimp::BaseImporter*> drop;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    Assimp::BaseImporter* imp = importer.GetImporter(i);
    std::set<std::string> exts;
    imp->GetExtensionList(exts);
    const bool ours = std::any_of(exts.begin(), exts.end(), [](const std::string& e) {
      return e == "stl" || e == "obj" || e == "ply" || e == "dae";
    });
    if (!ours) drop.push_back(imp);
  }
  for (auto* imp : drop) {
    importer.UnregisterLoader(imp);  // does not delete: the importer is ours now
    delete imp;
  }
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

void weld(TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto [it, inserted] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(v);
    remap[i] = it->second;
  }
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i u(remap[static_cast<std::size_t>(t[0])], remap[static_cast<std::size_t>(t[1])],
                            remap[static_cast<std::size_t>(t[2])]);
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) triangles.push_back(u);
  }
  mesh.vertices = std::move(kept);
  mesh.triangles = std::move(triangles);
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> e{".stl", ".obj", ".ply", ".dae"};
  return e;
}

Result<TriangleMesh> loadMesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string name = path.string();
  const std::string ext = lowerExtension(path);
  const auto& ok = supportedMeshExtensions();
  if (std::find(ok.begin(), ok.end(), ext) == ok.end())
    return Error::unsupported(name + ": unsupported mesh format '" + ext + "' (use STL, OBJ, PLY or DAE)");
  auto bytes = checkInputFile(path, "mesh", options.maxFileBytes);
  if (!bytes) return bytes.error();
  if (auto st = detail::checkMeshContent(path, ext, *bytes, options); !st) return st.error();

  Assimp::Importer importer;
  restrictImporters(importer);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, options.ignoreColladaUpAxis);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(name, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                        aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  } catch (const std::exception& e) {
    return Error::parse(name + ": cannot read mesh: " + e.what());
  } catch (...) {
    return Error::parse(name + ": cannot read mesh: the reader failed");
  }
  if (scene == nullptr || scene->mRootNode == nullptr)
    return Error::parse(name + ": cannot read mesh: " + std::string(importer.GetErrorString()));
  if (const auto faces = countFaces(scene, scene->mRootNode, options.maxTriangles, 0); faces > options.maxTriangles)
    return Error::invalid(name + ": mesh has more than " + std::to_string(options.maxTriangles) + " triangles, over the limit");

  TriangleMesh mesh;
  if (!collect(scene, scene->mRootNode, Eigen::Matrix4d::Identity(), mesh, 0))
    return Error::parse(name + ": inconsistent mesh (bad index or node tree too deep)");
  if (mesh.triangles.empty()) return Error::parse(name + ": mesh has no triangles");
  if (mesh.triangles.size() > options.maxTriangles)
    return Error::invalid(name + ": mesh has " + std::to_string(mesh.triangles.size()) + " triangles, over the limit");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    auto& v = mesh.vertices[i];
    v = v.cwiseProduct(options.scale);
    if (!v.allFinite()) return Error::parse(name + ": mesh vertex " + std::to_string(i) + " is not finite (NaN or Inf)");
    if (v.cwiseAbs().maxCoeff() > kAbsurdMagnitude)
      return Error::invalid(name + ": mesh vertex " + std::to_string(i) + " lies " + std::to_string(v.cwiseAbs().maxCoeff()) +
                            " from the origin: absurd magnitude (limit 1e6)");
  }
  if (!mesh.isValid()) return Error::parse(name + ": mesh has non-finite vertices or bad indices");
  if (options.weldIdenticalVertices) weld(mesh);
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
