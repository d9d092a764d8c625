// CellEdits: the GUI's goal and import edits, with their argument checks.
#include <gtest/gtest.h>

#include "project/CellEdits.hpp"

namespace weldcell::test {
namespace {

project::Cell threeGoals() {
  project::Cell c;
  for (const char* n : {"a", "b", "c"}) {
    project::Goal g;
    g.name = n;
    g.T_world_tcp.translation() = Eigen::Vector3d(static_cast<double>(n[0] - 'a'), 0, 1);
    c.goals.push_back(g);
  }
  return c;
}

std::string names(const project::Cell& c) {
  std::string s;
  for (const auto& g : c.goals) s += g.name;
  return s;
}

TEST(CellEditsTest, AddRenameMoveRemoveGoals) {
  const project::Cell c = threeGoals();
  project::Goal g;
  g.name = project::uniqueGoalName(c, "a");
  EXPECT_EQ(g.name, "a 2");
  auto added = project::addGoal(c, g, 1);
  ASSERT_TRUE(added.ok());
  EXPECT_EQ(added->goals.size(), 4u);
  EXPECT_EQ(added->goals[1].name, "a 2");
  EXPECT_EQ(names(c), "abc") << "the input is not changed";

  auto renamed = project::renameGoal(c, 2, "z");
  ASSERT_TRUE(renamed.ok());
  EXPECT_EQ(names(*renamed), "abz");
  EXPECT_FALSE(project::renameGoal(c, 2, "a").ok()) << "duplicate name";
  EXPECT_TRUE(project::renameGoal(c, 0, "a").ok()) << "its own name";
  EXPECT_FALSE(project::renameGoal(c, 0, "").ok());
  EXPECT_FALSE(project::renameGoal(c, 3, "q").ok());

  auto moved = project::moveGoal(c, 0, 2);
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(names(*moved), "bca");
  moved = project::moveGoal(c, 2, 0);
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(names(*moved), "cab");
  EXPECT_FALSE(project::moveGoal(c, 0, 3).ok());

  auto removed = project::removeGoal(c, 1);
  ASSERT_TRUE(removed.ok());
  EXPECT_EQ(names(*removed), "ac");
  const auto bad = project::removeGoal(c, -1);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("no goal -1"), std::string::npos) << bad.error().message;
}

TEST(CellEditsTest, GoalPoseAndPreferredSolution) {
  const project::Cell c = threeGoals();
  geometry::Pose T = geometry::Pose::Identity();
  T.translation() = Eigen::Vector3d(0.5, 0.25, 1.5);
  auto e = project::setGoalPose(c, 1, T);
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e->goals[1].T_world_tcp.isApprox(T));
  T.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(project::setGoalPose(c, 1, T).ok());
  auto p = project::setGoalPreferredConfiguration(c, 0, Eigen::VectorXd::Ones(6));
  ASSERT_TRUE(p.ok());
  ASSERT_TRUE(p->goals[0].preferredConfiguration.has_value());
  EXPECT_EQ(p->goals[0].preferredConfiguration->size(), 6);
}

TEST(CellEditsTest, ImportedMeshes) {
  project::Cell c = threeGoals();
  c.goals[0].source = project::SectionRef{0, 1};
  c.workpiece.joint = geometry::TubularJointParameters{};
  auto f = project::addMeshFixture(c, "/data/clamp.stl", geometry::Pose::Identity());
  ASSERT_TRUE(f.ok());
  f = project::addMeshFixture(*f, "/data/clamp.stl", geometry::Pose::Identity());
  ASSERT_TRUE(f.ok());
  ASSERT_EQ(f->fixtures.size(), 2u);
  EXPECT_EQ(f->fixtures[0].name, "clamp");
  EXPECT_EQ(f->fixtures[1].name, "clamp_2");
  EXPECT_EQ(f->fixtures[1].shape, project::Fixture::Shape::Mesh);

  auto w = project::setWorkpieceMesh(c, "/data/node.obj");
  ASSERT_TRUE(w.ok());
  EXPECT_FALSE(w->workpiece.isParametric());
  EXPECT_EQ(w->workpiece.mesh, std::filesystem::path("/data/node.obj"));
  EXPECT_FALSE(w->goals[0].source.has_value());
  EXPECT_FALSE(project::setWorkpieceMesh(c, "").ok());
}

}  // namespace
}  // namespace weldcell::test
