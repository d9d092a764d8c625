// The own mesh readers at their edges: the work a hostile file can cause is bounded (ear
// clipping, the weld, what a PLY header announces), numbers beyond double's range, and the
// files the first readers refused or cut short (a binary STL headed "solid" with bytes after
// its triangles, an OBJ ending in a continued line).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "TestData.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry {
namespace mesh_reader_limits_test {

/// A star of `n` corners (n even) in the z = 0 plane, radii alternating 1 and 0.5: concave at
/// every other corner.
std::vector<Eigen::Vector3d> star(std::size_t n) {
  std::vector<Eigen::Vector3d> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n), r = i % 2 == 0 ? 1.0 : 0.5;
    v.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  return v;
}

double shoelace(const std::vector<Eigen::Vector3d>& v) {
  double s = 0;
  for (std::size_t i = 0; i < v.size(); ++i) s += v[i].x() * v[(i + 1) % v.size()].y() - v[(i + 1) % v.size()].x() * v[i].y();
  return 0.5 * s;
}

TEST(MeshReaderLimits, AConcaveStarIsTriangulatedToItsArea) {
  for (const std::size_t n : {8u, 64u, 1024u}) {
    const auto v = star(n);
    std::vector<int> polygon(n);
    for (std::size_t i = 0; i < n; ++i) polygon[i] = static_cast<int>(i);
    std::vector<Eigen::Vector3i> out;
    detail::EarClipBudget budget;
    ASSERT_EQ(detail::triangulatePolygon(v, polygon, out, budget), detail::Triangulation::Done) << n;
    ASSERT_EQ(out.size(), n - 2) << n;
    double area = 0;
    for (const auto& t : out) {
      const Eigen::Vector3d c = (v[static_cast<std::size_t>(t[1])] - v[static_cast<std::size_t>(t[0])])
                                    .cross(v[static_cast<std::size_t>(t[2])] - v[static_cast<std::size_t>(t[0])]);
      EXPECT_GT(c.z(), 0) << "every triangle keeps the star's orientation (none folds over)";
      area += 0.5 * c.z();
    }
    EXPECT_NEAR(area, shoelace(v), 1e-9) << n << " corners: the triangles cover the star exactly";
  }
}

TEST(MeshReaderLimits, ConcaveFacesBeyondTheFilesBudgetAreRefused) {
  // fuzz_mesh's worst case, found by review: one star of 1024 corners, its face repeated; each
  // face costs ~10^6 ear-clipping steps, and 195 such faces fit in 1 MB
  test::TempDir dir;
  const auto path = dir / "stars.obj";
  std::ostringstream s;
  for (const auto& p : star(1024)) s << "v " << p.x() << ' ' << p.y() << " 0\n";
  std::string face = "f";
  for (int i = 1; i <= 1024; ++i) face += " " + std::to_string(i);
  for (int k = 0; k < 400; ++k) s << face << '\n';
  test::writeText(path, s.str());
  const auto m = loadMesh(path);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find(path.string() + ": OBJ line "), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("a concave face of 1024 corners, over the work"), std::string::npos) << m.error().message;
  // a few such faces are fine
  std::ostringstream few;
  for (const auto& p : star(1024)) few << "v " << p.x() << ' ' << p.y() << " 0\n";
  for (int k = 0; k < 3; ++k) few << face << '\n';
  test::writeText(path, few.str());
  const auto ok = loadMesh(path);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->triangleCount(), 3u * 1022u);
}

TEST(MeshReaderLimits, ValuesBelowDoublesRangeReadAsZeroAboveItAreRefused) {
  test::TempDir dir;
  const std::pair<const char*, std::string> files[] = {
      {"tiny.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 1e-400 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"},
      {"tiny.obj", "v 1e-400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"tiny.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n1e-400 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"}};
  for (const auto& [name, text] : files) {
    const auto path = dir / name;
    test::writeText(path, text);
    const auto m = loadMesh(path);
    ASSERT_TRUE(m.ok()) << name << ": " << m.error().message;
    EXPECT_EQ(m->vertices[0], Eigen::Vector3d::Zero()) << name;
    std::string huge = text;
    huge.replace(huge.find("1e-400"), 6, "1e+400");
    test::writeText(path, huge);
    const auto refused = loadMesh(path);
    ASSERT_FALSE(refused.ok()) << name;
    EXPECT_NE(refused.error().message.find("not finite"), std::string::npos) << name << ": " << refused.error().message;
  }
}

TEST(MeshReaderLimits, APlyHeaderAnnouncingMillionsOfVerticesOverATinyBodyIsTruncated) {
  // read value by value: what is reserved is bounded by the body, not by the header's counts
  test::TempDir dir;
  const auto path = dir / "announces.ply";
  test::writeText(path, "ply\nformat ascii 1.0\nelement vertex 6000000\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n");
  const auto m = loadMesh(path);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("truncated PLY: the body ends in vertex 1 of 6000000"), std::string::npos) << m.error().message;
}

std::string binaryStl(const std::string& header80, const std::vector<std::array<float, 9>>& triangles) {
  std::string s = header80;
  s.resize(80, ' ');
  const auto n = static_cast<std::uint32_t>(triangles.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 1};
    s.append(reinterpret_cast<const char*>(normal), sizeof normal);
    s.append(reinterpret_cast<const char*>(t.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

TEST(MeshReaderLimits, ABinaryStlHeadedSolidWithBytesAfterItsTrianglesLoads) {
  test::TempDir dir;
  const auto path = dir / "solid-header.stl";
  const std::vector<std::array<float, 9>> tris{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};
  test::writeText(path, binaryStl("solid exported by a CAD system", tris) + "trailing bytes");
  const auto m = loadMesh(path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 2u);
  EXPECT_EQ(m->vertices.size(), 4u) << "the shared corners welded";
  // ASCII with a NUL byte: still an error naming the offset
  test::writeText(path, std::string("solid t\nfacet normal 0 0 1\n\0outer loop\n", 38));
  const auto bad = loadMesh(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("holds binary data at offset 27"), std::string::npos) << bad.error().message;
}

TEST(MeshReaderLimits, AnObjEndingInAContinuedLineKeepsItsLastStatement) {
  test::TempDir dir;
  const auto path = dir / "continued.obj";
  test::writeText(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 \\\n3 \\");
  const auto m = loadMesh(path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangleCount(), 2u);
}

TEST(MeshReaderLimits, APlusBeforeAMinusIsNotANumber) {
  test::TempDir dir;
  const auto path = dir / "signs.obj";
  test::writeText(path, "v +-1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto m = loadMesh(path);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("line 1: '+-1' is not a number"), std::string::npos) << m.error().message;
}

}  // namespace mesh_reader_limits_test
}  // namespace weldcell::geometry
