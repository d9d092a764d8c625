// The robot's allowed-collision matrix stored beside its URDF: used when it fits the robot,
// recomputed (and said so) when it is missing, unreadable or made for other geometry.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "TestData.hpp"
#include "collision/RobotFingerprint.hpp"
#include "common/AtomicFile.hpp"
#include "common/Diagnostics.hpp"
#include "project/CellCollision.hpp"

namespace weldcell::test {
namespace {

struct Captured {
  std::vector<Diagnostic> messages;
  [[nodiscard]] std::string find(const std::string& text) const {
    for (const auto& d : messages)
      if (d.source == "collision" && d.message.find(text) != std::string::npos) return d.message;
    return {};
  }
};

/// makeCollisionWorld with the diagnostics it reports.
/// What the cell's world must allow: the sampled matrix plus the robot standing on its pedestal.
collision::AllowedCollisionMatrix expectedMatrix(const collision::CollisionWorld& world, const project::CellModel& m) {
  auto acm = world.computeAllowedCollisions(5000, 1);
  if (m.cell.robot.pedestal)
    acm.allow(m.robot.links.front().name, project::kPedestalObject, collision::AllowedCollisionMatrix::Reason::User);
  return acm;
}

collision::CollisionWorld worldOf(const project::CellModel& m, Captured& c) {
  diagnostics::ScopedHandler h([&c](const Diagnostic& d) { c.messages.push_back(d); });
  auto w = project::makeCollisionWorld(m);
  EXPECT_TRUE(w.ok()) << w.error().message;
  return std::move(*w);
}

class StoredAcm : public ::testing::Test {
 protected:
  void SetUp() override {
    auto m = project::loadCellModel(demoCellFile());
    ASSERT_TRUE(m.ok()) << m.error().message;
    model_ = std::move(*m);
    // the robot as loaded, but its URDF (and so the matrix's place) in a fresh folder
    model_.cell.robot.urdf = dir_ / "abb_irb2600.urdf";
  }
  TempDir dir_;
  project::CellModel model_;
};

TEST_F(StoredAcm, MissingIsComputedAndSaidSo) {
  Captured c;
  const auto world = worldOf(model_, c);
  EXPECT_NE(c.find("no stored allowed-collision matrix"), "");
  EXPECT_NE(c.find("weldcell-cli acm"), "") << "the message says how to store one";
  EXPECT_EQ(world.allowedCollisions(), expectedMatrix(world, model_));
}

TEST_F(StoredAcm, AStoredMatrixForThisRobotIsUsedAndCompletedWithTheTool) {
  // Stored with the cell's sampling: completing it with the tool's pairs must give exactly
  // what sampling every pair gives (same configurations, same hits).
  auto stored = project::computeRobotAllowedCollisions(model_.robot, 5000, 1);
  ASSERT_TRUE(stored.ok()) << stored.error().message;
  EXPECT_EQ(stored->robotFingerprint, collision::robotCollisionFingerprint(model_.robot));
  for (const auto& [a, b] : stored->pairs()) EXPECT_TRUE(a != "tool" && b != "tool") << a << "/" << b;
  ASSERT_TRUE(writeFileAtomically(project::acmPathFor(model_.cell.robot.urdf), stored->toJson()).ok());
  Captured c;
  const auto world = worldOf(model_, c);
  EXPECT_NE(c.find("loaded from"), "");
  EXPECT_EQ(c.find("recomputed"), "");
  const auto& acm = world.allowedCollisions();
  EXPECT_EQ(acm, expectedMatrix(world, model_));
  ASSERT_NE(acm.reason("tool", "link_6"), nullptr);
  EXPECT_EQ(*acm.reason("tool", "link_6"), collision::AllowedCollisionMatrix::Reason::Adjacent);
}

TEST_F(StoredAcm, AMatrixForOtherGeometryIsRecomputedAndSaidSo) {
  auto stored = project::computeRobotAllowedCollisions(model_.robot, 500, 1);
  ASSERT_TRUE(stored.ok());
  stored->allow("link_1", "link_6", collision::AllowedCollisionMatrix::Reason::User);  // would hide a real pair
  ASSERT_TRUE(writeFileAtomically(project::acmPathFor(model_.cell.robot.urdf), stored->toJson()).ok());
  // the same URDF with a thicker upper arm
  model_.robot.links[static_cast<std::size_t>(model_.robot.linkIndex("link_3"))].collisions.front().size *= 1.2;
  Captured c;
  const auto world = worldOf(model_, c);
  const auto message = c.find("made for other robot geometry");
  EXPECT_NE(message, "");
  EXPECT_NE(message.find(project::acmPathFor(model_.cell.robot.urdf).string()), std::string::npos) << message;
  EXPECT_FALSE(world.allowedCollisions().isAllowed("link_1", "link_6"));
  EXPECT_EQ(world.allowedCollisions(), expectedMatrix(world, model_));
}

TEST_F(StoredAcm, AnUnreadableMatrixIsRecomputedNamingTheFile) {
  ASSERT_TRUE(writeFileAtomically(project::acmPathFor(model_.cell.robot.urdf), "{\"format\": \"weldcell-acm\"").ok());
  Captured c;
  const auto world = worldOf(model_, c);
  const auto message = c.find("recomputed by sampling");
  EXPECT_NE(message.find(project::acmPathFor(model_.cell.robot.urdf).string()), std::string::npos) << message;
  EXPECT_EQ(world.allowedCollisions(), expectedMatrix(world, model_));
}

TEST(StoredAcmOfTheDemoRobot, IsCurrentForItsUrdf) {
  // resources/robots/abb_irb2600/abb_irb2600.acm.json (weldcell-cli acm) matches the URDF.
  auto m = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(m.ok()) << m.error().message;
  Captured c;
  worldOf(*m, c);
  EXPECT_NE(c.find("loaded from"), "") << "regenerate: weldcell-cli acm resources/robots/abb_irb2600/abb_irb2600.urdf";
}

TEST(CellPlanRequest, CarriesTheCellsWeightsAndSettings) {
  auto m = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(m.ok()) << m.error().message;
  m->cell.planner.weightPosition = 2.5;
  m->cell.planner.weightOrientation = 0.25;
  m->cell.planner.range = 0.7;
  auto r = project::planRequestFromCell(*m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->objective, planning::ObjectiveType::Weighted);
  EXPECT_EQ(r->weights.position, 2.5);
  EXPECT_EQ(r->weights.orientation, 0.25);
  EXPECT_EQ(r->settings.range, 0.7);
  m->cell.planner.objective = "path_length";
  EXPECT_EQ(project::planRequestFromCell(*m)->objective, planning::ObjectiveType::Length);
}

}  // namespace
}  // namespace weldcell::test

