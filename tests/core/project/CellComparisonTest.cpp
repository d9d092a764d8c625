// The comparison's transitions of a cell: home -> a -> b ... with every usable IK solution.
#include "project/CellComparison.hpp"

#include <gtest/gtest.h>

#include "DemoWithWorld.hpp"

namespace weldcell::test {
namespace {

TEST(CellComparison, EveryGoalInOrderChainedFromHome) {
  const auto d = demoWithWorld();
  const auto t = project::comparisonTransitions(d.model, d.world);
  ASSERT_TRUE(t.ok()) << t.error().message;
  const auto& goals = d.model.cell.goals;
  ASSERT_EQ(t->size(), goals.size());
  EXPECT_EQ(t->front().name, "home->" + goals.front().name);
  EXPECT_TRUE(t->front().start.isApprox(d.model.home));
  for (std::size_t i = 1; i < t->size(); ++i) {
    EXPECT_EQ((*t)[i].name, goals[i - 1].name + "->" + goals[i].name);
    EXPECT_TRUE((*t)[i].start.isApprox((*t)[i - 1].goals.front()));  // from where the previous one arrives
    EXPECT_FALSE((*t)[i].goals.empty());
  }
}

TEST(CellComparison, NamedGoalsAndAnUnknownOne) {
  const auto d = demoWithWorld();
  const auto& goals = d.model.cell.goals;
  ASSERT_GE(goals.size(), 2u);
  const auto t = project::comparisonTransitions(d.model, d.world, {goals[1].name});
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->size(), 1u);
  EXPECT_EQ(t->front().name, "home->" + goals[1].name);
  const auto bad = project::comparisonTransitions(d.model, d.world, {"no_such_goal"});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("no_such_goal"), std::string::npos);
  EXPECT_NE(bad.error().message.find("tky-demo.wcell"), std::string::npos);
}

}  // namespace
}  // namespace weldcell::test
