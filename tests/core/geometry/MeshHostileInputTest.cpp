// Hostile mesh files: each is refused by WeldCell's own readers with one error naming the file
// and the problem. The files are made here, in a temporary folder. The COLLADA ones are the
// inputs that broke assimp 5.2 (kept as they were found: most fail early in WeldCell's reader;
// ColladaReaderTest's ColladaDefect puts each defect into a sound, placed mesh).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>

#include "TestData.hpp"
#include "geometry/MeshIO.hpp"

namespace weldcell::geometry {
namespace {

struct Hostile {
  const char* name;      ///< file name (its extension chooses the reader)
  std::string content;
  const char* expected;  ///< fragment of the error
};

std::string binaryStl(std::uint32_t announced, std::uint32_t written, float value = 0.5f) {
  std::string s(80, '\0');
  s.append(reinterpret_cast<const char*>(&announced), 4);
  for (std::uint32_t i = 0; i < written; ++i) {
    const float f[12] = {0, 0, 1, 0, 0, 0, value, 0, 0, 0, value, 0};
    s.append(reinterpret_cast<const char*>(f), sizeof f);
    s.append(2, '\0');
  }
  return s;
}

std::string asciiStl(const std::string& vertex) {
  return "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex " + vertex +
         "\nendloop\nendfacet\nendsolid t\n";
}

std::string binaryPly(int vertices, int facesAnnounced, int bytesOfData) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(facesAnnounced) + "\nproperty list uchar int vertex_indices\nend_header\n";
  s.append(static_cast<std::size_t>(bytesOfData), '\0');
  return s;
}

/// A binary PLY tetrahedron-like mesh over 4 vertices with the given faces.
std::string binaryPlyFaces(const std::vector<std::vector<int>>& faces) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face " + std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  s.append(reinterpret_cast<const char*>(v), sizeof v);
  for (const auto& f : faces) {
    s.push_back(static_cast<char>(f.size()));
    for (int i : f) s.append(reinterpret_cast<const char*>(&i), 4);
  }
  return s;
}

const std::string asciiTetraHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

class MeshHostileInput : public ::testing::TestWithParam<Hostile> {};

