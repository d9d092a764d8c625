// Mesh files: STL/PLY round trips, clear errors naming the file, real third-party PLYs.
#include "geometry/MeshIO.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "TestData.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {
namespace {

TriangleMesh jointMesh() {
  auto mesh = makeTubularJointMesh(TubularJointParameters::defaults(TubularJointType::Y), {32, 2});
  EXPECT_TRUE(mesh.ok());
  return mesh.ok() ? *mesh : TriangleMesh{};
}

void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

TEST(MeshIOTest, PlyRoundTripKeepsTopologyAndGeometry) {
  test::TempDir dir;
  const TriangleMesh mesh = jointMesh();
  const auto path = dir / "joint.ply";
  ASSERT_TRUE(saveMesh(path, mesh).ok());
  auto loaded = loadMesh(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->triangleCount(), mesh.triangleCount());
  ASSERT_EQ(loaded->vertexCount(), mesh.vertexCount());
  EXPECT_TRUE(loaded->isWatertight());
  // the doubles we write are read back as doubles (assimp 5.2 read them as floats)
  EXPECT_DOUBLE_EQ(loaded->signedVolume(), mesh.signedVolume());
  for (std::size_t i = 0; i < mesh.vertexCount(); ++i) ASSERT_EQ(loaded->vertices[i], mesh.vertices[i]) << i;
  EXPECT_EQ(loaded->triangles, mesh.triangles);
}

TEST(MeshIOTest, StlRoundTripKeepsTheSolid) {
  test::TempDir dir;
  const TriangleMesh mesh = jointMesh();
  const auto path = dir / "joint.STL";  // upper-case extension too
  ASSERT_TRUE(saveMesh(path, mesh).ok());
  auto loaded = loadMesh(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->triangleCount(), mesh.triangleCount());
  EXPECT_TRUE(loaded->isWatertight()) << "identical float vertices are joined again";
  EXPECT_NEAR(loaded->signedVolume(), mesh.signedVolume(), 1e-5 * mesh.signedVolume());
  EXPECT_LT((loaded->bounds().max() - mesh.bounds().max()).norm(), 1e-6);
}

TEST(MeshIOTest, ObjWithObjectsSlashedAndRelativeIndicesLoads) {
  // what exporters write: objects, v/vt/vn and v//vn indices, negative (relative) indices
  test::TempDir dir;
  const auto path = dir / "two-triangles.obj";
  writeBytes(path,
             "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n"
             "o second\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf -3//1 -2//1 -1//1\n");
  auto loaded = loadMesh(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->triangleCount(), 2u);
  EXPECT_NEAR(loaded->bounds().max().z(), 1.0, 1e-12);
}

/// A COLLADA file of one triangle (geometry "g") in node "n" of scene "s": `libraries` before
/// the geometry library, `node` the contents of node "n" and what follows it in the scene
/// (it closes "n"), `scene` more instances in <scene> before the visual scene's.
std::string oneTriangleCollada(const std::string& libraries, const std::string& node, const std::string& scene) {
  return "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\">" + libraries +
         "<library_geometries><geometry id=\"g\"><mesh>"
         "<source id=\"pos\"><float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common>"
         "<accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" "
         "type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
         "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#pos\"/></vertices><triangles count=\"1\">"
         "<input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p></triangles></mesh></geometry>"
         "</library_geometries>"
         "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">" +
         node + "</visual_scene></library_visual_scenes><scene>" + scene +
         "<instance_visual_scene url=\"#s\"/></scene></COLLADA>";
}

TEST(MeshIOTest, ColladaWithPhysicsInstancesWithoutUrlLoads) {
  // <instance_rigid_body> names its body and target, not a url: only what assimp resolves needs one
  test::TempDir dir;
  const auto path = dir / "with-physics.dae";
  writeBytes(path, oneTriangleCollada("", "<instance_geometry url=\"#g\"/></node>",
                                      "<instance_physics_scene url=\"#s\"><instance_rigid_body body=\"b\" "
                                      "target=\"#n\"/></instance_physics_scene>"));
  auto loaded = loadMesh(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->triangleCount(), 1u);
}

TEST(MeshIOTest, ColladaLightColoursOfThreeValuesLoad) {
  // effect colours need four values (assimp reads four), a light's colour three
  test::TempDir dir;
  const auto path = dir / "with-light.dae";
  writeBytes(path, oneTriangleCollada("<library_lights><light id=\"l\"><technique_common><point><color sid=\"color\">"
                                      "1 1 1</color><constant_attenuation>1</constant_attenuation></point>"
                                      "</technique_common></light></library_lights>",
                                      "<matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url=\"#g\"/>"
                                      "</node><node id=\"ln\"><translate>0 0 1</translate><instance_light url=\"#l\"/></node>",
                                      ""));
  auto loaded = loadMesh(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->triangleCount(), 1u);
}

TEST(MeshIOTest, MissingEmptyAndGarbageFilesNameTheFile) {
  test::TempDir dir;
  const auto missing = dir / "nothing.stl";
  auto r = loadMesh(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, Error::Code::NotFound);
  EXPECT_NE(r.error().message.find("nothing.stl"), std::string::npos);

  const auto empty = dir / "empty.ply";
  writeBytes(empty, "");
  r = loadMesh(empty);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("empty.ply"), std::string::npos);
  EXPECT_NE(r.error().message.find("empty"), std::string::npos);

  std::mt19937 rng(42);
  std::string junk(4096, '\0');
  for (auto& c : junk) c = static_cast<char>(rng() & 0xff);
  for (const std::string name : {"garbage.ply", "garbage.obj", "garbage.dae"}) {
    writeBytes(dir / name, junk);
    r = loadMesh(dir / name);
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_NE(r.error().message.find(name), std::string::npos) << r.error().message;
  }
  writeBytes(dir / "text.stl", "solid nothing\nendsolid nothing\n");
  r = loadMesh(dir / "text.stl");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("text.stl"), std::string::npos);

  writeBytes(dir / "mesh.xyz", "1 2 3\n");
  r = loadMesh(dir / "mesh.xyz");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, Error::Code::Unsupported);
}

TEST(MeshIOTest, SaveRefusesEmptyMeshesAndUnknownFormats) {
  test::TempDir dir;
  auto s = saveMesh(dir / "a.stl", TriangleMesh{});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("a.stl"), std::string::npos);
  s = saveMesh(dir / "a.obj", jointMesh());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("a.obj"), std::string::npos);
  s = saveMesh(dir / "no-such-folder" / "a.ply", jointMesh());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("a.ply"), std::string::npos);
}

TEST(MeshIOTest, LoadsRealPlyFiles) {
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto cube = test::sharedDataDir() / "clouds/PointCloudLibrary_pcl/cube.ply";
  if (!std::filesystem::exists(cube)) GTEST_SKIP() << cube << " is absent";
  auto r = loadMesh(cube);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->triangleCount(), 12u);
  EXPECT_GT(r->bounds().volume(), 0.0);
  EXPECT_GT(r->surfaceArea(), 0.0);

  const auto tee = test::sharedDataDir() / "scans/thillRobot_seam_detection/ply_images/table_tee/8in10in_tee_01.ply";
  if (!std::filesystem::exists(tee)) GTEST_SKIP() << tee << " is absent";
  auto t = loadMesh(tee);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->triangleCount(), 64u);
  // a steel tee of 8 in x 10 in plates, in metres
  const Eigen::Vector3d size = t->bounds().sizes();
  EXPECT_GT(size.maxCoeff(), 0.15);
  EXPECT_LT(size.maxCoeff(), 0.5);
}

}  // namespace
}  // namespace weldcell::geometry
