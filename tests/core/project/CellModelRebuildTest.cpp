// rebuildCellModel: an edited cell reuses the loaded resources its edit did not touch.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "project/CellModel.hpp"

namespace weldcell::test {
namespace {

project::CellModel demoModelWithMeshes() {
  auto m = project::loadCellModel(demoCellFile());
  EXPECT_TRUE(m.ok()) << m.error().message;
  return std::move(m).value();
}

TEST(CellModelRebuildTest, PoseEditReusesEveryMesh) {
  const project::CellModel before = demoModelWithMeshes();
  project::Cell cell = before.cell;
  cell.workpiece.T_world_part.translate(Eigen::Vector3d(0.01, 0, 0));
  cell.fixtures.at(0).T_world_fixture.translate(Eigen::Vector3d(0, 0.02, 0));
  auto after = project::rebuildCellModel(before, cell);
  ASSERT_TRUE(after.ok()) << after.error().message;
  EXPECT_TRUE(after->cell.workpiece.T_world_part.isApprox(cell.workpiece.T_world_part));
  EXPECT_EQ(after->workpiece.triangleCount(), before.workpiece.triangleCount());
  EXPECT_EQ(after->sections.size(), before.sections.size());
  ASSERT_EQ(after->fixtureMeshes.size(), before.fixtureMeshes.size());
  for (std::size_t i = 0; i < before.fixtureMeshes.size(); ++i)
    EXPECT_EQ(after->fixtureMeshes[i], before.fixtureMeshes[i]) << "fixture " << i << " reloaded";
  EXPECT_EQ(after->robot.dof(), before.robot.dof());
}

TEST(CellModelRebuildTest, JointParameterEditRemakesWorkpieceAndSections) {
  const project::CellModel before = demoModelWithMeshes();
  project::Cell cell = before.cell;
  ASSERT_TRUE(cell.workpiece.joint.has_value());
  cell.workpiece.joint->chordOuterDiameter *= 1.1;
  cell.workpiece.sections.sectionsPerBrace = 6;
  auto after = project::rebuildCellModel(before, cell);
  ASSERT_TRUE(after.ok()) << after.error().message;
  EXPECT_GT(after->workpiece.bounds().sizes().z(), before.workpiece.bounds().sizes().z());
  EXPECT_EQ(after->sections.size(), 6u * cell.workpiece.joint->braces.size());
  auto direct = project::loadCellModel(cell);
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(after->workpiece.triangleCount(), direct->workpiece.triangleCount());
}

TEST(CellModelRebuildTest, InvalidEditIsRefusedWithTheField) {
  const project::CellModel before = demoModelWithMeshes();
  project::Cell cell = before.cell;
  cell.workpiece.joint->chordWallThickness = cell.workpiece.joint->chordOuterDiameter;  // wall >= radius
  auto after = project::rebuildCellModel(before, cell);
  ASSERT_FALSE(after.ok());
  EXPECT_NE(after.error().message.find("workpiece.tubular_joint"), std::string::npos) << after.error().message;

  cell = before.cell;
  cell.home = Eigen::VectorXd::Zero(3);
  after = project::rebuildCellModel(before, cell);
  ASSERT_FALSE(after.ok());
  EXPECT_NE(after.error().message.find("home_deg"), std::string::npos) << after.error().message;
}

}  // namespace
}  // namespace weldcell::test
