// WeldCell's own STL, PLY, OBJ and COLLADA readers: every format and index form, and every real
// mesh of resources/ and ../shared/data read to the same triangles as assimp 5.2 reads them (the
// independent reference, tests/support/AssimpMesh: loadMesh no longer uses it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "TestData.hpp"
#include "common/Diagnostics.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/TubularJoint.hpp"
#include "AssimpMesh.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry {
namespace mesh_readers_test {

TriangleMesh referenceJoint() {
  auto mesh = makeTubularJointMesh(TubularJointParameters::defaults(TubularJointType::K), {24, 2});
  EXPECT_TRUE(mesh.ok());
  return mesh.ok() ? *mesh : TriangleMesh{};
}

void writeBytes(const std::filesystem::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

/// The triangles as their corners' positions (what a renderer and the collision world see).
std::vector<std::array<Eigen::Vector3d, 3>> corners(const TriangleMesh& m) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  for (const auto& t : m.triangles)
    out.push_back({m.vertices[static_cast<std::size_t>(t[0])], m.vertices[static_cast<std::size_t>(t[1])],
                   m.vertices[static_cast<std::size_t>(t[2])]});
  return out;
}

/// assimp's mesh as loadMesh made it before: triangles whose corners coincide dropped.
std::vector<std::array<Eigen::Vector3d, 3>> assimpCorners(const std::filesystem::path& path) {
  std::string ext = path.extension().string().substr(1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto mesh = test::readWithAssimp(path.string(), {ext});
  EXPECT_TRUE(mesh.ok()) << (mesh.ok() ? "" : mesh.error().message);
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  if (!mesh.ok()) return out;
  for (const auto& c : corners(*mesh))
    if (c[0] != c[1] && c[1] != c[2] && c[0] != c[2]) out.push_back(c);
  return out;
}

/// Same triangles, corner by corner, within `tol` [m].
void expectSameTriangles(const std::vector<std::array<Eigen::Vector3d, 3>>& a, const std::vector<std::array<Eigen::Vector3d, 3>>& b,
                         double tol, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_LT((a[i][static_cast<std::size_t>(k)] - b[i][static_cast<std::size_t>(k)]).norm(), tol) << what << " triangle " << i << " corner " << k;
}

std::string asciiStl(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(9);
  s << "solid joint\n";
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Eigen::Vector3d n = m.triangleNormal(i);
    s << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices[static_cast<std::size_t>(m.triangles[i][k])];
      s << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    }
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid joint\n";
  return s.str();
}

/// A PLY of `m` in `format`, vertices as float with a colour, faces as uchar/uint lists; with
/// `facesFirst` the face element comes before the vertex element.
std::string ply(const TriangleMesh& m, const std::string& format, bool facesFirst = false) {
  std::ostringstream h;
  const std::string vertexElement = "element vertex " + std::to_string(m.vertices.size()) +
                                    "\nproperty float x\nproperty uchar red\nproperty float y\nproperty float z\n";
  const std::string faceElement = "element face " + std::to_string(m.triangles.size()) +
                                  "\nproperty uchar flags\nproperty list uchar uint vertex_indices\n";
  h << "ply\nformat " << format << " 1.0\ncomment test\n"
    << (facesFirst ? faceElement + vertexElement : vertexElement + faceElement) << "end_header\n";
  std::string s = h.str();
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  auto put = [&](const void* p, std::size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (big) std::reverse(b.begin(), b.end());
    s += b;
  };
  std::ostringstream text;
  text.precision(9);
  auto vertices = [&] {
    for (const auto& v : m.vertices) {
      const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
      if (ascii) {
        text << f[0] << " 200 " << f[1] << ' ' << f[2] << '\n';
        continue;
      }
      put(&f[0], 4);
      s.push_back('\xc8');
      put(&f[1], 4);
      put(&f[2], 4);
    }
  };
  auto faces = [&] {
    for (const auto& t : m.triangles) {
      if (ascii) {
        text << "7 3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
        continue;
      }
      s.push_back('\x07');
      s.push_back('\x03');
      for (int k = 0; k < 3; ++k) {
        const auto u = static_cast<std::uint32_t>(t[k]);
        put(&u, 4);
      }
    }
  };
  if (facesFirst) faces(), vertices();
  else vertices(), faces();
  return ascii ? s + text.str() : s;
}

std::string obj(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(9);
  s << "# exported\nmtllib joint.mtl\no joint\ng chord\nusemtl steel\ns 1\n";
  for (const auto& v : m.vertices) s << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  s << "vt 0 0\nvn 0 0 1\n";
  // every index form in turn: v, v/vt, v/vt/vn, v//vn, and negative (relative) indices
  const auto n = static_cast<long long>(m.vertices.size());
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    s << 'f';
    for (int k = 0; k < 3; ++k) {
      const long long one = m.triangles[i][k] + 1;
      switch (i % 5) {
        case 0: s << ' ' << one; break;
        case 1: s << ' ' << one << "/1"; break;
        case 2: s << ' ' << one << "/1/1"; break;
        case 3: s << ' ' << one << "//-1"; break;
        default: s << ' ' << one - n - 1; break;
      }
    }
    s << '\n';
  }
  return s.str();
}

