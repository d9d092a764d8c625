// CellModel: the resources a cell names, loaded; goals from weld sections; every IK solution.
#include <gtest/gtest.h>

#include <fstream>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "project/CellCollision.hpp"
#include "project/CellModel.hpp"
#include "project/GoalReach.hpp"
#include "project/SectionGoals.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

project::CellModel demoModel() {
  project::CellModelOptions o;
  o.loadMeshes = false;
  auto m = project::loadCellModel(demoCellFile(), o);
  EXPECT_TRUE(m.ok()) << m.error().message;
  return std::move(m).value();
}

TEST(CellModelTest, DemoCellLoadsWithEveryResource) {
  auto m = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->robot.name, "abb_irb2600");
  EXPECT_EQ(m->robot.dof(), 6);
  EXPECT_TRUE(m->robot.opw.has_value());
  EXPECT_EQ(m->tool.name, "swan_neck_torch");
  EXPECT_GT(m->tool.T_flange_tcp.translation().norm(), 0.3);
  EXPECT_TRUE(m->workpiece.isWatertight());
  ASSERT_TRUE(m->cell.workpiece.joint.has_value());
  EXPECT_EQ(m->sections.size(), 4u * m->cell.workpiece.joint->braces.size());
  EXPECT_EQ(m->fixtureMeshes.size(), m->cell.fixtures.size());
  EXPECT_GE(m->cell.fixtures.size(), 2u);
  EXPECT_EQ(m->cell.sensors.size(), 2u);
  EXPECT_EQ(m->home.size(), 6);
  EXPECT_FALSE(m->cell.goals.empty());
}

TEST(CellModelTest, DemoWorkpieceLiesOnTheBenchWithinReach) {
  const auto m = demoModel();
  geometry::TriangleMesh w = m.workpiece;
  w.transform(m.cell.workpiece.T_world_part);
  const auto box = w.bounds();
  const double benchTop = m.cell.workbench.T_world_top().translation().z();
  EXPECT_GT(box.min().z(), benchTop) << "the joint must lie above the bench, on its saddles";
  EXPECT_LT(box.min().z(), benchTop + 0.2) << "the saddles are low";
  // Every seam section start is within the 1.65 m reach of the arm's shoulder.
  const Eigen::Vector3d shoulder = m.cell.robot.T_world_base * Eigen::Vector3d(0.15, 0, 0.445);
  for (const auto& s : m.sections) {
    const Eigen::Vector3d p = m.cell.workpiece.T_world_part * s.start.position;
    EXPECT_LT((p - shoulder).norm(), 1.65) << s.name;
  }
}

TEST(CellModelTest, DemoGoalsAreTheWeldSectionsApproachPoses) {
  const auto m = demoModel();
  const auto fromSections = project::goalsFromSections(m);
  ASSERT_EQ(fromSections.size(), m.sections.size());
  EXPECT_EQ(m.cell.goals.size(), fromSections.size());
  for (const auto& g : m.cell.goals) {
    ASSERT_TRUE(g.source.has_value()) << g.name;
    bool matched = false;
    for (const auto& s : fromSections)
      if (s.source == g.source) {
        matched = true;
        EXPECT_EQ(s.name, g.name);
        // Same TCP and torch axis; the turn about the torch axis may differ (chosen collision-free).
        EXPECT_LT((s.T_world_tcp.translation() - g.T_world_tcp.translation()).norm(), 1e-9) << g.name;
        EXPECT_LT((s.T_world_tcp.linear().col(2) - g.T_world_tcp.linear().col(2)).norm(), 1e-9) << g.name;
        const auto& sec = m.sections[&s - fromSections.data()];
        const geometry::Pose approach = m.cell.workpiece.T_world_part * sec.T_part_approach;
        EXPECT_LT((approach.translation() - g.T_world_tcp.translation()).norm(), 1e-9) << g.name;
      }
    EXPECT_TRUE(matched) << g.name;
  }
}

