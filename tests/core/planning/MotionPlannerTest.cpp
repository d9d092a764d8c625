#include "planning/MotionPlanner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "TestCell.hpp"
#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::planning {
namespace {

/// Independent of the planner's motion validator: every straight segment sampled at 0.25 deg.
void expectPathFree(const collision::CollisionWorld& world, const std::vector<JointVector>& path) {
  const double step = units::degToRad(0.25);
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector d = path[s + 1] - path[s];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step)));
    for (int k = 0; k <= n; ++k) {
      const JointVector q = path[s] + (static_cast<double>(k) / n) * d;
      ASSERT_TRUE(world.isValid(q)) << "segment " << s << " step " << k << "/" << n;
    }
  }
}

PlanRequest request(PlannerType p, const JointVector& start, const JointVector& goal) {
  PlanRequest r;
  r.planner = p;
  r.start = start;
  r.goals = {goal};
  r.timeLimit = 300.0;  // far beyond any iteration bound here (even under ASan): the bound ends the search
  r.maxIterations = 200000;
  if (p == PlannerType::RRTstar || p == PlannerType::LBTRRT) r.settings.range = 1.5;  // unidirectional: longer steps
  r.stopAtFirstSolution = true;
  r.seed = 42;
  return r;
}

void expectGoodPlan(const collision::CollisionWorld& world, const PlanResult& r, const JointVector& from,
                    const JointVector& to) {
  ASSERT_TRUE(r.ok()) << toString(r.status) << ": " << r.message;
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_TRUE(r.waypoints.front().isApprox(from));
  EXPECT_TRUE(r.waypoints.back().isApprox(to));
  EXPECT_EQ(r.goalIndex, 0);
  expectPathFree(world, r.waypoints);
  EXPECT_TRUE(r.check.passed) << r.check.summary();
  EXPECT_GT(r.duration, 0.0);
  EXPECT_GE(r.jointLength, (to - from).norm() - 1e-9);
  EXPECT_GT(r.tcpLength, 0.0);
  EXPECT_GT(r.icPos, 0.0);
  EXPECT_GT(r.icOrient, 0.0);
  EXPECT_NEAR(r.costCurve.back().cPos, 0.0, 1e-9);
}

class EveryPlanner : public ::testing::TestWithParam<PlannerType> {};

// home -> g1: over the bench, past the post, to the brace foot.
TEST_P(EveryPlanner, SolvesTheApproachToTheBrace) {
  const auto world = test::makeCell();
  auto r = request(GetParam(), test::home(), test::goal1());
  if (GetParam() == PlannerType::LBTRRT) r.timeLimit = 2.0;  // LBTRRT has no first-solution stop
  expectGoodPlan(world, plan(world, test::torchTcp(), r), test::home(), test::goal1());
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner,
                         ::testing::Values(PlannerType::BiTRRT, PlannerType::PRMstar, PlannerType::LBTRRT,
                                           PlannerType::RRTConnect, PlannerType::RRTstar),
                         [](const auto& i) { return std::string(toString(i.param)); });

class BidirectionalPlanner : public ::testing::TestWithParam<PlannerType> {};

// g2 -> g3: from one side of the brace to the other with 3 mm of clearance at both ends; the
// unidirectional RRTstar/LBTRRT solve it only in some seeds within seconds (see the report).
TEST_P(BidirectionalPlanner, SolvesTheClutteredTransitionAroundTheBrace) {
  const auto world = test::makeCell();
  const auto r = plan(world, test::torchTcp(), request(GetParam(), test::goal2(), test::goal3()));
  expectGoodPlan(world, r, test::goal2(), test::goal3());
  EXPECT_GT(r.jointLength, (test::goal3() - test::goal2()).norm());  // the straight line hits the brace
}

INSTANTIATE_TEST_SUITE_P(Planners, BidirectionalPlanner,
                         ::testing::Values(PlannerType::BiTRRT, PlannerType::PRMstar, PlannerType::RRTConnect),
                         [](const auto& i) { return std::string(toString(i.param)); });

void expectSamePath(const PlanResult& a, const PlanResult& b, const std::string& what) {
  ASSERT_TRUE(a.ok() && b.ok()) << what << ": " << a.message << " / " << b.message;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size()) << what;
  for (std::size_t k = 0; k < a.waypoints.size(); ++k)
    EXPECT_EQ(a.waypoints[k], b.waypoints[k]) << what << ", waypoint " << k;
}

