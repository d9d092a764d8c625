// assimp 5.2 as an independent reference for the tests and the benchmark: WeldCell's own mesh
// readers (STL, PLY, OBJ, COLLADA) are compared with what assimp reads from the same file.
// Only ever given files known to be good: assimp 5.2 crashes, loops or leaks on damaged ones.
#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <vector>

#include "AssimpMesh.hpp"

namespace weldcell::test {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d M;
  M << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return M;
}

/// Walks the node tree; indices are checked against the scene (assimp validates too, this is
/// the second line of defence). Returns false when the scene is inconsistent.
bool collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent, geometry::TriangleMesh& out, int depth) {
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

/// Only the importers of `extensions` stay registered: assimp otherwise tries every reader it
/// has (dozens, some rarely fuzzed) on a file its own reader refused.
void restrictImporters(Assimp::Importer& importer, const std::set<std::string>& extensions) {
  std::vector<Assimp::BaseImporter*> drop;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    Assimp::BaseImporter* imp = importer.GetImporter(i);
    std::set<std::string> exts;
    imp->GetExtensionList(exts);
    const bool wanted = std::any_of(exts.begin(), exts.end(), [&](const std::string& e) { return extensions.count(e) > 0; });
    if (!wanted) drop.push_back(imp);
  }
  for (auto* imp : drop) {
    importer.UnregisterLoader(imp);  // does not delete: the importer is ours now
    delete imp;
  }
}

}  // namespace

Result<geometry::TriangleMesh> readWithAssimp(const std::string& file, const std::set<std::string>& extensions,
                                              std::size_t maxTriangles) {
  Assimp::Importer importer;
  restrictImporters(importer, extensions);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);  // as ROS tools and loadMesh do
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_SortByPType);
  } catch (const std::exception& e) {
    return Error::parse(file + ": cannot read mesh: " + e.what());
  } catch (...) {
    return Error::parse(file + ": cannot read mesh: the reader failed");
  }
  if (scene == nullptr || scene->mRootNode == nullptr)
    return Error::parse(file + ": cannot read mesh: " + std::string(importer.GetErrorString()));
  if (const auto faces = countFaces(scene, scene->mRootNode, maxTriangles, 0); faces > maxTriangles)
    return Error::invalid(file + ": mesh has more than " + std::to_string(maxTriangles) + " triangles, over the limit");
  geometry::TriangleMesh mesh;
  if (!collect(scene, scene->mRootNode, Eigen::Matrix4d::Identity(), mesh, 0))
    return Error::parse(file + ": inconsistent mesh (bad index or node tree too deep)");
  return mesh;
}

}  // namespace weldcell::test
