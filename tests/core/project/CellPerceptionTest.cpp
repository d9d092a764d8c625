// CellPerception: the capture -> register pipeline the GUI and the CLI share.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "project/CellPerception.hpp"

namespace weldcell::test {
namespace {

TEST(CellPerceptionTest, OffsetPartPoseTurnsAboutWorldZThenMoves) {
  geometry::Pose T = geometry::poseFromXyzRpy({1.0, 0.2, 0.9}, {0.1, 0.0, 0.3});
  const geometry::Pose R = project::offsetPartPose(T, {0.2, -0.1, 0.0}, 0.05);
  EXPECT_TRUE(R.translation().isApprox(Eigen::Vector3d(1.2, 0.1, 0.9)));
  const Eigen::Matrix3d turn = R.linear() * T.linear().transpose();
  EXPECT_NEAR(Eigen::AngleAxisd(turn).angle(), 0.05, 1e-12);
  EXPECT_NEAR(std::abs(Eigen::AngleAxisd(turn).axis().z()), 1.0, 1e-9);
  EXPECT_TRUE(project::offsetPartPose(T, Eigen::Vector3d::Zero(), 0.0).isApprox(T));
}

TEST(CellPerceptionTest, BoxMeshIsClosedAndSized) {
  const auto m = project::boxMesh({0.2, 0.4, 0.6});
  EXPECT_EQ(m.triangleCount(), 12u);
  EXPECT_TRUE(m.isWatertight());
  EXPECT_TRUE(m.bounds().sizes().isApprox(Eigen::Vector3d(0.2, 0.4, 0.6)));
}

TEST(CellPerceptionTest, CaptureSeesTheDisplacedWorkpieceInsideTheCrop) {
  auto model = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(model.ok()) << model.error().message;
  const geometry::Pose T_real = project::offsetPartPose(model->cell.workpiece.T_world_part, {0.1, 0, 0}, 0.0);
  project::CellCaptureOptions o;
  o.T_world_part_real = T_real;
  o.noise = false;
  auto clouds = project::captureCell(*model, o);
  ASSERT_TRUE(clouds.ok()) << clouds.error().message;
  ASSERT_EQ(clouds->size(), model->cell.sensors.size());
  const auto settings = project::cellRegistrationSettings(*model, 0.35);
  ASSERT_TRUE(settings.crop.has_value());
  std::size_t inside = 0, onPart = 0;
  geometry::TriangleMesh real = model->workpiece;
  real.transform(T_real);
  Eigen::AlignedBox3d partBox = real.bounds();
  partBox.extend(partBox.min() - Eigen::Vector3d::Constant(0.005));
  partBox.extend(partBox.max() + Eigen::Vector3d::Constant(0.005));
  for (const auto& c : *clouds) {
    EXPECT_GT(c.size(), 1000u);
    const auto cropped = perception::cropBox(c, *settings.crop);
    inside += cropped.size();
    for (const auto& p : cropped.points) onPart += partBox.contains(p.cast<double>()) ? 1 : 0;
  }
  EXPECT_GT(inside, 1000u);
  EXPECT_GT(static_cast<double>(onPart) / static_cast<double>(inside), 0.5) << "the crop holds mostly the workpiece";
}

TEST(CellPerceptionTest, CellWithoutSensorsIsRefused) {
  auto model = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(model.ok());
  model->cell.sensors.clear();
  auto clouds = project::captureCell(*model, {});
  ASSERT_FALSE(clouds.ok());
  EXPECT_NE(clouds.error().message.find("no sensor"), std::string::npos);
}

TEST(CellPerceptionTest, LiveCaptureWithoutADeviceNamesOpenNI2AndTheSensor) {
  // No OpenNI2 device on a test machine (and a build may have no OpenNI2 at all): an error, never
  // a cloud from nowhere.
  auto model = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(model.ok());
  auto clouds = project::captureCellLive(*model);
  ASSERT_FALSE(clouds.ok());
  EXPECT_NE(clouds.error().message.find("OpenNI2"), std::string::npos) << clouds.error().message;
  EXPECT_NE(clouds.error().message.find(model->cell.sensors.front().name), std::string::npos) << clouds.error().message;
  model->cell.sensors.clear();
  clouds = project::captureCellLive(*model);
  ASSERT_FALSE(clouds.ok());
  EXPECT_NE(clouds.error().message.find("tky-demo.wcell: the cell has no sensor"), std::string::npos)
      << clouds.error().message;
}

}  // namespace
}  // namespace weldcell::test