// Runs that end by themselves (first solution or the iteration bound) reproduce exactly, for
// every planner: PRMstar too, whose roadmap grows in the calling thread.
// The raw planner paths (no simplification), on g2 -> g3 where the straight line hits the brace
// (home -> g1 for the unidirectional RRTstar/LBTRRT, which solve g2 -> g3 only in some seeds).
TEST_P(EveryPlanner, ASeedReproducesThePath) {
  const auto world = test::makeCell();
  const bool bidirectional = GetParam() == PlannerType::BiTRRT || GetParam() == PlannerType::PRMstar ||
                             GetParam() == PlannerType::RRTConnect;
  auto r = bidirectional ? request(GetParam(), test::goal2(), test::goal3()) : request(GetParam(), test::home(), test::goal1());
  r.settings.simplify = false;
  if (GetParam() == PlannerType::LBTRRT) r.maxIterations = 3000;  // LBTRRT has no first-solution stop
  const auto a = plan(world, test::torchTcp(), r);
  expectSamePath(a, plan(world, test::torchTcp(), r), toString(GetParam()));
  if (!bidirectional) return;
  r.seed = 43;
  const auto c = plan(world, test::torchTcp(), r);
  ASSERT_TRUE(c.ok()) << c.message;
  EXPECT_TRUE(c.waypoints.size() != a.waypoints.size() || !c.waypoints[1].isApprox(a.waypoints[1], 1e-9))
      << "another seed, another path";
}

// PRMstar optimising its objective until the iteration bound: the roadmap, so the path, is a
// function of the seed.
TEST(MotionPlanner, PrmStarAnytimeRunReproducesWithAnIterationBound) {
  const auto world = test::makeCell();
  auto r = request(PlannerType::PRMstar, test::home(), test::goal2());
  r.stopAtFirstSolution = false;
  r.maxIterations = 150;
  expectSamePath(plan(world, test::torchTcp(), r), plan(world, test::torchTcp(), r), "PRMstar, 150 iterations");
}

// The cell's weights enter the state cost: PRM* (optimising it) and BiTRRT (its transition
// test) find other paths with the same seed.
TEST(MotionPlanner, CostWeightsChangeTheResult) {
  const auto world = test::makeCell();
  for (auto p : {PlannerType::PRMstar, PlannerType::BiTRRT}) {
    auto r = request(p, test::goal2(), test::goal3());  // the straight line hits the brace
    r.settings.simplify = false;
    r.objective = ObjectiveType::Weighted;
    r.stopAtFirstSolution = false;
    r.maxIterations = p == PlannerType::PRMstar ? 150 : 0;
    r.weights = {1.0, 0.0};
    const auto pos = plan(world, test::torchTcp(), r);
    r.weights = {0.0, 1.0};
    const auto ori = plan(world, test::torchTcp(), r);
    ASSERT_TRUE(pos.ok() && ori.ok()) << pos.message << " / " << ori.message;
    const bool same = pos.waypoints.size() == ori.waypoints.size() &&
                      std::equal(pos.waypoints.begin(), pos.waypoints.end(), ori.waypoints.begin(),
                                 [](const JointVector& a, const JointVector& b) { return a.isApprox(b, 1e-12); });
    EXPECT_FALSE(same) << toString(p) << ": the weights made no difference";
  }
}

TEST(MotionPlanner, PicksTheNearestValidGoalOrAnyInAllMode) {
  const auto world = test::makeCell();
  JointVector far = test::goal1();
  far[5] += 2 * units::kPi;  // same pose, joint 6 a turn away
  JointVector colliding = test::deg({0, 60, 0, 0, 30, 0});
  auto r = request(PlannerType::RRTConnect, test::home(), test::goal1());
  r.goals = {colliding, far, test::goal1()};
  const auto nearest = plan(world, test::torchTcp(), r);
  ASSERT_TRUE(nearest.ok()) << nearest.message;
  EXPECT_EQ(nearest.goalIndex, 2);
  r.goalMode = GoalMode::All;
  const auto any = plan(world, test::torchTcp(), r);
  ASSERT_TRUE(any.ok()) << any.message;
  EXPECT_TRUE(any.goalIndex == 1 || any.goalIndex == 2);
}

// The unidirectional planners take every valid goal configuration by default (their one tree
// reaches a goal only by a goal-biased extension); a mode the request names wins.
TEST(MotionPlanner, UnidirectionalPlannersTakeTheGoalRegionUnlessAskedForTheNearest) {
  EXPECT_EQ(plannerGoalMode(PlannerType::RRTstar), GoalMode::All);
  EXPECT_EQ(plannerGoalMode(PlannerType::LBTRRT), GoalMode::All);
  for (auto p : {PlannerType::BiTRRT, PlannerType::RRTConnect, PlannerType::PRMstar})
    EXPECT_EQ(plannerGoalMode(p), GoalMode::Nearest) << toString(p);
  const auto world = test::makeCell();
  JointVector far = test::goal1();
  far[5] += 2 * units::kPi;  // same pose, joint 6 a turn away
  auto r = request(PlannerType::RRTstar, test::home(), test::goal1());
  r.goals = {far, test::goal1()};
  EXPECT_EQ(r.goalMode, GoalMode::PlannerDefault);
  const auto region = plan(world, test::torchTcp(), r);
  ASSERT_TRUE(region.ok()) << region.message;
  EXPECT_TRUE(region.goalIndex == 0 || region.goalIndex == 1);
  r.goalMode = GoalMode::Nearest;
  const auto nearest = plan(world, test::torchTcp(), r);
  ASSERT_TRUE(nearest.ok()) << nearest.message;
  EXPECT_EQ(nearest.goalIndex, 1);
  EXPECT_TRUE(nearest.waypoints.back().isApprox(test::goal1()));
}

