// WeldCell's own COLLADA reader: node transforms against Eigen's, every primitive kind, the
// unit, controllers, and the bounds a hostile file meets (instancing that multiplies, cycles,
// element counts). The files are made here; the ROS-Industrial meshes are compared with assimp
// in MeshReadersTest.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

#include "TestData.hpp"
#include "geometry/MeshIO.hpp"

namespace weldcell::geometry {
namespace collada_reader_test {

/// A COLLADA document around `geometries` and the visual scene's `nodes`.
std::string document(const std::string& geometries, const std::string& nodes, const std::string& extra = "",
                     const std::string& unit = "1") {
  return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset><unit meter=\"" + unit + "\"/><up_axis>Z_UP</up_axis></asset>\n"
         "<library_geometries>" + geometries + "</library_geometries>\n" + extra +
         "<library_visual_scenes><visual_scene id=\"scene\">" + nodes + "</visual_scene></library_visual_scenes>\n"
         "<scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
}

/// A geometry `id` of the positions `xyz` and one primitive element.
std::string geometry(const std::string& id, const std::string& xyz, const std::string& primitive) {
  std::istringstream in(xyz);
  std::size_t values = 0;
  for (double v; in >> v;) ++values;
  return "<geometry id=\"" + id + "\"><mesh><source id=\"" + id + "-pos\"><float_array id=\"" + id + "-arr\" count=\"" +
         std::to_string(values) + "\">" + xyz + "</float_array><technique_common><accessor source=\"#" + id +
         "-arr\" count=\"" + std::to_string(values / 3) + "\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
         "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
         "<vertices id=\"" + id + "-v\"><input semantic=\"POSITION\" source=\"#" + id + "-pos\"/></vertices>" + primitive +
         "</mesh></geometry>";
}

std::string triangles(const std::string& id, int count, const std::string& p) {
  return "<triangles count=\"" + std::to_string(count) + "\"><input semantic=\"VERTEX\" source=\"#" + id +
         "-v\" offset=\"0\"/><p>" + p + "</p></triangles>";
}

const std::string kTriangle = geometry("tri", "0 0 0  1 0 0  0 1 0", triangles("tri", 1, "0 1 2"));

Result<TriangleMesh> load(const std::string& text, const MeshLoadOptions& options = {}) {
  test::TempDir dir;
  test::writeText(dir / "part.dae", text);
  return loadMesh(dir / "part.dae", options);
}

std::string errorOf(const std::string& text, const MeshLoadOptions& options = {}) {
  const auto r = load(text, options);
  return r.ok() ? std::string("(loaded)") : r.error().message;
}

double area(const TriangleMesh& m) {
  double a = 0;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& t = m.triangles[i];
    a += 0.5 * (m.vertices[static_cast<std::size_t>(t[1])] - m.vertices[static_cast<std::size_t>(t[0])])
                   .cross(m.vertices[static_cast<std::size_t>(t[2])] - m.vertices[static_cast<std::size_t>(t[0])])
                   .norm();
  }
  return a;
}

TEST(ColladaReaderTest, NodeTransformsComposeInDocumentOrderAsEigensDo) {
  // a parent node (matrix, then translate) holding a child (rotate, scale, lookat), in millimetres
  const std::string nodes =
      "<node id=\"a\"><matrix>0 -1 0 10  1 0 0 20  0 0 1 30  0 0 0 1</matrix><translate>1 2 3</translate>"
      "<node id=\"b\"><rotate>1 1 0 40</rotate><scale>2 3 4</scale><lookat>5 0 0  5 0 -1  0 1 0</lookat>"
      "<instance_geometry url=\"#tri\"/></node></node>";
  const auto mesh = load(document(kTriangle, nodes, "", "0.001"));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  Eigen::Matrix4d M;
  M << 0, -1, 0, 10, 1, 0, 0, 20, 0, 0, 1, 30, 0, 0, 0, 1;
  // lookat from (5,0,0) at (5,0,-1) with y up: the node's -z looks along -z, so its axes are the
  // world's, moved to the eye
  const Eigen::Affine3d T = Eigen::Affine3d(M) * Eigen::Translation3d(1, 2, 3) *
                            Eigen::AngleAxisd(40 * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()) *
                            Eigen::Scaling(2.0, 3.0, 4.0) * Eigen::Translation3d(5, 0, 0);
  ASSERT_EQ(mesh->vertices.size(), 3u);
  const Eigen::Vector3d corners[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (int k = 0; k < 3; ++k)
    EXPECT_LT((mesh->vertices[static_cast<std::size_t>(k)] - 0.001 * (T * corners[k])).norm(), 1e-12) << "corner " << k;
}

TEST(ColladaReaderTest, ALookAtTurnsTheNodeToFaceItsInterest) {
  // from the origin towards +x with z up: the node's -z is +x, its y is +z, its x is -y... as
  // right = dir x up = (1,0,0) x (0,0,1) = (0,-1,0)
  const auto mesh = load(document(kTriangle, "<node><lookat>0 0 0  7 0 0  0 0 1</lookat><instance_geometry url=\"#tri\"/></node>"));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_LT((mesh->vertices[1] - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);  // the node's x
  EXPECT_LT((mesh->vertices[2] - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);   // the node's y
}

TEST(ColladaReaderTest, EveryPrimitiveKindMakesItsTriangles) {
  // a unit square (4 corners) and a concave L-shaped hexagon of area 3 (ear clipping, not a fan)
  const std::string xyz = "0 0 0  1 0 0  1 1 0  0 1 0  2 0 0  2 1 0  1 2 0  0 2 0";
  const std::string in = "<input semantic=\"VERTEX\" source=\"#g-v\" offset=\"0\"/>";
  struct Case {
    const char* primitive;
    std::size_t triangles;
    double area;
  };
  const Case cases[] = {
      {"<triangles count=\"2\">IN<p>0 1 2 0 2 3</p></triangles>", 2, 1.0},
      {"<polylist count=\"2\">IN<vcount>4 3</vcount><p>0 1 2 3 1 4 5</p></polylist>", 3, 1.5},
      // from (2,0) a fan would leave the L (area 4, one triangle facing down): ear clipping
      {"<polygons count=\"1\">IN<p>4 5 2 6 7 0</p></polygons>", 4, 3.0},
      {"<trifans count=\"1\">IN<p>0 1 2 3</p></trifans>", 2, 1.0},
      {"<tristrips count=\"1\">IN<p>0 1 3 2</p></tristrips>", 2, 1.0},
      {"<lines count=\"2\">IN<p>0 1 1 2</p></lines><triangles count=\"1\">IN<p>0 1 2</p></triangles>", 1, 0.5},
  };
  for (const auto& c : cases) {
    std::string primitive = c.primitive;
    for (auto at = primitive.find("IN"); at != std::string::npos; at = primitive.find("IN"))
      primitive.replace(at, 2, in);
    const auto mesh = load(document(geometry("g", xyz, primitive), "<node><instance_geometry url=\"#g\"/></node>"));
    ASSERT_TRUE(mesh.ok()) << c.primitive << ": " << mesh.error().message;
    EXPECT_EQ(mesh->triangles.size(), c.triangles) << c.primitive;
    EXPECT_NEAR(area(*mesh), c.area, 1e-12) << c.primitive;
    for (std::size_t i = 0; i < mesh->triangles.size(); ++i)  // counter-clockwise seen from +z, strips too
      EXPECT_GT(mesh->triangleNormal(i).z(), 0.99) << c.primitive << " triangle " << i;
  }
}

TEST(ColladaReaderTest, AccessorsReadTheirOffsetStrideAndNamedParameters) {
  // 5 values per item: a leading pad, then Z, X, Y, then a trailing value; the accessor starts 2 in
  const std::string g =
      "<geometry id=\"g\"><mesh><source id=\"s\"><float_array id=\"a\" count=\"17\">9 9  0 0 0 7 0  0 1 0 7 0  0 0 1 7 0</float_array>"
      "<technique_common><accessor source=\"#a\" count=\"3\" stride=\"5\" offset=\"2\"><param name=\"Z\" type=\"float\"/>"
      "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param type=\"float\"/></accessor>"
      "</technique_common></source><vertices id=\"g-v\"><input semantic=\"POSITION\" source=\"#s\"/></vertices>" +
      triangles("g", 1, "0 1 2") + "</mesh></geometry>";
  const auto mesh = load(document(g, "<node><instance_geometry url=\"#g\"/></node>"));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->vertices[1], Eigen::Vector3d(1, 0, 0));  // the 0 1 0 item: Z=0, X=1, Y=0
  EXPECT_EQ(mesh->vertices[2], Eigen::Vector3d(0, 1, 0));
}

TEST(ColladaReaderTest, ASkinIsDrawnInItsBindShapeAndEveryInstanceIsPlaced) {
  const std::string controllers =
      "<library_controllers><controller id=\"c\"><skin source=\"#tri\"><bind_shape_matrix>1 0 0 5  0 1 0 0  0 0 1 0  0 0 0 1"
      "</bind_shape_matrix></skin></controller></library_controllers>"
      "<library_nodes><node id=\"lib\"><translate>0 0 2</translate><instance_geometry url=\"#tri\"/></node></library_nodes>";
  const std::string nodes =
      "<node><instance_controller url=\"#c\"/></node><node><instance_node url=\"#lib\"/><instance_node url=\"#lib\"/></node>";
  const auto mesh = load(document(kTriangle, nodes, controllers));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  // the two instances of #lib are at the same place: their corners are welded, their triangles stay
  ASSERT_EQ(mesh->triangles.size(), 3u);
  ASSERT_EQ(mesh->vertices.size(), 6u);
  EXPECT_EQ(mesh->vertices[0], Eigen::Vector3d(5, 0, 0));
  EXPECT_EQ(mesh->vertices[3], Eigen::Vector3d(0, 0, 2));
}

TEST(ColladaReaderTest, AGeometryNoNodePlacesIsStillReadAndMustBeSound) {
  const std::string unplaced = geometry("lost", "0 0 0 1 0 0 0 1 0", triangles("lost", 1, "0 1 7"));
  const std::string e = errorOf(document(kTriangle + unplaced, "<node><instance_geometry url=\"#tri\"/></node>"));
  EXPECT_NE(e.find("part.dae: malformed COLLADA: line "), std::string::npos) << e;
  EXPECT_NE(e.find("<p>: corner 2 names vertex 7, beyond the 3 positions of the mesh"), std::string::npos) << e;
}

TEST(ColladaReaderTest, ANodeTreeThatMultipliesWithoutBoundIsRefused) {
  // each library node instances the next twice: 2^40 instances of one triangle
  std::string library = "<library_nodes>";
  for (int i = 0; i < 40; ++i)
    library += "<node id=\"n" + std::to_string(i) + "\"><instance_node url=\"#n" + std::to_string(i + 1) +
               "\"/><instance_node url=\"#n" + std::to_string(i + 1) + "\"/></node>";
  library += "<node id=\"n40\"><instance_geometry url=\"#tri\"/></node></library_nodes>";
  MeshLoadOptions o;
  o.maxTriangles = 1u << 30;
  const std::string e = errorOf(document(kTriangle, "<node><instance_node url=\"#n0\"/></node>", library), o);
  EXPECT_NE(e.find("the scene instances more than 1000000 nodes"), std::string::npos) << e;
}

TEST(ColladaReaderTest, ATinyFileCannotInstanceGigabytes) {
  // 100 triangles instanced 2^14 times: 1.6 million, more than 16 copies and a million more
  std::string p;
  for (int i = 0; i < 100; ++i) p += "0 1 2 ";
  const std::string g = geometry("h", "0 0 0 1 0 0 0 1 0", triangles("h", 100, p));
  std::string library = "<library_nodes>";
  for (int i = 0; i < 14; ++i)
    library += "<node id=\"n" + std::to_string(i) + "\"><instance_node url=\"#n" + std::to_string(i + 1) +
               "\"/><instance_node url=\"#n" + std::to_string(i + 1) + "\"/></node>";
  library += "<node id=\"n14\"><instance_geometry url=\"#h\"/></node></library_nodes>";
  const std::string e = errorOf(document(g, "<node><instance_node url=\"#n0\"/></node>", library));
  EXPECT_NE(e.find("the scene instances more than 1001600 triangles (16 times the geometries' 100 and 1000000 more)"),
            std::string::npos) << e;
}

TEST(ColladaReaderTest, ANodeOfManyElementsInstancedManyTimesIsRefused) {
  // 10,000 child elements in a node instanced 2^11 times: 20.5 million steps, few instances
  std::string library = "<library_nodes>";
  for (int i = 0; i < 11; ++i)
    library += "<node id=\"n" + std::to_string(i) + "\"><instance_node url=\"#n" + std::to_string(i + 1) +
               "\"/><instance_node url=\"#n" + std::to_string(i + 1) + "\"/></node>";
  library += "<node id=\"n11\">";
  for (int i = 0; i < 10'000; ++i) library += "<extra/>";
  library += "</node></library_nodes>";
  const std::string e = errorOf(document(kTriangle, "<node><instance_node url=\"#n0\"/></node>", library));
  EXPECT_NE(e.find("the scene takes more than 20000000 steps to walk"), std::string::npos) << e;
}

TEST(ColladaReaderTest, GeometriesSharingOnePositionSourceEachUseTheirOwnCorners) {
  // the second geometry's vertices read the first one's positions (a reference by id)
  const std::string square = geometry("a", "0 0 0  1 0 0  1 1 0  0 1 0", triangles("a", 1, "0 1 2"));
  const std::string other = "<geometry id=\"b\"><mesh><vertices id=\"b-v\"><input semantic=\"POSITION\" source=\"#a-pos\"/>"
                            "</vertices>" + triangles("b", 1, "0 2 3") + "</mesh></geometry>";
  const auto mesh = load(document(square + other, "<node><instance_geometry url=\"#a\"/><instance_geometry url=\"#b\"/></node>"));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->triangles.size(), 2u);
  EXPECT_EQ(mesh->vertices.size(), 4u);  // corners 0 and 2 shared after the weld
  EXPECT_NEAR(area(*mesh), 1.0, 1e-12);
}

TEST(ColladaReaderTest, ACycleOfInstancedNodesIsRefused) {
  const std::string library = "<library_nodes><node id=\"x\"><instance_node url=\"#y\"/></node>"
                              "<node id=\"y\"><instance_geometry url=\"#tri\"/><instance_node url=\"#x\"/></node></library_nodes>";
  const std::string e = errorOf(document(kTriangle, "<node><instance_node url=\"#x\"/></node>", library));
  EXPECT_NE(e.find("more than 64 deep (a cycle?)"), std::string::npos) << e;
}

TEST(ColladaReaderTest, TrianglesOverTheLimitAreRefusedBeforeTheyAreRead) {
  MeshLoadOptions o;
  o.maxTriangles = 10;
  // announces a million triangles and holds three indices: the limit speaks first
  const std::string g = geometry("big", "0 0 0 1 0 0 0 1 0", triangles("big", 1'000'000, "0 1 2"));
  const std::string e = errorOf(document(g, "<node><instance_geometry url=\"#big\"/></node>"), o);
  EXPECT_NE(e.find("the file's geometries hold more than 10 triangles, over the limit"), std::string::npos) << e;
  // and instancing a small geometry many times meets the same limit
  std::string nodes;
  for (int i = 0; i < 11; ++i) nodes += "<node><translate>" + std::to_string(i) + " 0 0</translate><instance_geometry url=\"#tri\"/></node>";
  const std::string f = errorOf(document(kTriangle, nodes), o);
  EXPECT_NE(f.find("the scene instances more than 10 triangles, over the limit"), std::string::npos) << f;
}

TEST(ColladaReaderTest, TooManyTagsOrAttributesAreRefusedBeforeTheDocumentIsParsed) {
  const std::string scene = "<node><instance_geometry url=\"#tri\"/></node>";
  std::string many;
  many.reserve(2'000'001 * 4);
  for (int i = 0; i < 2'000'001; ++i) many += "<a/>";
  std::string e = errorOf(document(kTriangle, scene, "<extra>" + many + "</extra>"));
  EXPECT_NE(e.find("COLLADA with more than 2000000 XML tags, over the limit"), std::string::npos) << e;
  // tinyxml2 checks each attribute against the tag's earlier ones: 257 are refused, 256 read;
  // a '>' or '=' inside a quoted value is not the tag's end or an attribute
  auto tag = [](int n) {
    std::string t = "<extra";
    for (int i = 0; i < n; ++i) t += " a" + std::to_string(i) + "=\"x>y=z\"";
    return t + "/>";
  };
  e = errorOf(document(kTriangle, scene, tag(257)));
  EXPECT_NE(e.find("has more than 256 attributes"), std::string::npos) << e;
  EXPECT_TRUE(load(document(kTriangle, scene, tag(256))).ok());
  // markup inside comments and CDATA is not counted
  EXPECT_TRUE(load(document(kTriangle, scene, "<!-- " + tag(300) + " --><extra><![CDATA[" + tag(300) + "]]></extra>")).ok());
  // a quote in a declaration or a processing instruction opens no value (tinyxml2 reads them
  // to their end): it cannot hide the attributes after it
  for (const std::string before : {"<!x'>", "<?pi don't?>"}) {
    e = errorOf(document(kTriangle, scene, before + tag(257)));
    EXPECT_NE(e.find("<extra> has more than 256 attributes"), std::string::npos) << before << ": " << e;
  }
}

TEST(ColladaReaderTest, TheUnitMustBeALength) {
  for (const std::string unit : {"0", "-1", "abc", "1e300"}) {
    const std::string e = errorOf(document(kTriangle, "<node><instance_geometry url=\"#tri\"/></node>", "", unit));
    EXPECT_NE(e.find("meter=\"" + unit + "\" is not a length in metres"), std::string::npos) << e;
  }
}

/// A defect in an otherwise sound, placed mesh, and the error it must get.
struct Defect {
  const char* name;
  std::string source;     ///< the <source> of the positions; empty: three sound positions
  std::string primitive;  ///< the primitive element(s)
  const char* expected;
};

const std::string kVertex = "<input semantic=\"VERTEX\" source=\"#g-v\" offset=\"0\"/>";
const std::string kXyz = "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>";

const std::string kOneTriangle = "<triangles count=\"1\">" + kVertex + "<p>0 1 2</p></triangles>";

/// An accessor of `count` X/Y/Z positions, `stride` values apart, over "#g-arr".
std::string accessor(int count, int stride) {
  return "<accessor source=\"#g-arr\" count=\"" + std::to_string(count) + "\" stride=\"" + std::to_string(stride) + "\">" +
         kXyz + "</accessor>";
}

std::string positions(const std::string& array, const std::string& accessor) {
  return "<source id=\"g-pos\">" + array + "<technique_common>" + accessor + "</technique_common></source>";
}

class ColladaDefect : public ::testing::TestWithParam<Defect> {};

TEST_P(ColladaDefect, IsOneErrorNamingTheLineAndTheElement) {
  const Defect& d = GetParam();
  const std::string source =
      d.source.empty() ? positions("<float_array id=\"g-arr\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>",
                                   accessor(3, 3))
                       : d.source;
  const std::string g = "<geometry id=\"g\"><mesh>\n" + source + "\n<vertices id=\"g-v\"><input semantic=\"POSITION\" "
                        "source=\"#g-pos\"/></vertices>\n" + d.primitive + "\n</mesh></geometry>";
  const std::string e = errorOf(document(g, "<node><instance_geometry url=\"#g\"/></node>"));
  EXPECT_NE(e.find("part.dae: malformed COLLADA: line "), std::string::npos) << e;
  EXPECT_NE(e.find(d.expected), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    ColladaReaderTest, ColladaDefect,
    ::testing::Values(
        Defect{"letter_in_p", "", "<triangles count=\"1\">" + kVertex + "<p>0 1 \xe0x2</p></triangles>",
               "<p>: value 2, '\\xe0x2', is not a whole number below 2^32"},
        Defect{"short_index_list", "",
               "<triangles count=\"2\">" + kVertex + "<input semantic=\"NORMAL\" source=\"#g-pos\" offset=\"1\"/>"
               "<p>0 0 1 0 2 0 0 0 2 0 1</p></triangles>",
               "<triangles>: needs 12 indices (6 corners x 2 inputs), its <p> holds 11"},
        Defect{"polylist_vcount_mismatch", "", "<polylist count=\"2\">" + kVertex + "<vcount>3 4</vcount><p>0 1 2 0 2 1</p></polylist>",
               "<polylist>: needs 7 indices (7 corners x 1 inputs), its <p> holds 6"},
        Defect{"triangles_without_p", "", "<triangles count=\"4\">" + kVertex + "</triangles>",
               "<triangles>: announces 12 corners, it has no <p> index list"},
        Defect{"polygons_fewer_than_count", "", "<polygons count=\"3\">" + kVertex + "<p>0 1 2</p><p>0 2 1</p></polygons>",
               "<polygons>: announces 3 primitives, it holds 2 <p> lists (one each)"},
        Defect{"polygons_with_a_hole", "", "<polygons count=\"1\">" + kVertex + "<ph><p>0 1 2</p><h>1 2 0</h></ph></polygons>",
               "<ph>: polygons with holes (<ph>) are not supported"},
        Defect{"huge_vcount", "", "<polylist count=\"2\">" + kVertex + "<vcount>3 99999999999999999999</vcount><p>0 1 2</p></polylist>",
               "<vcount>: value 1, '99999999999999999999', is not a whole number below 2^32"},
        Defect{"short_vcount", "", "<polylist count=\"3\">" + kVertex + "<vcount>3 4</vcount><p>0 1 2 0 1 2 1</p></polylist>",
               "<polylist>: announces 3 polygons, its <vcount> holds 2"},
        Defect{"index_beyond_the_positions", "", "<triangles count=\"1\">" + kVertex + "<p>0 1 3</p></triangles>",
               "<p>: corner 2 names vertex 3, beyond the 3 positions of the mesh"},
        Defect{"no_count", "", "<triangles>" + kVertex + "<p>0 1 2</p></triangles>", "<triangles>: no count attribute"},
        Defect{"negative_count", "", "<triangles count=\"-1\">" + kVertex + "<p>0 1 2</p></triangles>",
               "<triangles>: count='-1' is not a whole number"},
        Defect{"huge_offset", "", "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#g-v\" offset=\"5000\"/><p>0 1 2</p></triangles>",
               "offset='5000' is over 1024"},
        Defect{"no_vertex_input", "", "<triangles count=\"1\"><input semantic=\"NORMAL\" source=\"#g-pos\" offset=\"0\"/><p>0 1 2</p></triangles>",
               "<triangles>: no VERTEX input"},
        Defect{"vertex_input_to_a_source", "", "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#g-pos\" offset=\"0\"/><p>0 1 2</p></triangles>",
               "source='#g-pos' names a <source>, not a <vertices>"},
        Defect{"dangling_vertex_input", "", "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#p\xeeos\" offset=\"0\"/><p>0 1 2</p></triangles>",
               "source='#p\\xeeos' names no element of the file"},
        Defect{"accessor_past_its_array",
               positions("<float_array id=\"g-arr\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>",
                         accessor(4, 3)),
               kOneTriangle, "reads 12 values of '#g-arr', which holds 9"},
        Defect{"array_shorter_than_its_count",
               positions("<float_array id=\"g-arr\" count=\"12\">0 0 0 1 0 0 0 1 0</float_array>",
                         accessor(3, 3)),
               kOneTriangle, "<float_array id=\"g-arr\">: announces 12 values and holds 9"},
        Defect{"word_in_the_array",
               positions("<float_array id=\"g-arr\" count=\"9\">0 0 0 14)8.5 0 0 0 1 0</float_array>",
                         accessor(3, 3)),
               kOneTriangle, "value 3, '14)8.5', is not a number"},
        Defect{"a_position_not_finite",
               positions("<float_array id=\"g-arr\" count=\"9\">0 0 0 1 nan 0 0 1 0</float_array>",
                         accessor(3, 3)),
               kOneTriangle, "<source id=\"g-pos\">: position 1 is not finite"},
        Defect{"stride_under_the_parameters",
               positions("<float_array id=\"g-arr\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>",
                         accessor(3, 2)),
               kOneTriangle, "a stride of 2 for 3 values per position"},
        Defect{"no_accessor", "<source id=\"g-pos\"><float_array id=\"g-arr\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array></source>",
               kOneTriangle,
               "<source id=\"g-pos\">: a position source without <technique_common><accessor>"},
        Defect{"accessor_to_no_reference",
               positions("<float_array id=\"g-arr\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>",
                         "<accessor source=\"g-arr\" count=\"3\" stride=\"3\">" + kXyz + "</accessor>"),
               kOneTriangle, "source='g-arr' is not a reference into the file ('#id')"}),
    [](const auto& param) { return std::string(param.param.name); });

}  // namespace collada_reader_test
}  // namespace weldcell::geometry
