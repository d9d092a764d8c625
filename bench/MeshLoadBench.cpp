// Loading a large mesh (1.75M triangles) through WeldCell's own readers and, in the same run,
// through assimp 5.2 as loadMesh did before (assimp's JoinIdenticalVertices, then one vertex per
// position): binary STL, binary PLY, OBJ and COLLADA text of the same tubular joint.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "geometry/MeshIO.hpp"
#include "geometry/TubularJoint.hpp"
#include "AssimpMesh.hpp"

namespace {

using namespace weldcell::geometry;

/// The K joint's mesh at 1.75M triangles (512 x 40 segments), written once per format into a temporary folder.
const std::filesystem::path& largeMesh(const std::string& ext) {
  struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() / ("weldcell-meshload-bench-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  const std::filesystem::path& dir = folder.path;
  static std::map<std::string, std::filesystem::path> files;
  auto& p = files[ext];
  if (!p.empty()) return p;
  static const TriangleMesh mesh = *makeTubularJointMesh(TubularJointParameters::defaults(TubularJointType::K), {512, 40});
  p = dir / ("joint" + ext);
  if (ext == ".obj") {
    std::ofstream out(p);
    out.precision(9);
    for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  } else if (ext == ".dae") {  // as a CAD exporter writes it: one <triangles> over one position source
    std::ofstream out(p);
    out.precision(9);
    out << "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\"><asset><unit meter=\"1\"/></asset><library_geometries>"
           "<geometry id=\"g\"><mesh><source id=\"s\"><float_array id=\"a\" count=\"" << 3 * mesh.vertices.size() << "\">";
    for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    out << "</float_array><technique_common><accessor source=\"#a\" count=\"" << mesh.vertices.size()
        << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" "
           "type=\"float\"/></accessor></technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" "
           "source=\"#s\"/></vertices><triangles count=\"" << mesh.triangles.size()
        << "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>";
    for (const auto& t : mesh.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    out << "</p></triangles></mesh></geometry></library_geometries><library_visual_scenes><visual_scene id=\"vs\">"
           "<node><instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>"
           "<scene><instance_visual_scene url=\"#vs\"/></scene></COLLADA>\n";
  } else {
    (void)saveMesh(p, mesh);
  }
  return p;
}

/// What loadMesh did after assimp: one vertex per position (an ordered map of the coordinates).
void weldAsBefore(TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto [it, inserted] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(v);
    remap[i] = it->second;
  }
  for (auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) t[k] = remap[static_cast<std::size_t>(t[k])];
  mesh.vertices = std::move(kept);
}

const char* kExt[] = {".stl", ".ply", ".obj", ".dae"};

void BM_LoadOwn(benchmark::State& state) {
  const auto& path = largeMesh(kExt[state.range(0)]);
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto m = loadMesh(path);
    if (!m) state.SkipWithError(m.error().message.c_str());
    triangles = m ? m->triangleCount() : 0;
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetLabel(kExt[state.range(0)]);
}
BENCHMARK(BM_LoadOwn)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LoadAssimp(benchmark::State& state) {
  const std::string ext = kExt[state.range(0)];
  const auto& path = largeMesh(ext);
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto m = weldcell::test::readWithAssimp(path.string(), {ext.substr(1)});
    if (!m) {
      state.SkipWithError(m.error().message.c_str());
      break;
    }
    weldAsBefore(*m);
    triangles = m->triangleCount();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetLabel(ext);
}
BENCHMARK(BM_LoadAssimp)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
