#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "PerceptionTestScenes.hpp"
#include "perception/Preprocess.hpp"

namespace weldcell::perception {
namespace {

TEST(Preprocess, CropBoxWorksInTheWorkFrame) {
  PointCloud c;
  for (int i = -10; i <= 10; ++i) c.points.emplace_back(0.1f * static_cast<float>(i), 0.0f, 0.0f);
  CropBox crop;
  crop.box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.05, -0.1, -0.1), Eigen::Vector3d(0.25, 0.1, 0.1));
  crop.T_world_work.translation() = Eigen::Vector3d(0.5, 0, 0);  // box covers world x in [0.45, 0.75]
  const PointCloud k = cropBox(c, crop);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_NEAR(k.points[0].x(), 0.5f, 1e-6f);
  EXPECT_NEAR(k.points[2].x(), 0.7f, 1e-6f);
}

TEST(Preprocess, VoxelGridKeepsOnePointPerCell) {
  PointCloud c;
  for (int i = 0; i < 1000; ++i) c.points.emplace_back(0.001f * static_cast<float>(i % 10), 0.0f, 0.001f * static_cast<float>(i / 100));
  const PointCloud v = voxelGrid(c, 0.005);
  EXPECT_EQ(v.size(), 4u);  // x in 2 cells, z in 2 cells
}

TEST(Preprocess, VoxelGridAveragesEachCellInTheOrderOfItsFirstPoint) {
  // Far more cells than the table starts with (it grows), each holding one point but cell 0,
  // which holds the first and the last: the output follows the first points, cell 0 averaged.
  std::mt19937_64 rng(4);
  std::uniform_int_distribution<int> u(-500, 500);
  PointCloud c;
  std::set<std::tuple<int, int, int>> used;
  while (c.size() < 5000) {
    const int x = u(rng), y = u(rng), z = u(rng);
    if (!used.insert({x, y, z}).second || (x == 0 && y == 0 && z == 0)) continue;
    c.points.emplace_back(0.01f * static_cast<float>(x) + 0.002f, 0.01f * static_cast<float>(y) + 0.002f,
                          0.01f * static_cast<float>(z) + 0.002f);
  }
  c.points.front() = Eigen::Vector3f(0.002f, 0.002f, 0.002f);
  c.points.emplace_back(0.006f, 0.006f, 0.006f);  // cell 0 again
  const PointCloud v = voxelGrid(c, 0.01);
  ASSERT_EQ(v.size(), 5000u);
  EXPECT_TRUE(v.points.front().isApprox(Eigen::Vector3f(0.004f, 0.004f, 0.004f), 1e-5f));
  for (std::size_t i = 1; i < v.size(); ++i) ASSERT_TRUE(v.points[i].isApprox(c.points[i], 1e-6f)) << i;
}

TEST(Preprocess, NormalsOfAPlaneAreItsNormal) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) pts.emplace_back(0.002f * static_cast<float>(i), 0.002f * static_cast<float>(j), 0.5f);
  const auto n = estimateNormals(pts, pts, 0.006);
  for (std::size_t i = 0; i < n.size(); i += 37) EXPECT_NEAR(std::abs(n[i].z()), 1.0f, 1e-4f);
}

TEST(Preprocess, DonRemovesAnInjectedPlaneAndOutliersButKeepsTheJoint) {
  // The part's clean capture plus a large flat plate (the noise plane) and scattered outliers.
  PointCloud scene;
  for (auto& c : scenes::capture(scenes::nominalPose(), 3, NoiseModel::Type::None, false)) scene.append(c);
  scene = cropBox(scene, scenes::benchCrop());  // the part only
  const std::size_t partPoints = scene.size();
  ASSERT_GT(partPoints, 5000u);
  PointCloud plate;
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 150; ++j) plate.points.emplace_back(-0.6f + 0.004f * static_cast<float>(i), 0.4f + 0.004f * static_cast<float>(j), 1.3f);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  PointCloud outliers;
  for (int i = 0; i < 300; ++i) outliers.points.emplace_back(u(rng), u(rng), 1.75f + u(rng));
  PointCloud all = scene;
  all.append(plate);
  all.append(outliers);
  const PointCloud q = voxelGrid(all, 0.004);
  DonSettings s;  // paper: r1 5 mm, r2 50 mm, 0.1
  s.r1 = 0.01;    // noise-free 1.5 m capture: ~4 mm pixels, so a 10 mm small scale
  auto don = differenceOfNormals(q, all, s);
  ASSERT_TRUE(don.ok()) << don.error().message;
  std::size_t onPlate = 0, isolated = 0, onPart = 0;
  for (const auto& p : don->kept.points) {
    if (std::abs(p.z() - 1.3f) < 1e-4f && p.y() > 0.45f && p.x() > -0.55f && p.x() < 0.55f && p.y() < 0.95f) ++onPlate;
    else if (p.z() > 1.24f) ++isolated;
    else ++onPart;
  }
  const std::size_t plateVoxels = 300 * 150;
  EXPECT_LT(onPlate, plateVoxels / 100) << "the plane interior must go";
  EXPECT_LT(isolated, 200u) << "isolated outliers must go";
  EXPECT_GT(onPart, 200u) << "edges and curved parts of the joint stay";
  EXPECT_GT(don->removedSparse, 250u);
}

TEST(Preprocess, DonRejectsBadRadii) {
  PointCloud c;
  c.points.emplace_back(0, 0, 0);
  DonSettings s;
  s.r1 = 0.05;
  s.r2 = 0.01;
  auto r = differenceOfNormals(c, c, s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("r1 < r2"), std::string::npos);
  EXPECT_FALSE(differenceOfNormals(PointCloud{}, PointCloud{}, DonSettings{}).ok());
}

}  // namespace
}  // namespace weldcell::perception
