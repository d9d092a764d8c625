// Where a single transition starts or ends: home, a goal's usable IK solutions, or a clear error.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "project/CellCollision.hpp"
#include "project/StopConfigurations.hpp"

namespace weldcell::test {
namespace {

const std::filesystem::path kDemo = sourceDir() / "projects/tky-demo/tky-demo.wcell";

struct DemoCell {
  project::CellModel model;
  std::optional<collision::CollisionWorld> world;
};

DemoCell loadDemo() {
  DemoCell d;
  auto m = project::loadCellModel(kDemo);
  EXPECT_TRUE(m.ok()) << m.error().message;
  if (!m) return d;
  d.model = std::move(*m);
  auto w = project::makeCollisionWorld(d.model);
  EXPECT_TRUE(w.ok()) << w.error().message;
  if (w) d.world = std::move(*w);
  return d;
}

TEST(StopConfigurations, HomeIsTheHomeConfiguration) {
  const auto d = loadDemo();
  ASSERT_TRUE(d.world);
  auto s = project::stopConfigurations(d.model, *d.world, "home");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->name, "home");
  ASSERT_EQ(s->configurations.size(), 1u);
  EXPECT_TRUE(s->configurations.front().isApprox(d.model.home));
}

TEST(StopConfigurations, AGoalGivesItsUsableSolutionsAsPlanningGoalsDoes) {
  const auto d = loadDemo();
  ASSERT_TRUE(d.world);
  ASSERT_FALSE(d.model.cell.goals.empty());
  const std::string name = d.model.cell.goals.front().name;
  auto expected = project::planningGoals(d.model, *d.world, {name});
  ASSERT_TRUE(expected.ok());
  ASSERT_FALSE(expected->front().configurations.empty()) << "the demo's first goal should be reachable";
  auto s = project::stopConfigurations(d.model, *d.world, name);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->name, name);
  ASSERT_EQ(s->configurations.size(), expected->front().configurations.size());
  for (std::size_t i = 0; i < s->configurations.size(); ++i)
    EXPECT_TRUE(s->configurations[i].isApprox(expected->front().configurations[i])) << i;
}

TEST(StopConfigurations, AnUnknownGoalIsNotFoundAndNamesTheCellFile) {
  const auto d = loadDemo();
  ASSERT_TRUE(d.world);
  auto s = project::stopConfigurations(d.model, *d.world, "no-such-goal");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, Error::Code::NotFound);
  EXPECT_NE(s.error().message.find("no goal named 'no-such-goal'"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("tky-demo.wcell"), std::string::npos) << s.error().message;
}

TEST(StopConfigurations, AGoalOutOfReachFails) {
  auto d = loadDemo();
  ASSERT_TRUE(d.world);
  project::Goal far;
  far.name = "far";
  far.T_world_tcp = geometry::Pose::Identity();
  far.T_world_tcp.translation() = Eigen::Vector3d(40.0, 0.0, 1.0);
  d.model.cell.goals.push_back(far);
  auto s = project::stopConfigurations(d.model, *d.world, "far");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, Error::Code::Failed);
  EXPECT_EQ(s.error().message, "goal 'far' has no IK solution within the limits and free of collisions");
}

}  // namespace
}  // namespace weldcell::test