TEST(MotionPlanner, BadInputGetsAClearStatus) {
  const auto world = test::makeCell();
  const JointVector inBench = test::deg({0, 60, 0, 0, 30, 0});
  auto r = request(PlannerType::BiTRRT, inBench, test::goal1());
  auto res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::StartInCollision);
  EXPECT_NE(res.message.find("collides with"), std::string::npos) << res.message;

  r.start = test::deg({0, -30, 100, 0, 60, 0});  // joint 3 beyond +75 deg
  res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::StartOutOfLimits);
  EXPECT_NE(res.message.find("joint_3"), std::string::npos) << res.message;

  r.start = test::home();
  r.goals = {test::deg({200, 0, 0, 0, 0, 0})};
  res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::GoalOutOfLimits);
  EXPECT_NE(res.message.find("goal: joint 'joint_1' = 200 deg is outside"), std::string::npos) << res.message;
  r.goals = {inBench};
  res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::GoalInCollision);
  EXPECT_NE(res.message.find("goal: "), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("collides with"), std::string::npos) << res.message;
  r.goals = {inBench, test::deg({200, 0, 0, 0, 0, 0})};  // every configuration unusable: says so
  res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::GoalInCollision);
  EXPECT_NE(res.message.find("and every other goal configuration"), std::string::npos) << res.message;
  r.goals = {};
  res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::InvalidInput);
  EXPECT_NE(res.message.find("no goal configuration"), std::string::npos) << res.message;
  r.goals = {JointVector::Zero(5)};
  res = plan(world, test::torchTcp(), r);
  EXPECT_EQ(res.status, PlanStatus::InvalidInput);
  EXPECT_NE(res.message.find("expected 6 finite joint values"), std::string::npos) << res.message;
}

TEST(MotionPlanner, WalledInGoalEndsWithinTheTimeLimit) {
  // A one-joint arm whose goal lies between two walls: the goal is valid, nothing reaches it.
  auto robot = std::make_shared<kinematics::RobotModel>();
  robot->name = "one_link";
  robot->links = {{"base", {}, {}}, {"arm", {}, {test::box({0.2, 0.2, 0.2}, test::at(1.0, 0, 0))}}};
  kinematics::Joint j;
  j.name = "j1";
  j.limits = {-3, 3, 1, 1, 0};
  j.parentLink = 0;
  j.childLink = 1;
  robot->joints = {j};
  robot->activeJoints = {0};
  robot->tipLink = 1;
  auto caged = collision::CollisionWorld::create(robot).value();
  // walls at +-45 deg either side of the goal at 90 deg: the arm cannot swing from 0 to 90 deg
  for (double a : {units::kPi / 4, 3 * units::kPi / 4}) {
    geometry::Pose T = test::at(std::cos(a), std::sin(a), 0);
    T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ASSERT_TRUE(caged.addObject({"wall_" + std::to_string(a), test::box({2.0, 0.02, 1.0}, geometry::Pose::Identity()), T}));
  }
  PlanRequest r;
  r.start = JointVector::Zero(1);
  r.goals = {JointVector::Constant(1, units::kPi / 2)};
  ASSERT_TRUE(caged.isValid(r.start));
  ASSERT_TRUE(caged.isValid(r.goals[0]));
  for (auto p : {PlannerType::BiTRRT, PlannerType::RRTConnect, PlannerType::PRMstar}) {
    r.planner = p;
    r.timeLimit = 0.3;
    const auto res = plan(caged, geometry::Pose::Identity(), r);
    EXPECT_EQ(res.status, PlanStatus::NoSolution) << toString(p) << ": " << res.message;
    EXPECT_LT(res.planningTime, 5.0) << "the time limit did not hold";
    EXPECT_NE(res.message.find("no path"), std::string::npos);
  }
}

TEST(MotionPlanner, CancelledBeforeStartReturnsCancelled) {
  const auto world = test::makeCell();
  Progress progress;
  progress.cancel.cancel();
  auto r = request(PlannerType::RRTstar, test::home(), test::goal2());
  r.stopAtFirstSolution = false;
  const auto res = plan(world, test::torchTcp(), r, progress);
  EXPECT_EQ(res.status, PlanStatus::Cancelled);
}

TEST(MotionPlanner, ParsesNames) {
  EXPECT_EQ(parsePlanner("bitrrt").value(), PlannerType::BiTRRT);
  EXPECT_EQ(parsePlanner("RRTConnect").value(), PlannerType::RRTConnect);
  EXPECT_FALSE(parsePlanner("astar").ok());
  EXPECT_EQ(parseObjective("c_orient").value(), ObjectiveType::COrient);
  EXPECT_FALSE(parseObjective("energy").ok());
}

}  // namespace
}  // namespace weldcell::planning
