// The robot's pedestal: read and written with the project, in the collision world (touching
// the base link is allowed, every other link collides with it) and seen by the sensors.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "project/CellCollision.hpp"
#include "project/CellModel.hpp"
#include "project/CellPerception.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

TEST(PedestalTest, DemoRobotStandsOnItsPedestal) {
  auto cell = project::loadProject(demoCellFile());
  ASSERT_TRUE(cell.ok()) << cell.error().message;
  ASSERT_TRUE(cell->robot.pedestal.has_value());
  // top face at the base origin, bottom on the floor
  const geometry::Pose T = cell->robot.T_world_pedestal();
  EXPECT_NEAR(T.translation().z() + cell->robot.pedestal->z() / 2, cell->robot.T_world_base.translation().z(), 1e-12);
  EXPECT_NEAR(T.translation().z() - cell->robot.pedestal->z() / 2, 0.0, 1e-12);

  auto text = project::serializeProject(*cell, demoCellFile());
  ASSERT_TRUE(text.ok()) << text.error().message;
  auto again = project::parseProject(*text, demoCellFile());
  ASSERT_TRUE(again.ok()) << again.error().message;
  ASSERT_TRUE(again->robot.pedestal.has_value());
  EXPECT_TRUE(again->robot.pedestal->isApprox(*cell->robot.pedestal));
}

TEST(PedestalTest, NonPositiveSizeIsRefusedWithTheField) {
  auto cell = project::loadProject(demoCellFile());
  ASSERT_TRUE(cell.ok());
  auto text = project::serializeProject(*cell, demoCellFile());
  ASSERT_TRUE(text.ok());
  std::string bad = *text;
  const auto at = bad.find("\"pedestal\"");
  ASSERT_NE(at, std::string::npos);
  const auto open = bad.find('[', at);
  bad.replace(open + 1, bad.find(',', open) - open - 1, "-0.6");
  auto parsed = project::parseProject(bad, demoCellFile());
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().message.find("robot.pedestal[0]"), std::string::npos) << parsed.error().message;
}

TEST(PedestalTest, PedestalIsAnObstacleForTheArmButNotTheBase) {
  auto m = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(m.ok()) << m.error().message;
  auto world = project::makeCollisionWorld(*m);
  ASSERT_TRUE(world.ok()) << world.error().message;
  const auto names = world->objectNames();
  EXPECT_NE(std::find(names.begin(), names.end(), project::kPedestalObject), names.end());
  EXPECT_FALSE(world->firstCollision(m->home).has_value()) << "the base stands on it";
  // Some arm pose within the limits reaches down into the pedestal (searched on a fixed grid).
  bool hitsPedestal = false;
  for (double a1 = -1.0; a1 <= 2.0 && !hitsPedestal; a1 += 0.1)
    for (double a2 = -2.0; a2 <= 1.2 && !hitsPedestal; a2 += 0.1) {
      kinematics::JointVector q = m->home;
      q[1] = a1;
      q[2] = a2;
      if (!m->robot.withinLimits(q, 0.0)) continue;
      for (const auto& p : world->allCollisions(q)) hitsPedestal = hitsPedestal || p.second == project::kPedestalObject;
    }
  EXPECT_TRUE(hitsPedestal);

  auto objects = project::fixedSceneObjects(m->cell, m->fixtureMeshes);
  ASSERT_TRUE(objects.ok());
  bool seen = false;
  for (const auto& o : *objects) seen = seen || o.name == "robot_pedestal";
  EXPECT_TRUE(seen) << "the virtual sensors see the pedestal";
}

}  // namespace
}  // namespace weldcell::test