TEST(CellModelTest, EveryDemoGoalHasASolutionWithinLimits) {
  const auto m = demoModel();
  const auto reaches = project::solveGoals(m);
  ASSERT_EQ(reaches.size(), m.cell.goals.size());
  for (std::size_t i = 0; i < reaches.size(); ++i) {
    const auto& r = reaches[i];
    EXPECT_TRUE(r.reachable()) << r.goal << ": " << r.message;
    ASSERT_GE(r.chosen, 0);
    const auto& q = r.solutions[static_cast<std::size_t>(r.chosen)].q;
    EXPECT_TRUE(m.robot.withinLimits(q, 1e-9)) << r.goal;
    expectPoseNear(m.tcpInWorld(q), m.cell.goals[i].T_world_tcp, r.goal);
    for (const auto& s : r.solutions) {
      EXPECT_EQ(s.withinLimits, m.robot.withinLimits(s.q, 1e-6)) << r.goal;
      EXPECT_FALSE(s.collisionFree.has_value());
      // Every listed solution, within limits or not, reaches the goal.
      expectPoseNear(m.tcpInWorld(s.q), m.cell.goals[i].T_world_tcp, r.goal + " (any solution)");
    }
  }
}

TEST(CellModelTest, EveryDemoGoalHasACollisionFreeSolution) {
  auto m = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(m.ok()) << m.error().message;
  auto world = project::makeCollisionWorld(*m);
  ASSERT_TRUE(world.ok()) << world.error().message;
  const auto check = project::collisionCheckOf(*world);
  // The home configuration is free, and so is a solution of every goal: the arm, the torch,
  // the bench, the saddles and the joint itself.
  EXPECT_TRUE(check(m->home));
  for (const auto& r : project::solveGoals(*m, check)) {
    EXPECT_TRUE(r.reachable()) << r.goal << ": " << r.message;
    if (!r.reachable()) continue;
    EXPECT_EQ(r.solutions[static_cast<std::size_t>(r.chosen)].collisionFree, std::optional<bool>(true));
  }
}

TEST(CellModelTest, SolutionsBreakingALimitAreListedAndFlagged) {
  auto m = demoModel();
  kinematics::JointVector q(6);
  q << 1.2, 0.3, -0.2, 0.5, 0.8, -0.4;
  project::Goal goal;
  goal.name = "probe";
  goal.T_world_tcp = m.tcpInWorld(q);
  // Joint 1 limited to +-30 deg: no solution of this pose (joint 1 near 69 deg or -111 deg) fits.
  auto& l = m.robot.joints[static_cast<std::size_t>(m.robot.activeJoints[0])].limits;
  l.lower = -0.5;
  l.upper = 0.5;
  const auto r = project::solveGoal(m, goal);
  EXPECT_FALSE(r.reachable());
  EXPECT_EQ(r.status, kinematics::IkStatus::OutOfLimits);
  ASSERT_FALSE(r.solutions.empty());
  bool original = false;
  for (const auto& s : r.solutions) {
    EXPECT_FALSE(s.withinLimits);
    original = original || (s.q - q).cwiseAbs().maxCoeff() < 1e-6;
  }
  EXPECT_TRUE(original) << "the configuration the pose came from is among the solutions";
}

TEST(CellModelTest, CollisionHookMarksSolutionsAndTheChoiceSkipsColliding) {
  const auto m = demoModel();
  const project::Goal& goal = m.cell.goals.front();
  const auto free = project::solveGoal(m, goal);
  ASSERT_TRUE(free.reachable());
  int within = 0;
  for (const auto& s : free.solutions) within += s.withinLimits ? 1 : 0;

  const auto none = project::solveGoal(m, goal, [](const kinematics::JointVector&) { return false; });
  EXPECT_FALSE(none.reachable());
  for (const auto& s : none.solutions) EXPECT_EQ(s.collisionFree, std::optional<bool>(false));
  EXPECT_EQ(none.message, "every solution within the limits collides");

  if (within >= 2) {
    const kinematics::JointVector first = free.solutions[static_cast<std::size_t>(free.chosen)].q;
    const auto other = project::solveGoal(m, goal, [&](const kinematics::JointVector& q) { return !q.isApprox(first); });
    ASSERT_TRUE(other.reachable());
    EXPECT_FALSE(other.solutions[static_cast<std::size_t>(other.chosen)].q.isApprox(first));
  }
}

