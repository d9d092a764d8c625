// Every planner of the paper on the demo cell's transitions, on the cell's integral cost, RRT*
// included (issue #19, item 5). Fixed seeds and iteration bounds (no clock); each path is swept
// again at 0.25 deg by the world's own validity test and its end held against the goal's pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "DemoWithWorld.hpp"
#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "planning/ComparisonReport.hpp"
#include "planning/MotionPlanner.hpp"
#include "project/CellComparison.hpp"

namespace weldcell::test {
namespace {

struct DemoPlanningCell {
  project::CellModel model;
  collision::CollisionWorld world;
  std::vector<planning::Transition> transitions;  ///< home -> b0_crown_heel -> ...
};

DemoPlanningCell demoPlanningCell() {
  auto d = demoWithWorld();
  auto t = project::comparisonTransitions(d.model, d.world);
  EXPECT_TRUE(t.ok()) << t.error().message;
  return {std::move(d.model), std::move(d.world), std::move(*t)};
}

/// Every straight segment at <= 0.25 deg joint steps, by the world's validity test (limits and
/// collisions), not by the planner's motion checks.
::testing::AssertionResult sweptFree(const collision::CollisionWorld& world, const std::vector<kinematics::JointVector>& path) {
  const double step = units::degToRad(0.25);
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const kinematics::JointVector d = path[s + 1] - path[s];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step)));
    for (int k = 0; k <= n; ++k) {
      const kinematics::JointVector q = path[s] + (static_cast<double>(k) / n) * d;
      if (!world.robot().withinLimits(q) || !world.isValid(q))
        return ::testing::AssertionFailure() << "segment " << s << ", step " << k << "/" << n << " is not free";
    }
  }
  return ::testing::AssertionSuccess();
}

/// The cell's request (its integral cost, settings) for one transition, ended by the first
/// solution or 400 iterations, never by the clock. RRT* to one goal state took 80 to over
/// 1,300 iterations on these transitions; to the goal region, 4 to 82 (README, Measured).
/// LBTRRT has no first-solution stop and runs to the bound.
planning::PlanRequest boundedRequest(const project::CellModel& m, planning::PlannerType p, const planning::Transition& t,
                                     std::uint32_t seed) {
  auto r = project::planRequestFromCell(m).value();
  r.planner = p;
  r.start = t.start;
  r.goals = t.goals;
  r.seed = seed;
  r.stopAtFirstSolution = true;
  r.maxIterations = 400;
  r.timeLimit = 900.0;  // far beyond the bound, even under ASan
  return r;
}

// The transition: home -> b0_crown_heel, which RRT* did not solve in 10 s before its
// rewiring was bounded and it was given the goal's every valid IK solution.
TEST(DemoPlanners, RrtStarReachesTheFirstSectionsPoseOnTheIntegralCost) {
  const auto d = demoPlanningCell();
  ASSERT_FALSE(d.transitions.empty());
  const auto& t = d.transitions.front();
  ASSERT_EQ(t.name, "home->b0_crown_heel");
  const auto& goal = d.model.cell.goals.front();
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    const auto r = boundedRequest(d.model, planning::PlannerType::RRTstar, t, seed);
    ASSERT_EQ(r.objective, planning::ObjectiveType::Weighted);  // the cell's integral_cost
    const auto res = planning::plan(d.world, d.model.tool.T_flange_tcp, r);
    ASSERT_TRUE(res.ok()) << "seed " << seed << ": " << res.message;
    EXPECT_TRUE(res.waypoints.front().isApprox(t.start)) << "seed " << seed;
    ASSERT_GE(res.goalIndex, 0) << "seed " << seed;
    EXPECT_TRUE(res.waypoints.back().isApprox(t.goals[static_cast<std::size_t>(res.goalIndex)])) << "seed " << seed;
    // the end is the goal's torch pose in the world, by forward kinematics
    const geometry::Pose T_world_tcp = d.model.cell.robot.T_world_base *
                                       kinematics::forwardKinematics(d.model.robot, res.waypoints.back()) *
                                       d.model.tool.T_flange_tcp;
    EXPECT_LT((T_world_tcp.translation() - goal.T_world_tcp.translation()).norm(), 1e-6) << "seed " << seed;
    EXPECT_LT(Eigen::AngleAxisd(T_world_tcp.linear().transpose() * goal.T_world_tcp.linear()).angle(), 1e-6)
        << "seed " << seed;
    EXPECT_TRUE(sweptFree(d.world, res.waypoints)) << "seed " << seed;
    EXPECT_TRUE(res.check.passed) << "seed " << seed << ": " << res.check.summary();
    EXPECT_GT(res.icPos, 0.0);
  }
}

// The comparison over every demo transition with all five planners: each reaches every goal
// (one trial each), and the summary names all five with their successes.
TEST(DemoPlanners, EveryPlannerOfThePaperReachesEveryDemoTransition) {
  const auto d = demoPlanningCell();
  planning::ComparisonSpec spec;  // every planner
  spec.transitions = d.transitions;
  spec.trials = 1;
  spec.base = boundedRequest(d.model, planning::PlannerType::BiTRRT, d.transitions.front(), 7);
  const auto result = planning::runComparison(d.world, d.model.tool.T_flange_tcp, spec);
  ASSERT_EQ(result.trials.size(), planning::allPlanners().size() * d.transitions.size());
  for (const auto& trial : result.trials)
    EXPECT_TRUE(trial.success()) << planning::toString(trial.planner) << " " << trial.transition << ": "
                                 << planning::toString(trial.status);
  ASSERT_EQ(result.summary.size(), planning::allPlanners().size());
  const std::string table = planning::summaryTable(result);
  for (const auto& s : result.summary) {
    EXPECT_EQ(s.successes, static_cast<int>(d.transitions.size())) << planning::toString(s.planner);
    EXPECT_NE(table.find(planning::toString(s.planner)), std::string::npos) << table;
  }
}

}  // namespace
}  // namespace weldcell::test