/// A COLLADA of `m` as a CAD exporter might write it: millimetres (<unit meter="0.001">), the
/// positions in the frame of a node turned 30 degrees about z and moved (so only the node's
/// transforms put them back), instanced from <library_nodes>; the first half of the triangles a
/// <triangles> element, the rest a <polylist>, both with a normal input beside the vertex one.
std::string collada(const TriangleMesh& m) {
  const Eigen::Affine3d node = Eigen::Translation3d(100.0, -20.0, 5.0) * Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ());
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
       "version=\"1.4.1\">\n  <asset><unit name=\"millimetre\" meter=\"0.001\"/><up_axis>Y_UP</up_axis></asset>\n"
       "  <library_geometries><geometry id=\"joint-mesh\"><mesh>\n    <source id=\"pos\"><float_array id=\"pos-array\" count=\""
    << 3 * m.vertices.size() << "\">";
  for (const auto& v : m.vertices) {
    const Eigen::Vector3d p = node.inverse() * (1000.0 * v);
    s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  s << "</float_array><technique_common><accessor source=\"#pos-array\" count=\"" << m.vertices.size()
    << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" "
       "type=\"float\"/></accessor></technique_common></source>\n"
       "    <source id=\"nrm\"><float_array id=\"nrm-array\" count=\"3\">0 0 1</float_array><technique_common>"
       "<accessor source=\"#nrm-array\" count=\"1\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" "
       "type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
       "    <vertices id=\"verts\"><input semantic=\"POSITION\" source=\"#pos\"/></vertices>\n";
  const std::size_t half = m.triangles.size() / 2;
  auto corners = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
      for (int k = 0; k < 3; ++k) s << m.triangles[i][k] << " 0 ";
  };
  const std::string inputs = "<input semantic=\"VERTEX\" source=\"#verts\" offset=\"0\"/><input semantic=\"NORMAL\" "
                             "source=\"#nrm\" offset=\"1\"/>";
  s << "    <triangles material=\"chord\" count=\"" << half << "\">" << inputs << "<p>";
  corners(0, half);
  s << "</p></triangles>\n    <polylist material=\"brace\" count=\"" << m.triangles.size() - half << "\">" << inputs << "<vcount>";
  for (std::size_t i = half; i < m.triangles.size(); ++i) s << "3 ";
  s << "</vcount><p>";
  corners(half, m.triangles.size());
  const Eigen::Vector3d t = node.translation();
  s << "</p></polylist>\n  </mesh></geometry></library_geometries>\n"
       "  <library_nodes><node id=\"part\"><translate>"
    << t.x() << ' ' << t.y() << ' ' << t.z() << "</translate><rotate>0 0 1 30</rotate><instance_geometry url=\"#joint-mesh\"/>"
    << "</node></library_nodes>\n"
       "  <library_visual_scenes><visual_scene id=\"scene\"><node id=\"root\"><instance_node url=\"#part\"/></node>"
       "</visual_scene></library_visual_scenes>\n  <scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
  return s.str();
}

class EveryFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFormat, LoadsTheJointAsWrittenAndAsAssimpReadsIt) {
  const TriangleMesh original = referenceJoint();
  test::TempDir dir;
  const std::string kind = GetParam();
  std::filesystem::path path;
  if (kind == "binary-stl") {
    ASSERT_TRUE(saveMesh(path = dir / "joint.stl", original).ok());
  }
  if (kind == "double-ply") {
    ASSERT_TRUE(saveMesh(path = dir / "joint.ply", original).ok());
  }
  if (kind == "ascii-stl") {
    writeBytes(path = dir / "joint.stl", asciiStl(original));
  }
  if (kind == "ascii-ply") {
    writeBytes(path = dir / "joint.ply", ply(original, "ascii"));
  }
  if (kind == "little-endian-ply") {
    writeBytes(path = dir / "joint.ply", ply(original, "binary_little_endian"));
  }
  if (kind == "big-endian-ply") {
    writeBytes(path = dir / "joint.ply", ply(original, "binary_big_endian"));
  }
  if (kind == "faces-first-ply") {
    writeBytes(path = dir / "joint.ply", ply(original, "binary_little_endian", true));
  }
  if (kind == "obj") {
    writeBytes(path = dir / "joint.obj", obj(original));
  }
  if (kind == "collada") {
    writeBytes(path = dir / "joint.dae", collada(original));
  }
  auto loaded = loadMesh(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_TRUE(loaded->isWatertight()) << kind << ": corners at the same position are one vertex again";
  EXPECT_EQ(loaded->vertexCount(), original.vertexCount());
  // as written (float precision but for the double PLY), triangle by triangle
  // (COLLADA's 12 digits, in millimetres, through the node's transforms: 1e-11 m)
  const double asWritten = kind == "double-ply" ? 1e-15 : kind == "collada" ? 1e-11 : 2e-7;
  expectSameTriangles(corners(*loaded), corners(original), asWritten, kind + " vs the original");
  EXPECT_NEAR(loaded->signedVolume(), original.signedVolume(), 1e-6 * original.signedVolume());
  // and as assimp 5.2 reads the same file (it keeps floats)
  if (kind != "faces-first-ply")  // assimp 5.2 cannot read faces before vertices
    expectSameTriangles(corners(*loaded), assimpCorners(path), kind == "collada" ? 1e-6 : 2e-7, kind + " vs assimp");
}

INSTANTIATE_TEST_SUITE_P(MeshReaders, EveryFormat,
                         ::testing::Values("binary-stl", "ascii-stl", "double-ply", "ascii-ply", "little-endian-ply",
                                           "big-endian-ply", "faces-first-ply", "obj", "collada"),
                         [](const auto& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

/// Every STL, PLY and OBJ mesh under `root`.
std::vector<std::filesystem::path> meshesUnder(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> out;
  if (root.empty() || !std::filesystem::is_directory(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().string().find("fuzz") != std::string::npos) continue;
    std::string ext = e.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".stl" || ext == ".obj" || ext == ".dae") out.push_back(e.path());
    if (ext == ".ply" && test::readText(e.path()).find("element face") != std::string::npos) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(MeshReadersTest, EveryBundledMeshLoadsToAssimpsTriangles) {
  const auto meshes = meshesUnder(test::sourceDir() / "resources");
  ASSERT_GE(meshes.size(), 8u) << "the IRB 2600's links and the torch";
  for (const auto& p : meshes) {
    auto ours = loadMesh(p);
    ASSERT_TRUE(ours.ok()) << ours.error().message;
    expectSameTriangles(corners(*ours), assimpCorners(p), 1e-9, p.string());
  }
}

TEST(MeshReadersTest, EveryThirdPartyMeshLoadsToAssimpsTriangles) {
  const auto meshes = meshesUnder(test::sharedDataDir());
  if (meshes.empty()) GTEST_SKIP() << "../shared/data is absent";
  std::size_t dae = 0;
  for (const auto& p : meshes) {
    auto ours = loadMesh(p);
    ASSERT_TRUE(ours.ok()) << ours.error().message;
    // assimp reads COLLADA's numbers as floats, WeldCell as doubles: 1e-6 m on a 1-m link
    const bool collada = p.extension() == ".dae";
    dae += collada ? 1 : 0;
    expectSameTriangles(corners(*ours), assimpCorners(p), collada ? 1e-6 : 1e-9, p.string());
  }
  EXPECT_GE(dae, 23u) << "the ROS-Industrial robots' COLLADA meshes";
}

TEST(MeshReadersTest, PolygonsAreTriangulatedConcaveOnesByEarClipping) {
  // an L-shaped hexagon (concave at (1,1)) and a convex pentagon; a fan from the first corner
  // of the L would cover area outside it
  test::TempDir dir;
  const auto path = dir / "polygons.obj";
  writeBytes(path,
             "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
             "v 0 0 1\nv 1 0 1\nv 1.5 0.8 1\nv 0.5 1.4 1\nv -0.5 0.8 1\n"
             "f 4 5 6 1 2 3\nf 7 8 9 10 11\n");
  auto m = loadMesh(path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->triangleCount(), 4u + 3u);
  double lArea = 0, pentagonArea = 0;
  for (std::size_t i = 0; i < m->triangleCount(); ++i) {
    const auto& t = m->triangles[i];
    const Eigen::Vector3d a = m->vertices[static_cast<std::size_t>(t[0])], b = m->vertices[static_cast<std::size_t>(t[1])],
                          c = m->vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    EXPECT_GT(n.z(), 0) << "triangle " << i << " keeps the polygon's orientation";
    (a.z() == 0 ? lArea : pentagonArea) += 0.5 * n.norm();
    if (a.z() == 0) {
      const Eigen::Vector3d centroid = (a + b + c) / 3;
      EXPECT_FALSE(centroid.x() > 1 && centroid.y() > 1) << "triangle " << i << " lies in the L's notch";
    }
  }
  EXPECT_NEAR(lArea, 3.0, 1e-12);
  double shoelace = 0;
  const double px[5] = {0, 1, 1.5, 0.5, -0.5}, py[5] = {0, 0, 0.8, 1.4, 0.8};
  for (int i = 0; i < 5; ++i) shoelace += px[i] * py[(i + 1) % 5] - px[(i + 1) % 5] * py[i];
  EXPECT_NEAR(pentagonArea, 0.5 * shoelace, 1e-12);
}

TEST(MeshReadersTest, ObjGroupsAndMaterialsAreIgnoredWithANote) {
  test::TempDir dir;
  const auto path = dir / "noted.obj";
  writeBytes(path, "mtllib a.mtl\ng one\nusemtl red\nv 0 0 0\nv 1 0 0\\\n\nv 0 1 0\nf 1 2 3\nl 1 2\ng two\nf 1 2 4 3\nv 1 1 0\n");
  std::vector<Diagnostic> notes;
  diagnostics::ScopedHandler h([&](const Diagnostic& d) { notes.push_back(d); });
  auto m = loadMesh(path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 3u) << "a forward reference (vertex 4 is defined after the face) is fine";
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].message.find("2 'g', 1 'l', 1 'mtllib', 1 'usemtl'"), std::string::npos) << notes[0].message;
  EXPECT_NE(notes[0].message.find(path.string()), std::string::npos);
}

TEST(MeshReadersTest, ThePlyLeakFuzzMeshFoundIsAClearError) {
  // ../shared/data/fuzz-found/fuzz_mesh-leak-1.ply (committed as a fuzz regression file, its
  // first byte the format selector): a corrupted element line, vertices with x, y and r. assimp
  // 5.2 leaked on it; WeldCell's reader names the problem.
  const auto found = test::sourceDir() / "tests/data/fuzz/fuzz_mesh/ply-corrupted-element-line.ply.bin";
  const std::string bytes = test::readText(found);
  ASSERT_GT(bytes.size(), 1u);
  test::TempDir dir;
  const auto path = dir / "leak.ply";
  writeBytes(path, bytes.substr(1));
  auto m = loadMesh(path);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, path.string() + ": PLY has no faces (a point cloud? load it as a cloud, not as a mesh)");
}

}  // namespace mesh_readers_test
}  // namespace weldcell::geometry
