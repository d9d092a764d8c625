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

/// One crop of the tee scan and whether the pipeline must find the tee in it.
struct TeeCrop {
  const char* name;
  Eigen::AlignedBox3d box;
  bool mustConverge;  ///< else: converged within the tolerance, or not converged
};

TEST(RealScan, TeeAtEveryCropIsFoundOrHonestlyNotConverged) {
  // As a new user runs it (weldcell-cli register --model MESH --scene SCAN --crop ...): the CAD
  // mesh as given, the default settings, no initial guess. The placement the file's name
  // states: x 0, y -24 in, 1 in up, yaw 0. A loosely set crop reaching into the table used to
  // return a pose ~60 mm and ~17 deg off, tilted, with 33-36 % inliers, called converged.
  WELDCELL_REQUIRE_SHARED_DATA();
  const auto dir = test::sharedDataDir() / "scans/thillRobot_seam_detection";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent";
  auto mesh = geometry::loadMesh(dir / "ply_images/table_tee/8in10in_tee_01.ply");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  auto scan = loadCloud(dir / "pcd_images/table_tee/table_8in10in_tee_x0y24.pcd");
  ASSERT_TRUE(scan.ok()) << scan.error().message;
  ModelCloudSettings ms;
  ms.voxel = 0.003;  // the CLI's --model-voxel default
  auto model = makeModelCloud(*mesh, ms);
  ASSERT_TRUE(model.ok()) << model.error().message;
  RegistrationSettings s;  // the CLI's defaults with --model
  s.maxTilt = kRestingMaxTilt;
  auto prepared = prepareModel(*model, s);
  ASSERT_TRUE(prepared.ok()) << prepared.error().message;
  // The table top lies at z = -4 mm (-7.5..0 mm); the scan spans x -0.15..0.22, y -0.79..0,
  // z -0.10..0.45 m.
  const auto box = [](double x0, double x1, double y0, double y1, double z0, double z1) {
    return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
  };
  const TeeCrop crops[] = {
      {"tight (the scene config's filter_box)", box(-0.1, 0.5, -0.9, -0.4, 0.0, 0.3), true},
      {"loose, 1 cm into the table", box(-0.1, 0.5, -0.9, -0.4, -0.01, 0.3), true},
      {"loose, 2 cm into the table", box(-0.1, 0.5, -0.9, -0.4, -0.02, 0.3), true},
      {"loose, 12 cm below the table and wider", box(-0.2, 0.3, -0.85, -0.35, -0.12, 0.45), true},
      {"the whole scan: table, clamps and clutter", box(-0.2, 0.3, -0.85, 0.0, -0.15, 0.5), false},
  };
  geometry::Pose truth = geometry::Pose::Identity();
  truth.translation() = Eigen::Vector3d(0.0, -24.0 * 0.0254, 0.0254);
  for (const TeeCrop& c : crops) {
    SCOPED_TRACE(c.name);
    s.crop = CropBox{c.box, geometry::Pose::Identity()};
    auto r = registerModel(*prepared, {*scan}, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const auto e = geometry::poseError(r->T_scene_model, truth);
    if (c.mustConverge) {
      EXPECT_TRUE(r->converged) << r->message;
      EXPECT_GE(r->inlierRatio, s.minInlierRatio);
    }
    if (r->converged) {
      EXPECT_LT(e.translation, 0.015) << r->message;
      EXPECT_LT(e.rotation, units::degToRad(3.0)) << r->message;
    } else {
      EXPECT_NE(r->message.find("needed"), std::string::npos) << "the verdict says which test failed: " << r->message;
    }
  }
}

}  // namespace
}  // namespace weldcell::perception