TEST_P(MeshHostileInput, IsOneClearErrorNamingTheFile) {
  test::TempDir dir;
  const auto path = dir / GetParam().name;
  std::ofstream(path, std::ios::binary) << GetParam().content;
  const auto r = loadMesh(path);
  ASSERT_FALSE(r.ok()) << GetParam().name << " was accepted";
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind(path.string() + ": ", 0), 0u) << m;
  EXPECT_NE(m.find(GetParam().expected), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    MeshIO, MeshHostileInput,
    ::testing::Values(
        Hostile{"empty.stl", "", "empty file (0 bytes), not a mesh"},
        Hostile{"short.stl", std::string(40, '\x07'), "truncated STL: 40 bytes"},
        Hostile{"truncated.stl", binaryStl(100, 3), "truncated binary STL: the header announces 100 triangles"},
        Hostile{"huge-count.stl", binaryStl(4'000'000'000u, 1), "4000000000 triangles, more than the limit"},
        Hostile{"absurd.stl", binaryStl(2, 2, 1e12f), "absurd magnitude"},
        Hostile{"nan.stl", binaryStl(1, 1, std::numeric_limits<float>::quiet_NaN()), "not finite (NaN or Inf)"},
        Hostile{"inf.stl", asciiStl("0 inf 0"), "not finite"},
        Hostile{"binary-in-ascii.stl", "solid x\n" + std::string(200, '\0'), "holds binary data"},
        Hostile{"truncated.ply", binaryPly(1000, 10, 64), "truncated binary PLY"},
        Hostile{"huge.ply", binaryPly(1, 2'000'000'000, 0), "more than the limit"},
        Hostile{"no-end.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "no 'end_header'"},
        Hostile{"bad-count.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "not a non-negative integer"},
        Hostile{"bad-keyword.ply", "ply\nformat ascii 1.0\nbogus\nend_header\n", "unknown keyword 'bogus'"},
        Hostile{"not.ply", "solid x\nendsolid\n", "not a PLY file"},
        // found by fuzz_mesh: a face element without properties made assimp 5.2 leak
        Hostile{"face-without-properties.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                "malformed PLY header: element 'face' announces 1 item but has no property"},
        // found by fuzz_mesh: faces over vertices without z made assimp 5.2 abort (ai_assert)
        Hostile{"no-z.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float r\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                "PLY vertices have no property 'z'"},
        // found by fuzz_mesh: a non-ASCII byte as a coordinate made assimp 5.2 leak
        Hostile{"non-text.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 \xcb\n0 1 0\n3 0 1 2\n",
                "malformed ASCII PLY: vertex 1 holds '\xcb', which is not a number (offset 164)"},
        // found by fuzz_mesh: an ASCII body that ends early made assimp 5.2 leak
        Hostile{"short-body.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1\n",
                "truncated PLY: the body ends in vertex 2 of 3"},
        Hostile{"word-in-body.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 .ply\n0 1 0\n3 0 1 2\n",
                "vertex 1 holds '.ply', which is not a number"},
        // found by fuzz_mesh (../shared/data/fuzz-found/fuzz_mesh-leak-1.ply): a corrupted element
        // line, no face element, made assimp 5.2 leak
        Hostile{"corrupted-element-line.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float r\n"
                "element fa\xba\xba" "ce 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                "PLY has no faces"},
        Hostile{"vertices-only.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "end_header\n0 0 0\n1 0 0\n0 1 0\n",
                "PLY has no faces (a point cloud? load it as a cloud, not as a mesh)"},
        Hostile{"faces-without-index-list.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty uchar flags\nend_header\n0 0 0\n1 0 0\n0 1 0\n3\n",
                "PLY faces have no 'vertex_indices' list"},
        Hostile{"negative-face-list-count.ply", asciiTetraHeader + "3 0 2 1\n-1 0 1 3\n", "face 1 has a list count of -1"},
        // found by fuzz_mesh: a face with no index made assimp 5.2 abort (ai_assert in its triangulation)
        Hostile{"face-without-indices.ply", binaryPlyFaces({{}, {0, 2, 1}}), "face 0 has 0 vertex indices (a face needs at least 3)"},
        Hostile{"two-index-face.ply", asciiTetraHeader + "3 0 2 1\n2 0 1\n", "face 1 has 2 vertex indices"},
        Hostile{"index-out-of-range.ply", binaryPlyFaces({{0, 2, 1}, {0, 1, 4}}), "face 1 names vertex 4, the file has 4"},
        // found by fuzz_mesh: a negative count of a list in a vertex element (no faces) made
        // assimp 5.2 allocate 32 GB
        Hostile{"negative-list-count.ply",
                std::string("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty uchar blue\n"
                            "property list short int vertex_indices\nend_header\n") +
                    std::string("\x01\x03\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x02\xff\xff", 18),
                "PLY has no faces"},
        Hostile{"negative-index.ply", asciiTetraHeader + "3 0 2 1\n3 0 -1 3\n", "face 1 names vertex -1"},
        Hostile{"face-list-cut-short.ply", binaryPlyFaces({{0, 2, 1}, {0, 1, 3}}).substr(0, 230),
                "truncated PLY: the body ends in face 1 of 2"},
        Hostile{"binary.obj", std::string("v 0 0 0\n\0\0\0\x01", 12), "not a text OBJ file"},
        Hostile{"inf.obj", "v 0 0 0\nv 1 0 0\nv 1e999 1 0\nf 1 2 3\n", "not finite"},
        Hostile{"absurd.obj", "v 0 0 0\nv 1 0 0\nv 0 1e30 0\nf 1 2 3\n", "absurd magnitude"},
        Hostile{"bad-index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n", "malformed OBJ: line 4 names vertex '99', the file has 3"},
        // found by fuzz_mesh: an index out of range in the second object made assimp 5.2 leak the first
        Hostile{"bad-index-second-object.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\no a\nf 1 2 3\no b\nf 1 8 3\n",
                "line 7 names vertex '8', the file has 3"},
        Hostile{"bad-relative-index.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", "line 3 names vertex '-3', the file has 2 before it"},
        Hostile{"bad-normal-index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n",
                "line 5 names normal '2', the file has 1"},
        // found by fuzz_mesh: a vertex of two values, then two objects, made assimp 5.2 leak
        Hostile{"short-vertex.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\no b\nf 1 3 4\n", "line 2: 'v' with 2 values"},
        Hostile{"word-vertex.obj", "v 0 0 0\nv 1 0 x\nv 0 1 0\nf 1 2 3\n", "line 2: 'x' is not a number"},
        // found by fuzz_mesh: "f2 8 4" is a face to assimp 5.2 (index 8 out of range: a leak)
        Hostile{"glued-statement.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\nf2  8 3\n", "line 6: unknown statement 'f2'"},
        Hostile{"free-form.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\ncstype bspline\nf 1 2 3\n",
                "line 4: free-form geometry ('cstype') is not supported"},
        Hostile{"four-part-corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", "line 4: '1/1/1/1' has more than 3 indices"},
        Hostile{"two-corner-face.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face with 2 vertices"},
        Hostile{"facet-of-four.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                "vertex 0 1 0\nendloop\nendfacet\nendsolid q\n", "malformed ASCII STL: line 7: a facet with more than 3 vertices"},
        Hostile{"ascii-stl-ends-in-facet.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
                "truncated ASCII STL: the file ends inside a facet"},
        Hostile{"ascii-stl-word.stl", asciiStl("0 1 zero"), "line 6: 'zero' is not a number"},
        Hostile{"late-nul.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\0v 0 0 1\n", 41), "not a text OBJ file"},
        Hostile{"zero-index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "names vertex '0'"},
        // COLLADA
        Hostile{"not-collada.dae", "<?xml version=\"1.0\"?><X3D/>", "not a COLLADA file"},
        Hostile{"truncated.dae", "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geo",
                "malformed COLLADA: not well-formed XML: line 1: Error=XML_ERROR_PARSING_ELEMENT"},
        // found by fuzz_mesh: a control character inside <p> made assimp 5.2 loop, growing memory
        Hostile{"control-char.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry><mesh>"
                "<triangles count=\"1\"><p>0 1\x1e" "2</p></triangles></mesh></geometry></library_geometries></COLLADA>",
                "not well-formed XML (a control character): line 1: byte 0x1e at offset 109"},
        Hostile{"letter-in-p.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry><mesh>"
                "<triangles count=\"1\"><p>0 1 \xe0x2</p></triangles></mesh></geometry></library_geometries></COLLADA>",
                "line 1: <mesh>: primitives without <vertices> (no positions)"},
        // found by fuzz_mesh: a scene reference to no scene made assimp 5.2 leak
        Hostile{"no-scene.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">"
                "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#t\"/></scene></COLLADA>",
                "line 1: <instance_visual_scene>: url='#t' names no element of the file"},
        // found by fuzz_mesh: an accessor reading past its array made assimp 5.2 crash (SEGV)
        Hostile{"accessor-past-array.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<source id=\"pos\"><float_array id=\"pa\" count=\"00\">0 0 0 1 0 0 0 1 0</float_array><technique_common>"
                "<accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
                "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source></mesh></geometry></library_geometries></COLLADA>",
                "no visual scene (nothing placed in it)"},
        Hostile{"array-shorter-than-count.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<source id=\"pos\"><float_array id=\"pa\" count=\"9\">0 0 0 1</float_array></source></mesh></geometry>"
                "</library_geometries></COLLADA>",
                "no visual scene (nothing placed in it)"},
        // found by fuzz_mesh: non-ASCII bytes inside a <matrix> made assimp 5.2 leak
        Hostile{"bytes-in-matrix.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
                "<matrix sid=\"t\">1 0 0 0 0 1 0 0 0 0 1 0.\xff\xff" "5 0 0 0 1</matrix></node></visual_scene></library_visual_scenes>"
                "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>",
                "<matrix sid=\"t\">: value 11, '0.\\xff\\xff5', is not a number"},
        // found by fuzz_mesh: a <matrix> of 15 values made assimp 5.2 throw on the 16th and leak
        Hostile{"short-matrix.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
                "<matrix sid=\"t\">1 0 0 0.08  10 0 0 0 0 1 -1.32 0 0 0 1</matrix></node></visual_scene></library_visual_scenes>"
                "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>",
                "<matrix sid=\"t\">: holds 15 values, 16 needed"},
        // found by fuzz_mesh (the first hour-long run, on a third-party mesh): "..903862" in a
        // <matrix> made assimp 5.2 throw and leak
        Hostile{"dots-in-matrix.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
                "<matrix sid=\"t\">1 0 0 0.08 0 1 0 0 0 0 1 ..903862 0 0 0 1</matrix></node></visual_scene></library_visual_scenes>"
                "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>",
                "<matrix sid=\"t\">: value 11, '..903862', is not a number"},
        Hostile{"empty-float.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_effects><effect id=\"e\"><profile_COMMON>"
                "<technique sid=\"c\"><phong><shininess><float sid=\"s\"/></shininess></phong></technique></profile_COMMON>"
                "</effect></library_effects></COLLADA>",
                "no visual scene (nothing placed in it)"},
        Hostile{"three-value-effect-colour.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_effects><effect id=\"e\"><profile_COMMON>"
                "<technique sid=\"c\"><phong><diffuse><color>0.5 0.5 0.5</color></diffuse></phong></technique></profile_COMMON>"
                "</effect></library_effects></COLLADA>",
                "no visual scene (nothing placed in it)"},
        // found by fuzz_mesh: a <p> with fewer indices than its count and inputs made assimp 5.2 leak
        Hostile{"short-index-list.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<triangles count=\"2\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/>"
                "<input semantic=\"NORMAL\" source=\"#g\" offset=\"1\"/><p>0 0 1 0 2 0 0 0 2 0 3</p></triangles>"
                "</mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        // found by fuzz_mesh: an index beyond its source made assimp 5.2 leak
        Hostile{"index-beyond-source.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<source id=\"pos\"><float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common>"
                "<accessor source=\"#pa\" count=\"3\" stride=\"3\"/></technique_common></source>"
                "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#pos\"/></vertices>"
                "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 3</p></triangles>"
                "</mesh></geometry></library_geometries></COLLADA>",
                "line 1: <p>: corner 2 names vertex 3, beyond the 3 positions of the mesh"},
        Hostile{"polylist-vcount-mismatch.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<polylist count=\"2\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/><vcount>3 4</vcount>"
                "<p>0 1 2 0 2 3</p></polylist></mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        // found by fuzz_mesh (the first hour-long run): triangles without a <p> made assimp 5.2 abort
        Hostile{"triangles-without-p.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<triangles count=\"4\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/></triangles>"
                "</mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        Hostile{"polygons-fewer-than-count.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<polygons count=\"3\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/><p>0 1 2</p>"
                "<p>0 2 3</p></polygons></mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        // assimp 5.2 reads the <p> of a <ph> as a polygon, then throws on the <h> (a leak)
        Hostile{"polygons-with-a-hole.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<polygons count=\"2\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/><p>0 1 2</p>"
                "<ph><p>0 1 2 3</p><h>1 2</h></ph></polygons></mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        // found by review: a vcount of 20 digits wraps round in assimp's strtoul10 (read past the list)
        Hostile{"polylist-huge-vcount.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<polylist count=\"2\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/>"
                "<vcount>3 99999999999999999999</vcount><p>0 1 2</p></polylist></mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        Hostile{"polylist-short-vcount.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<polylist count=\"3\"><input semantic=\"VERTEX\" source=\"#g\" offset=\"0\"/><vcount>3 4</vcount>"
                "<p>0 1 2 0 2 3 1</p></polylist></mesh></geometry></library_geometries></COLLADA>",
                "primitives without <vertices> (no positions)"},
        // found by fuzz_mesh: a word in a float_array made assimp 5.2 leak
        Hostile{"word-in-float-array.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<source id=\"pos\"><float_array id=\"pa\" count=\"4\">0 0 14)8.5 1</float_array></source></mesh></geometry>"
                "</library_geometries></COLLADA>",
                "no visual scene (nothing placed in it)"},
        // found by fuzz_mesh: an <instance_geometry> without url made assimp 5.2 leak
        Hostile{"instance-without-url.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">"
                "<node id=\"n\"><instance_geometry urd=\"#g\"/></node></visual_scene></library_visual_scenes>"
                "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>",
                "line 1: <instance_geometry>: no url attribute (what it refers to)"},
        // found by fuzz_mesh: a scene url that is no '#id' reference made assimp 5.2 leak
        Hostile{"not-a-reference.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">"
                "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"\xff\xff#s\"/></scene></COLLADA>",
                "<instance_visual_scene>: url='\\xff\\xff#s' is not a reference into the file ('#id')"},
        // found by fuzz_mesh: an <input source> naming no element made assimp 5.2 leak
        Hostile{"dangling-source.dae",
                "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>"
                "<source id=\"pos\"/><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\xeeos\"/></vertices>"
                "</mesh></geometry></library_geometries></COLLADA>",
                "line 1: <input>: source='#p\\xeeos' names no element of the file"}),
    [](const auto& param) {
      std::string n = param.param.name;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(MeshHostileInputTest, ADirectoryAndAFileOverTheLimitAreRefused) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "folder.stl");
  auto r = loadMesh(dir / "folder.stl");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is a directory"), std::string::npos) << r.error().message;
  std::ofstream(dir / "big.stl", std::ios::binary) << binaryStl(20, 20);
  MeshLoadOptions o;
  o.maxFileBytes = 500;
  r = loadMesh(dir / "big.stl", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("1084 bytes, more than the limit of 500 bytes for a mesh"), std::string::npos)
      << r.error().message;
  o = {};
  o.maxTriangles = 10;
  r = loadMesh(dir / "big.stl", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("20 triangles, more than the limit of 10"), std::string::npos) << r.error().message;
}

TEST(MeshHostileInputTest, AValidBinaryStlStillLoads) {
  test::TempDir dir;
  std::ofstream(dir / "ok.stl", std::ios::binary) << binaryStl(1, 1);
  const auto r = loadMesh(dir / "ok.stl");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->triangles.size(), 1u);
}

// Files refused before because assimp 5.2 misread them, read right by WeldCell's own readers.
TEST(MeshHostileInputTest, ACommentAmidPlyPropertiesKeepsTheLaterOnes) {
  // assimp 5.2 ended the vertex's properties at the comment: y and z dropped, a flat mesh
  test::TempDir dir;
  std::ofstream(dir / "comment.ply", std::ios::binary)
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nobj_info scanner 2\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 2\n3 0 1 2\n";
  const auto r = loadMesh(dir / "comment.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->vertices.size(), 3u);
  EXPECT_EQ(r->vertices[2], Eigen::Vector3d(0, 1, 2));
}

TEST(MeshHostileInputTest, AnIndentedObjStatementIsRead) {
  // assimp 5.2 skipped an indented "v" line (and then leaked on the index past its vertices)
  test::TempDir dir;
  std::ofstream(dir / "indented.obj", std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\n   v 0 0 1\n\tf 1 2 4\n";
  const auto r = loadMesh(dir / "indented.obj");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->triangles.size(), 2u);
  EXPECT_EQ(r->bounds().max().z(), 1.0);
}

}  // namespace
}  // namespace weldcell::geometry
