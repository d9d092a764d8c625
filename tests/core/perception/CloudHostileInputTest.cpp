// Hostile point-cloud files: each is refused before or after PCL with one error naming the
// file and the problem (Debian 12's PCL 1.13.0 crashes on some of them when unguarded).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>

#include "TestData.hpp"
#include "perception/CloudIO.hpp"

namespace weldcell::perception {
namespace {

struct Hostile {
  const char* name;
  std::string content;
  const char* expected;
};

std::string pcdHeader(const std::string& data, int width, const std::string& fields = "x y z",
                      const std::string& size = "4 4 4", const std::string& type = "F F F",
                      const std::string& count = "1 1 1", const std::string& points = "") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count +
         "\nWIDTH " + std::to_string(width) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         (points.empty() ? std::to_string(width) : points) + "\nDATA " + data + "\n";
}

std::string compressed(std::uint32_t compressedBytes, std::uint32_t uncompressedBytes, std::size_t payload) {
  std::string s = pcdHeader("binary_compressed", 10);
  s.append(reinterpret_cast<const char*>(&compressedBytes), 4);
  s.append(reinterpret_cast<const char*>(&uncompressedBytes), 4);
  s.append(payload, '\x11');
  return s;
}

std::string floats(std::initializer_list<float> values) {
  std::string s;
  for (float f : values) s.append(reinterpret_cast<const char*>(&f), sizeof f);
  return s;
}

class CloudHostileInput : public ::testing::TestWithParam<Hostile> {};

TEST_P(CloudHostileInput, IsOneClearErrorNamingTheFile) {
  test::TempDir dir;
  const auto path = dir / GetParam().name;
  std::ofstream(path, std::ios::binary) << GetParam().content;
  const auto r = loadCloud(path);
  ASSERT_FALSE(r.ok()) << GetParam().name << " was accepted";
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind(path.string() + ": ", 0), 0u) << m;
  EXPECT_NE(m.find(GetParam().expected), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    CloudIO, CloudHostileInput,
    ::testing::Values(
        Hostile{"empty.pcd", "", "empty file (0 bytes)"},
        Hostile{"header-only.pcd", "VERSION 0.7\nFIELDS x y z\n", "no DATA line"},
        Hostile{"truncated.pcd", pcdHeader("binary", 100) + std::string(120, '\0'),
                "truncated binary PCD: 100 points need 1200 bytes of data, the file has 120"},
        Hostile{"huge.pcd", pcdHeader("binary", 2'000'000'000), "more than the limit of 100000000 points"},
        Hostile{"mismatch.pcd", pcdHeader("ascii", 1, "x y z", "4 4"), "differ in length"},
        Hostile{"bad-size.pcd", pcdHeader("ascii", 1, "x y z", "4 4 3"), "SIZE 3"},
        Hostile{"bad-type.pcd", pcdHeader("ascii", 1, "x y z", "4 4 4", "F F Q"), "TYPE 'Q'"},
        Hostile{"no-xyz.pcd", pcdHeader("ascii", 1, "a b c") + "1 2 3\n", "no x, y, z fields"},
        Hostile{"points.pcd", pcdHeader("ascii", 2, "x y z", "4 4 4", "F F F", "1 1 1", "7") + "1 2 3\n",
                "POINTS 7 differs from WIDTH x HEIGHT = 2"},
        Hostile{"bad-data.pcd", pcdHeader("zip", 1), "unknown DATA 'zip'"},
        Hostile{"compressed-size.pcd", compressed(40, 999, 40), "uncompressed size 999"},
        Hostile{"compressed-cut.pcd", compressed(4000, 120, 40), "truncated compressed PCD"},
        Hostile{"compressed-none.pcd", pcdHeader("binary_compressed", 10) + "abc", "no size fields"},
        Hostile{"inf.pcd", pcdHeader("binary", 2) + floats({0, 0, 0, std::numeric_limits<float>::infinity(), 0, 0}),
                "point 1 has an infinite coordinate"},
        Hostile{"absurd.pcd", pcdHeader("ascii", 2) + "0 0 0\n0 3e9 0\n", "absurd magnitude"},
        Hostile{"ascii-cut.pcd", pcdHeader("ascii", 3) + "0 0 0\n1 1 1\n2 2\n",
                "truncated PCD: the ASCII data ends in point 3 of 3"},
        Hostile{"ascii-word.pcd", pcdHeader("ascii", 2) + "0 0 0\n1 COLUMNS15990 1\n",
                "malformed PCD: point 2 has 'COLUMNS15990' for field 'y', not a number"},
        Hostile{"allnan.pcd", pcdHeader("ascii", 1) + "nan nan nan\n", "NaN"},
        Hostile{"empty.ply", "", "empty file (0 bytes)"},
        Hostile{"novertex.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nend_header\n",
                "holds no points"},
        Hostile{"truncated.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 50\nproperty float x\nproperty float y\n"
                "property float z\nend_header\n" + std::string(30, '\0'),
                "truncated binary PLY"},
        Hostile{"huge.ply", "ply\nformat ascii 1.0\nelement vertex 900000000000\nproperty float x\nend_header\n",
                "more than the limit"},
        // found by fuzz_cloud: a list property of the vertices made PCL 1.13 abort on an assert
        Hostile{"vertex-list.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                "property list uchar int vertex_indices\nend_header\n0 0 0 3 0 1 2\n",
                "PLY vertices have a list property 'vertex_indices'"},
        Hostile{"junk.ply", "\x7f\x45LF junk", "not a PLY file"}),
    [](const auto& param) {
      std::string n = param.param.name;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(CloudHostileInputTest, ADirectoryIsRefused) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "folder.pcd");
  const auto r = loadCloud(dir / "folder.pcd");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is a directory"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace weldcell::perception
