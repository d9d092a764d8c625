// CellPerception: the capture -> register pipeline the GUI and the CLI share.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "common/Units.hpp"
#include "perception/ModelCloud.hpp"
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

/// The demo cell with two clamps set on the bench beside the part, inside the crop, captured
/// with the workpiece displaced (noise seeded); the crop's bottom 5 cm into the bench.
struct CropIntoTheBench {
  std::optional<project::CellModel> model;
  std::vector<perception::PointCloud> clouds;
  geometry::Pose T_real = geometry::Pose::Identity();
  perception::RegistrationSettings settings;
};

CropIntoTheBench cropIntoTheBench() {
  CropIntoTheBench c;
  auto model = project::loadCellModel(demoCellFile());
  EXPECT_TRUE(model.ok()) << model.error().message;
  if (!model) return c;
  c.model = std::move(*model);
  project::Cell& cell = c.model->cell;
  c.T_real = project::offsetPartPose(cell.workpiece.T_world_part, {0.12, -0.05, 0.0}, units::degToRad(2.0));
  geometry::TriangleMesh real = c.model->workpiece;
  real.transform(c.T_real);
  const Eigen::AlignedBox3d part = real.bounds();
  const double top = cell.workbench.T_world_top().translation().z();
  for (const double side : {-1.0, 1.0}) {  // clamps 0.12 x 0.12 x 0.15 m, 0.1 m beside the part's ends
    project::Fixture f;
    f.name = side < 0 ? "clamp_moved_in_a" : "clamp_moved_in_b";
    f.boxSize = {0.12, 0.12, 0.15};
    f.T_world_fixture.translation() =
        Eigen::Vector3d(side < 0 ? part.min().x() - 0.1 : part.max().x() + 0.1, part.center().y(), top + 0.075);
    cell.fixtures.push_back(f);
  }
  project::CellCaptureOptions o;
  o.T_world_part_real = c.T_real;
  o.seed = 3;
  auto clouds = project::captureCell(*c.model, o);
  EXPECT_TRUE(clouds.ok()) << clouds.error().message;
  if (clouds) c.clouds = std::move(*clouds);
  c.settings = project::cellRegistrationSettings(*c.model);
  c.settings.crop->box.min().z() -= 0.055;  // the default is 5 mm over the bench top
  return c;
}

TEST(CellPerceptionTest, ACropIntoTheBenchWithClampsInItStillFindsThePart) {
  const CropIntoTheBench c = cropIntoTheBench();
  ASSERT_TRUE(c.model && !c.clouds.empty());
  // The bench top known from the cell (as the CLI and the GUI set it with a project).
  const auto model = perception::makeModelCloud(c.model->workpiece);
  ASSERT_TRUE(model.ok());
  auto r = perception::registerModel(*model, c.clouds, c.settings);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->converged) << r->message;
  ASSERT_TRUE(r->supportPlane.has_value()) << r->supportPlaneNote;
  EXPECT_GT(r->supportPlanePoints, 1000u) << r->supportPlaneNote;
  EXPECT_NEAR(r->supportPlane->offset, c.model->cell.workbench.T_world_top().translation().z(), 1e-9);
  const auto e = geometry::poseError(r->T_scene_model, c.T_real);
  EXPECT_LT(e.translation, 0.003) << r->message;
  EXPECT_LT(e.rotation, units::degToRad(0.5)) << r->message;

  // Searched as without a project: the demo bench (1.2 x 0.8 m) is narrower than the K joint's
  // footprint (1.86 m across), so RANSAC's plane is not taken for the support (a part's own
  // face could be that wide) and stays; the verdict must still be honest.
  perception::RegistrationSettings found = c.settings;
  found.supportPlane.known.reset();
  r = perception::registerModel(*model, c.clouds, found);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->supportPlane.has_value());
  EXPECT_NE(r->supportPlaneNote.find("not wider than the part"), std::string::npos) << r->supportPlaneNote;
  if (r->converged) {
    const auto f = geometry::poseError(r->T_scene_model, c.T_real);
    EXPECT_LT(f.translation, 0.015) << r->message;
    EXPECT_LT(f.rotation, units::degToRad(3.0)) << r->message;
  }
}

TEST(CellPerceptionTest, WithoutRemovingTheBenchAWrongPoseIsNeverCalledConverged) {
  const CropIntoTheBench c = cropIntoTheBench();
  ASSERT_TRUE(c.model && !c.clouds.empty());
  perception::RegistrationSettings s = c.settings;
  s.supportPlane.enabled = false;  // the bench fills the crop
  auto r = perception::registerModel(*perception::makeModelCloud(c.model->workpiece), c.clouds, s);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->supportPlane.has_value());
  const auto e = geometry::poseError(r->T_scene_model, c.T_real);
  if (r->converged) {
    EXPECT_LT(e.translation, 0.015) << r->message;
    EXPECT_LT(e.rotation, units::degToRad(3.0)) << r->message;
  } else {
    // the verdict names the test that failed and by how much
    EXPECT_NE(r->message.find("needed"), std::string::npos) << r->message;
  }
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
