// Real data: a lidar scan of a steel tee on a table (thillRobot/seam_detection), registered to
// the tee's CAD mesh with no initial guess. Skips when ../shared/data is absent.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "perception/CloudIO.hpp"
#include "perception/ModelCloud.hpp"
#include "perception/Registration.hpp"

namespace weldcell::perception {
namespace {

TEST(RealScan, TeeMeshFoundInTheTableScanWithoutAGuess) {
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto dir = test::sharedDataDir() / "scans/thillRobot_seam_detection";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent";
  auto mesh = geometry::loadMesh(dir / "ply_images/table_tee/8in10in_tee_01.ply");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  auto scan = loadCloud(dir / "pcd_images/table_tee/table_8in10in_tee_x0y24.pcd");
  ASSERT_TRUE(scan.ok()) << scan.error().message;
  ModelCloudSettings ms;
  ms.voxel = 0.002;
  auto model = makeModelCloud(*mesh, ms);
  ASSERT_TRUE(model.ok()) << model.error().message;

  RegistrationSettings s;
  s.method = RegistrationMethod::GlobalIcp;
  // The scene config's filter_box [-0.1, 0.5, -0.9, -0.4, 0.0, 0.3].
  s.crop = CropBox{Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.9, 0.0), Eigen::Vector3d(0.5, -0.4, 0.3)),
                   geometry::Pose::Identity()};
  s.voxel = 0.003;
  s.coarseVoxel = 0.008;
  s.inlierDistance = 0.006;
  s.maxCorrespondenceDistance = 0.03;
  s.yawHypotheses = 36;
  auto r = registerModel(*model, {*scan}, s);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->converged) << r->message;
  const Eigen::Vector3d t = r->T_scene_model.translation();
  // README: by its name the tee lies at x = 0, y = -24 in; 1 in up from the table.
  EXPECT_NEAR(t.x(), 0.0, 0.03) << t.transpose();
  EXPECT_NEAR(t.y(), -0.6096, 0.03) << t.transpose();
  EXPECT_NEAR(t.z(), 0.0254, 0.02) << t.transpose();
  const Eigen::Vector3d up = r->T_scene_model.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up.z(), std::cos(units::degToRad(5.0))) << "the tee stands upright";
  EXPECT_GT(r->inlierRatio, 0.5);
}

}  // namespace
}  // namespace weldcell::perception
