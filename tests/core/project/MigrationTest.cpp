// Version 1 project files (poses as [x, y, z, roll, pitch, yaw] in mm and degrees) migrate.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

const std::filesystem::path kV1 = sourceDir() / "tests/core/project/data/v1-cell.wcell";

TEST(MigrationTest, Version1FixtureLoadsWithEveryValueConverted) {
  auto r = project::loadProject(kV1);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const project::Cell& c = *r;
  const auto dir = kV1.parent_path();
  EXPECT_EQ(c.name, "version 1 cell");
  EXPECT_EQ(c.robot.urdf, (dir / "../robots/arm.urdf").lexically_normal());
  ASSERT_EQ(c.robot.packagePaths.size(), 1u);
  EXPECT_EQ(c.robot.packagePaths[0], (dir / "../robots").lexically_normal());
  expectPoseNear(c.robot.T_world_base, pose(0.0, 0.0, 0.1, 0, 0, 0), "robot_base");
  expectPoseNear(c.tool.T_flange_tcp, pose(0.0, 0.0, 0.4, 0, 35, 0), "tool.tcp");
  EXPECT_TRUE(c.workbench.size.isApprox(Eigen::Vector3d(1.2, 0.8, 0.8)));
  expectPoseNear(c.workbench.T_world_bench, pose(1.1, 0, 0.4, 0, 0, 0), "workbench");
  expectPoseNear(c.T_world_work, pose(1.1, 0, 0.8, 0, 0, 90), "work_frame");
  ASSERT_TRUE(c.workpiece.joint.has_value());
  EXPECT_EQ(c.workpiece.joint->type, geometry::TubularJointType::Y);
  expectPoseNear(c.workpiece.T_world_part, pose(1.1, 0, 1.1, 0, 0, 90), "workpiece");
  ASSERT_EQ(c.fixtures.size(), 1u);
  EXPECT_TRUE(c.fixtures[0].boxSize.isApprox(Eigen::Vector3d(0.1, 0.4, 0.05)));
  expectPoseNear(c.fixtures[0].T_world_fixture, pose(1.1, -0.5, 0.825, 0, 0, 0), "fixture");
  ASSERT_EQ(c.sensors.size(), 2u);
  EXPECT_EQ(c.sensors[0].intrinsics.width, 640);
  EXPECT_EQ(c.sensors[0].intrinsics.height, 480);
  EXPECT_EQ(c.sensors[0].intrinsics.fx, 525.0);
  EXPECT_EQ(c.sensors[0].intrinsics.cy, 239.5);
  EXPECT_EQ(c.sensors[0].intrinsics.maxRange, 4.0);
  EXPECT_EQ(c.sensors[0].noise.type, perception::NoiseModel::Type::Kinect);
  EXPECT_EQ(c.sensors[1].noise.type, perception::NoiseModel::Type::None);
  expectPoseNear(c.sensors[1].T_world_sensor, pose(2.6, 0, 1.5, -110, 0, 90), "sensor");
  ASSERT_EQ(c.home.size(), 6);
  EXPECT_NEAR(c.home[2], 0.5 * units::kPi, 1e-12);  // 90 deg
  ASSERT_EQ(c.goals.size(), 2u);
  EXPECT_EQ(c.goals[1].name, "saddle");
  expectPoseNear(c.goals[1].T_world_tcp, pose(1.25, 0.1, 1.4, 180, 20, 0), "target");
  EXPECT_EQ(c.planner.planner, "RRTConnect");
  EXPECT_EQ(c.planner.timeLimit, 3.0);
  EXPECT_EQ(c.planner.seed, 7u);
  // A member version 1 had and this build does not know survives.
  EXPECT_NE(c.extra.serialized().find("operator"), std::string::npos);
  EXPECT_NE(c.sensors[0].extra.serialized().find("serial"), std::string::npos);
}

TEST(MigrationTest, MigratedCellSavesAsTheCurrentVersionAndLoadsTheSame) {
  auto v1 = project::loadProject(kV1);
  ASSERT_TRUE(v1.ok()) << v1.error().message;
  TempDir dir;
  const auto file = dir / "migrated.wcell";
  ASSERT_TRUE(project::saveProject(*v1, file).ok());
  const auto j = nlohmann::json::parse(readFile(file).value());
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  EXPECT_FALSE(j.contains("targets"));
  EXPECT_EQ(j["operator"], "J. Welder");
  auto v2 = project::loadProject(file);
  ASSERT_TRUE(v2.ok()) << v2.error().message;
  expectCellsEqual(*v1, *v2);
}

}  // namespace
}  // namespace weldcell::test