TEST(CellModelTest, PreferredConfigurationDecidesTheChoice) {
  const auto m = demoModel();
  project::Goal goal = m.cell.goals.front();
  const auto r = project::solveGoal(m, goal);
  int lastWithin = -1;
  for (std::size_t i = 0; i < r.solutions.size(); ++i)
    if (r.solutions[i].withinLimits) lastWithin = static_cast<int>(i);
  ASSERT_GE(lastWithin, 0);
  goal.preferredConfiguration = r.solutions[static_cast<std::size_t>(lastWithin)].q;
  const auto p = project::solveGoal(m, goal);
  ASSERT_TRUE(p.reachable());
  EXPECT_TRUE(p.solutions[static_cast<std::size_t>(p.chosen)].q.isApprox(*goal.preferredConfiguration, 1e-9));
}

TEST(CellModelTest, MissingUrdfNamesTheCellAndTheFile) {
  TempDir dir;
  auto cell = project::loadProject(demoCellFile());
  ASSERT_TRUE(cell.ok());
  cell->robot.urdf = dir / "missing.urdf";
  cell->sourcePath = "demo.wcell";
  auto m = project::loadCellModel(*cell);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("demo.wcell: robot.urdf: "), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("missing.urdf"), std::string::npos) << m.error().message;
}

TEST(CellModelTest, MissingMeshesNameTheirField) {
  TempDir dir;
  auto cell = project::loadProject(demoCellFile());
  ASSERT_TRUE(cell.ok());
  cell->sourcePath = "demo.wcell";
  project::Fixture f;
  f.name = "clamp";
  f.shape = project::Fixture::Shape::Mesh;
  f.mesh = dir / "clamp.stl";
  cell->fixtures.push_back(f);
  auto m = project::loadCellModel(*cell);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("demo.wcell: fixtures[" + std::to_string(cell->fixtures.size() - 1) + "].mesh ('clamp'): "),
            std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("clamp.stl"), std::string::npos) << m.error().message;

  cell->fixtures.pop_back();
  cell->workpiece.joint.reset();
  cell->workpiece.mesh = dir / "part.stl";
  m = project::loadCellModel(*cell);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("demo.wcell: workpiece.mesh: "), std::string::npos) << m.error().message;

  cell = project::loadProject(demoCellFile());
  cell->sourcePath = "demo.wcell";
  cell->tool = project::ToolSetup{};
  cell->tool.mesh = dir / "torch.stl";
  m = project::loadCellModel(*cell);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("demo.wcell: tool.mesh: "), std::string::npos) << m.error().message;
}

TEST(CellModelTest, HomeAndPreferredConfigurationsAreCheckedAgainstTheRobot) {
  auto cell = project::loadProject(demoCellFile());
  ASSERT_TRUE(cell.ok());
  cell->sourcePath = "demo.wcell";
  project::CellModelOptions o;
  o.loadMeshes = false;
  cell->home = Eigen::VectorXd::Zero(5);
  auto m = project::loadCellModel(*cell, o);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "demo.wcell: home_deg: 5 values, but robot 'abb_irb2600' has 6 joints");

  cell->home = Eigen::VectorXd::Zero(6);
  cell->home[2] = 2.0;  // joint 3 reaches +75 deg only
  m = project::loadCellModel(*cell, o);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("demo.wcell: home_deg[2]: "), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("joint_3"), std::string::npos) << m.error().message;

  cell->home = Eigen::VectorXd();
  cell->goals.front().preferredConfiguration = Eigen::VectorXd::Zero(7);
  m = project::loadCellModel(*cell, o);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "demo.wcell: goals[0].preferred_solution_deg: 7 values, but robot 'abb_irb2600' has 6 joints");
}

TEST(CellModelTest, DemoCellRoundTripsLosslessly) {
  auto a = project::loadProject(demoCellFile());
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto text = project::serializeProject(*a, demoCellFile());  // as if saved over itself, without writing
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(*text, readFile(demoCellFile()).value()) << "the committed demo cell is in the canonical form a save writes";
  auto b = project::parseProject(*text, demoCellFile());
  ASSERT_TRUE(b.ok()) << b.error().message;
  expectCellsEqual(*a, *b);
}

}  // namespace
}  // namespace weldcell::test