namespace weldcell::test {
namespace {

// The parametric workpiece collides as solid cylinders: never less cautious than its mesh, and
// the same answer almost everywhere near the weld goals.
TEST(TubularJointCollision, CylindersAreAtLeastAsCautiousAsTheMesh) {
  auto m = project::loadCellModel(demoCellFile());
  ASSERT_TRUE(m.ok()) << m.error().message;
  auto cylinders = project::makeCollisionWorld(*m);
  ASSERT_TRUE(cylinders.ok()) << cylinders.error().message;
  auto mesh = *cylinders;
  kinematics::Shape s;
  s.type = kinematics::Shape::Type::Mesh;
  s.mesh = std::make_shared<geometry::TriangleMesh>(m->workpiece);
  ASSERT_TRUE(mesh.addObject({"workpiece", s, m->cell.workpiece.T_world_part}).ok());  // replaces the cylinders
  auto goals = project::planningGoals(*m, *cylinders);
  ASSERT_TRUE(goals.ok());
  std::vector<kinematics::JointVector> centres;
  for (const auto& g : *goals)
    for (const auto& q : g.configurations) centres.push_back(q);
  ASSERT_FALSE(centres.empty());
  std::mt19937 rng(5);
  int meshHits = 0, cylinderHits = 0, missed = 0;
  for (int k = 0; k < 3000; ++k) {
    kinematics::JointVector q = centres[static_cast<std::size_t>(k) % centres.size()];
    for (int i = 0; i < q.size(); ++i) q[i] += std::normal_distribution<double>(0.0, 0.08)(rng);
    const bool hitMesh = mesh.firstCollision(q).has_value(), hitCylinders = cylinders->firstCollision(q).has_value();
    meshHits += hitMesh;
    cylinderHits += hitCylinders;
    if (hitMesh && !hitCylinders) ++missed;
  }
  EXPECT_EQ(missed, 0);
  EXPECT_GT(meshHits, 100) << "the sample should reach the workpiece";
  EXPECT_LE(cylinderHits - meshHits, meshHits / 20) << "cylinders much more cautious than the mesh";
}

}  // namespace
}  // namespace weldcell::test
