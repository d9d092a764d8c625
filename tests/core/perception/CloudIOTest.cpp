#include <gtest/gtest.h>

#include <fstream>

#include "TestData.hpp"
#include "perception/CloudIO.hpp"

namespace weldcell::perception {
namespace {

PointCloud sample() {
  PointCloud c;
  for (int i = 0; i < 100; ++i) {
    const auto f = static_cast<float>(i);
    c.points.emplace_back(0.01f * f, -0.02f * f, 1.0f + 0.001f * f);
    c.normals.push_back(Eigen::Vector3f(1, f, 0).normalized());
  }
  return c;
}

class CloudRoundTrip : public ::testing::TestWithParam<std::pair<const char*, PcdEncoding>> {};

TEST_P(CloudRoundTrip, PointsAndNormalsSurvive) {
  test::TempDir dir;
  const auto path = dir / GetParam().first;
  const PointCloud c = sample();
  ASSERT_TRUE(saveCloud(path, c, GetParam().second).ok());
  auto back = loadCloud(path, "part");
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), c.size());
  EXPECT_EQ(back->frame, "part");
  ASSERT_TRUE(back->hasNormals());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NEAR((back->points[i] - c.points[i]).norm(), 0.0f, 1e-5f);
    EXPECT_NEAR((back->normals[i] - c.normals[i]).norm(), 0.0f, 1e-5f);
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, CloudRoundTrip,
                         ::testing::Values(std::make_pair("a.pcd", PcdEncoding::Ascii),
                                           std::make_pair("b.pcd", PcdEncoding::Binary),
                                           std::make_pair("c.pcd", PcdEncoding::BinaryCompressed),
                                           std::make_pair("d.ply", PcdEncoding::Binary)));

TEST(CloudIO, ColoursSurviveEveryEncoding) {
  // ASCII and binary PCD are read by WeldCell itself, compressed PCD and PLY by PCL: all agree
  test::TempDir dir;
  PointCloud c = sample();
  c.normals.clear();  // saveCloud writes normals or colours
  for (std::size_t i = 0; i < c.size(); ++i)
    c.colors.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i), static_cast<std::uint8_t>(2 * i)});
  for (const auto& [name, enc] : {std::make_pair("a.pcd", PcdEncoding::Ascii), std::make_pair("b.pcd", PcdEncoding::Binary),
                                  std::make_pair("c.pcd", PcdEncoding::BinaryCompressed), std::make_pair("d.ply", PcdEncoding::Binary)}) {
    ASSERT_TRUE(saveCloud(dir / name, c, enc).ok()) << name;
    auto back = loadCloud(dir / name);
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_TRUE(back->hasColors()) << name;
    for (std::size_t i = 0; i < c.size(); ++i) {
      EXPECT_EQ(back->colors[i], c.colors[i]) << name << " point " << i;
      EXPECT_NEAR((back->points[i] - c.points[i]).norm(), 0.0f, 1e-5f) << name;
    }
  }
}

TEST(CloudIO, AsciiPcdFloatRgbAsPclWritesIt) {
  // TYPE F rgb: PCL writes the uint32 of the float's bits (0xFF00FF00: opaque green), older
  // writers the float itself (4.2108e+06 has the bits 0x4A8080E0: r 0x80, g 0x80, b 0xE0)
  test::TempDir dir;
  const auto path = dir / "rgb.pcd";
  std::ofstream(path) << "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                         "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                         "0 0 1 4278255360\n1 0 1 4.2108e+06\n";
  auto c = loadCloud(path);
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_TRUE(c->hasColors());
  EXPECT_EQ(c->colors[0], (std::array<std::uint8_t, 3>{0, 255, 0}));
  EXPECT_EQ(c->colors[1], (std::array<std::uint8_t, 3>{0x80, 0x80, 0xE0}));
}

TEST(CloudIO, AsciiPcdWithIntegerAndMultiValueFieldsLoads) {
  test::TempDir dir;
  const auto path = dir / "fields.pcd";
  std::ofstream(path) << "VERSION 0.7\nFIELDS label x y z hist\nSIZE 2 4 4 4 1\nTYPE U F F F I\nCOUNT 1 1 1 1 3\n"
                         "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                         "7 0.5 -1.25 2 -1 0 1\r\n65535 1e-3 2.5e2 -3 4 5 6\n";
  auto c = loadCloud(path);
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->size(), 2u);
  EXPECT_TRUE(c->points[0].isApprox(Eigen::Vector3f(0.5f, -1.25f, 2.0f)));
  EXPECT_TRUE(c->points[1].isApprox(Eigen::Vector3f(0.001f, 250.0f, -3.0f)));
}

TEST(CloudIO, NaNPointsOfAnOrganizedCloudAreDropped) {
  test::TempDir dir;
  const auto path = dir / "organized.pcd";
  std::ofstream(path) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                         "WIDTH 3\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n"
                         "0 0 1\nnan nan nan\n1 0 1\n0 1 1\nnan nan nan\n1 1 1\n";
  auto c = loadCloud(path);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->size(), 4u);
  EXPECT_EQ(c->sourceWidth, 3u);
  EXPECT_EQ(c->sourceHeight, 2u);
}

TEST(CloudIO, AllNaNCloudIsAnErrorNamingTheFile) {
  test::TempDir dir;
  const auto path = dir / "allnan.pcd";
  std::ofstream(path) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\nnan nan nan\nnan nan nan\n";
  auto c = loadCloud(path);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("allnan.pcd"), std::string::npos);
  EXPECT_NE(c.error().message.find("NaN"), std::string::npos);
}

TEST(CloudIO, EmptyAndForeignFilesAreErrorsNotCrashes) {
  test::TempDir dir;
  std::ofstream(dir / "empty.pcd").close();
  auto e = loadCloud(dir / "empty.pcd");
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("empty.pcd"), std::string::npos);
  EXPECT_NE(e.error().message.find("empty file"), std::string::npos);

  std::ofstream(dir / "junk.pcd") << "\x01\x02 this is not a point cloud";
  auto j = loadCloud(dir / "junk.pcd");
  ASSERT_FALSE(j.ok());
  EXPECT_NE(j.error().message.find("not a PCD"), std::string::npos);

  std::ofstream(dir / "zero.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\n"
                                     "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
  auto z = loadCloud(dir / "zero.pcd");
  ASSERT_FALSE(z.ok());
  EXPECT_NE(z.error().message.find("zero.pcd"), std::string::npos);

  auto m = loadCloud(dir / "missing.pcd");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("no such file"), std::string::npos);
  auto x = loadCloud(dir / "cloud.xyz");
  ASSERT_FALSE(x.ok());
  EXPECT_NE(x.error().message.find("unsupported"), std::string::npos);
}

TEST(CloudIO, WritingAnEmptyCloudIsRefused) {
  test::TempDir dir;
  EXPECT_FALSE(saveCloud(dir / "e.pcd", PointCloud{}).ok());
}

TEST(CloudIO, SavingReplacesTheFileWholeAndLeavesNoTemporary) {
  test::TempDir dir;
  const auto path = dir / "scan.pcd";
  ASSERT_TRUE(saveCloud(path, sample()).ok());
  PointCloud smaller;
  smaller.points = {Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(4, 5, 6)};
  ASSERT_TRUE(saveCloud(path, smaller).ok());
  auto back = loadCloud(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->size(), 2u);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().filename(), "scan.pcd");
  }
  EXPECT_EQ(files, 1);
  const auto failed = saveCloud(dir / "no-such-folder" / "x.pcd", sample());
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message.find("no-such-folder/x.pcd"), std::string::npos) << failed.error().message;
  EXPECT_EQ(loadCloud(path)->size(), 2u);
}

TEST(CloudIO, PclTestCloudsInEveryEncodingLoad) {
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto dir = test::sharedDataDir() / "clouds/PointCloudLibrary_pcl";
  for (const char* name : {"bun0.pcd", "bun4.pcd", "milk.pcd", "noisy_slice_displaced.pcd",
                           "table_scene_mug_stereo_textured.pcd", "cube.ply"}) {
    auto c = loadCloud(dir / name);
    ASSERT_TRUE(c.ok()) << name << ": " << c.error().message;
    EXPECT_GT(c->size(), 0u) << name;
    for (std::size_t i = 0; i < c->size(); i += 101) EXPECT_TRUE(c->points[i].allFinite()) << name;
  }
  auto mug = loadCloud(dir / "table_scene_mug_stereo_textured.pcd");
  EXPECT_EQ(mug->sourceWidth, 640u);
  EXPECT_EQ(mug->sourceHeight, 480u);
  EXPECT_LT(mug->size(), 640u * 480u);  // NaNs dropped
  EXPECT_TRUE(mug->hasColors());
}

}  // namespace
}  // namespace weldcell::perception
