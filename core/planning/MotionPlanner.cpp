#include "planning/MotionPlanner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/RandomNumbers.h>

#include <time.h>

#include <chrono>
#include <limits>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>

#include "common/Units.hpp"
#include "planning/TcpCost.hpp"
#include "planning/TimeParameterization.hpp"
#include "planning/detail/OmplAdapters.hpp"

namespace weldcell::planning {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::mutex& planMutex() {
  static std::mutex m;
  return m;
}

PlanResult failure(PlanStatus s, std::string message) {
  PlanResult r;
  r.status = s;
  r.message = std::move(message);
  return r;
}

std::string describeLimits(const kinematics::RobotModel& robot, const JointVector& q, const std::string& what) {
  const auto names = robot.activeJointNames();
  for (int i = 0; i < robot.dof(); ++i) {
    const auto& l = robot.limits(i);
    if (!(q[i] >= l.lower - 1e-9 && q[i] <= l.upper + 1e-9)) {
      std::ostringstream s;
      s << what << ": joint '" << names[static_cast<std::size_t>(i)] << "' = " << units::radToDeg(q[i])
        << " deg is outside [" << units::radToDeg(l.lower) << ", " << units::radToDeg(l.upper) << "] deg";
      return s.str();
    }
  }
  return what + ": within limits";
}

bool finite(const JointVector& q) { return q.allFinite(); }

}  // namespace

PlanResult finishPath(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                      const std::vector<JointVector>& waypoints, const PlanSettings& settings) {
  const auto& robot = world.robot();
  PlanResult r;
  r.waypoints = waypoints;
  auto timed = timeParameterize(waypoints, robot.velocityLimits() * settings.velocityScale,
                                robot.accelerationLimits() * settings.accelerationScale, settings.sampleDt,
                                robot.activeJointNames());
  if (!timed) return failure(PlanStatus::InvalidInput, timed.error().message);
  r.trajectory = std::move(*timed);
  r.duration = r.trajectory.duration();
  const auto cost = TcpCostModel::forGoal(world.robotPtr(), T_flange_tcp, waypoints.back());
  // the reported lengths and integrals at the dense check's joint step, whatever the planner's
  const auto m = measurePath(cost, waypoints, std::min(settings.motionResolution, settings.check.maxJointStep));
  r.jointLength = m.jointLength;
  r.tcpLength = m.tcpLength;
  r.icPos = m.icPos;
  r.icOrient = m.icOrient;
  const std::size_t stride = std::max<std::size_t>(1, r.trajectory.points.size() / 400);
  for (std::size_t k = 0; k < r.trajectory.points.size(); k += stride) {
    const auto& p = r.trajectory.points[k];
    r.costCurve.push_back({p.t, cost.cPos(p.q), cost.cOrient(p.q)});
  }
  const auto& last = r.trajectory.points.back();
  r.costCurve.push_back({last.t, cost.cPos(last.q), cost.cOrient(last.q)});
  r.check = checkTrajectory(world, T_flange_tcp, r.trajectory, settings.check);
  r.status = r.check.passed ? PlanStatus::Success : PlanStatus::CheckFailed;
  r.message = r.check.passed ? "planned and densely checked" : "dense check failed: " + r.check.summary();
  return r;
}

namespace {

/// Why the request cannot be planned at the door, if it cannot: joint vectors of the robot's
/// size and finite, at least one goal, a positive time limit, the start within limits and free.
std::optional<PlanResult> checkRequest(const collision::CollisionWorld& world, const PlanRequest& req) {
  const auto& robot = world.robot();
  const auto dof = static_cast<unsigned>(robot.dof());
  if (req.start.size() != robot.dof() || !finite(req.start))
    return failure(PlanStatus::InvalidInput, "start: expected " + std::to_string(dof) + " finite joint values, got " +
                                                 std::to_string(req.start.size()));
  if (req.goals.empty()) return failure(PlanStatus::InvalidInput, "no goal configuration (is the goal pose reachable?)");
  for (const auto& g : req.goals)
    if (g.size() != robot.dof() || !finite(g))
      return failure(PlanStatus::InvalidInput, "goal: expected " + std::to_string(dof) + " finite joint values");
  if (!(req.timeLimit > 0)) return failure(PlanStatus::InvalidInput, "time limit must be positive");
  if (!robot.withinLimits(req.start)) return failure(PlanStatus::StartOutOfLimits, describeLimits(robot, req.start, "start"));
  if (const auto hit = world.firstCollision(req.start))
    return failure(PlanStatus::StartInCollision, "start: " + hit->first + " collides with " + hit->second);
  return std::nullopt;
}

/// The goals the planner may reach, or why there is none.
struct GoalSelection {
  std::vector<int> indices;  ///< into req.goals: within limits and free (the nearest only in the Nearest mode)
  std::optional<PlanResult> failure;
};

GoalSelection selectGoals(const collision::CollisionWorld& world, const PlanRequest& req) {
  const auto& robot = world.robot();
  GoalSelection out;
  std::vector<int>& validGoals = out.indices;
  std::string firstGoalProblem;
  bool anyWithinLimits = false;
  for (std::size_t i = 0; i < req.goals.size(); ++i) {
    if (!robot.withinLimits(req.goals[i])) {
      if (firstGoalProblem.empty()) firstGoalProblem = describeLimits(robot, req.goals[i], "goal");
      continue;
    }
    anyWithinLimits = true;
    if (const auto hit = world.firstCollision(req.goals[i])) {
      if (firstGoalProblem.empty() || firstGoalProblem.rfind("goal: joint", 0) == 0)
        firstGoalProblem = "goal: " + hit->first + " collides with " + hit->second;
      continue;
    }
    validGoals.push_back(static_cast<int>(i));
  }
  if (validGoals.empty()) {
    out.failure = failure(anyWithinLimits ? PlanStatus::GoalInCollision : PlanStatus::GoalOutOfLimits,
                          firstGoalProblem + (req.goals.size() > 1 ? " (and every other goal configuration)" : ""));
    return out;
  }
  const GoalMode mode = req.goalMode == GoalMode::PlannerDefault ? plannerGoalMode(req.planner) : req.goalMode;
  if (mode == GoalMode::Nearest) {
    int best = validGoals.front();
    for (int g : validGoals)
      if ((req.goals[static_cast<std::size_t>(g)] - req.start).norm() <
          (req.goals[static_cast<std::size_t>(best)] - req.start).norm())
        best = g;
    validGoals = {best};
  }
  return out;
}

/// The OMPL problem of one request, set up for solve().
struct Problem {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::OptimizationObjectivePtr objective;
  ob::PlannerPtr planner;
};

/// BiTRRT: the Metropolis transition test on the state cost; the others optimise IC / length.
ob::OptimizationObjectivePtr makeObjective(const ob::SpaceInformationPtr& si, const TcpCostModel& cost,
                                          const PlanRequest& req) {
  ob::OptimizationObjectivePtr objective;
  if (req.objective == ObjectiveType::Length) objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  else if (req.planner == PlannerType::BiTRRT)
    objective = std::make_shared<detail::TcpTransitionObjective>(si, cost, req.objective, req.weights);
  else
    objective = std::make_shared<detail::TcpCostObjective>(si, cost, req.objective, req.weights,
                                                           4.0 * req.settings.motionResolution);
  const bool anytime = req.planner == PlannerType::RRTstar || req.planner == PlannerType::PRMstar ||
                       req.planner == PlannerType::LBTRRT;
  // anytime planners stop as soon as the objective is "satisfied": any path satisfies an infinite threshold
  if (anytime && req.stopAtFirstSolution) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  return objective;
}

/// The joint space within the limits, the world's validity checker, the start, the goals
/// `goals` (indices into req.goals), the objective and the planner.
Problem buildProblem(const collision::CollisionWorld& world, const PlanRequest& req, const std::vector<int>& goals,
                     const TcpCostModel& cost) {
  const auto& robot = world.robot();
  const auto dof = static_cast<unsigned>(robot.dof());
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  for (unsigned i = 0; i < dof; ++i) {
    bounds.setLow(i, robot.limits(static_cast<int>(i)).lower);
    bounds.setHigh(i, robot.limits(static_cast<int>(i)).upper);
  }
  space->setBounds(bounds);
  Problem p;
  p.si = std::make_shared<ob::SpaceInformation>(space);
  p.si->setStateValidityChecker(std::make_shared<detail::ValidityChecker>(p.si, world));
  p.si->setMotionValidator(std::make_shared<detail::JointMotionValidator>(p.si, req.settings.motionResolution));
  p.si->setup();
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  ob::ScopedState<> s(space);
  detail::fromJoints(req.start, s.get());
  p.pdef->addStartState(s);
  auto goal = std::make_shared<ob::GoalStates>(p.si);
  for (int g : goals) {
    ob::ScopedState<> gs(space);
    detail::fromJoints(req.goals[static_cast<std::size_t>(g)], gs.get());
    goal->addState(gs);
  }
  p.pdef->setGoal(goal);
  p.objective = makeObjective(p.si, cost, req);
  p.pdef->setOptimizationObjective(p.objective);
  p.planner = detail::makePlanner(req.planner, p.si, req.settings.range);
  p.planner->setProblemDefinition(p.pdef);
  p.planner->setup();
  return p;
}

/// What solve() returned and how long it took.
struct Solved {
  ob::PlannerStatus status;
  double wallTime = 0.0;  ///< [s]
  double cpuTime = 0.0;   ///< of the planning thread [s]
};

/// Runs the planner until it solves, the time or iteration limit is reached or the user
/// cancels, reporting progress every 50 ms.
Solved solve(const Problem& p, const PlanRequest& req, const Progress& progress) {
  const auto t0 = Clock::now();
  const double cpu0 = threadCpuSeconds();
  auto lastReport = std::make_shared<std::atomic<double>>(-1.0);
  auto iterations = std::make_shared<std::atomic<std::uint64_t>>(0);
  const double limit = req.timeLimit;
  const std::uint64_t maxIt = req.maxIterations;
  ob::PlannerTerminationCondition ptc([&progress, t0, limit, maxIt, lastReport, iterations] {
    const double el = std::chrono::duration<double>(Clock::now() - t0).count();
    if (el - lastReport->load() > 0.05) {
      lastReport->store(el);
      progress.report(std::min(1.0, el / limit), "planning");
    }
    return el >= limit || progress.cancelled() || (maxIt > 0 && ++*iterations > maxIt);
  });
  Solved out;
  out.status = p.planner->solve(ptc);
  out.wallTime = std::chrono::duration<double>(Clock::now() - t0).count();
  out.cpuTime = threadCpuSeconds() - cpu0;
  return out;
}

PlanResult noSolution(const PlanRequest& req, const Solved& solved) {
  const std::uint64_t maxIt = req.maxIterations;
  auto f = failure(PlanStatus::NoSolution, std::string(toString(req.planner)) + " found no path within " +
                                               std::to_string(req.timeLimit) + " s" +
                                               (maxIt ? " / " + std::to_string(maxIt) + " iterations" : "") +
                                               " (status: " + solved.status.asString() + ")");
  f.planningTime = solved.wallTime;
  f.planningCpuTime = solved.cpuTime;
  return f;
}

/// The solution's waypoints, with vertices reduced, shortcuts taken and close vertices
/// collapsed when `simplify`.
std::vector<JointVector> simplifiedPath(const Problem& p, bool simplify, unsigned dof) {
  auto path = *p.pdef->getSolutionPath()->as<og::PathGeometric>();
  if (simplify) {
    og::PathSimplifier simplifier(p.si, p.pdef->getGoal(), p.objective);
    simplifier.reduceVertices(path);
    simplifier.shortcutPath(path);
    simplifier.collapseCloseVertices(path);
  }
  std::vector<JointVector> waypoints;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) waypoints.push_back(detail::toJoints(path.getState(static_cast<unsigned>(k)), dof));
  return waypoints;
}

PlanResult planOnce(const collision::CollisionWorld& worldIn, const geometry::Pose& T_flange_tcp, const PlanRequest& req,
                    const Progress& progress) {
  const collision::CollisionWorld world = worldIn;
  if (auto bad = checkRequest(world, req)) return std::move(*bad);
  GoalSelection goals = selectGoals(world, req);
  if (goals.failure) return std::move(*goals.failure);
  const JointVector& target = req.goals[static_cast<std::size_t>(goals.indices.front())];
  const auto cost = TcpCostModel::forGoal(world.robotPtr(), T_flange_tcp, target);

  // OMPL, under the process-wide lock (its seed is global)
  detail::installOmplLogHandler();
  std::vector<JointVector> waypoints;
  Solved solved;
  double simplifyTime = 0.0;
  {
    std::lock_guard<std::mutex> lock(planMutex());
    ompl::RNG::setSeed(req.seed == 0 ? 1u : req.seed);
    const Problem problem = buildProblem(world, req, goals.indices, cost);
    solved = solve(problem, req, progress);
    if (progress.cancelled()) return failure(PlanStatus::Cancelled, "planning cancelled by the user");
    if (solved.status != ob::PlannerStatus::EXACT_SOLUTION || !problem.pdef->hasExactSolution())
      return noSolution(req, solved);
    const auto s0 = Clock::now();
    waypoints = simplifiedPath(problem, req.settings.simplify, static_cast<unsigned>(world.robot().dof()));
    simplifyTime = std::chrono::duration<double>(Clock::now() - s0).count();
  }
  PlanResult result = finishPath(world, T_flange_tcp, waypoints, req.settings);
  result.planningTime = solved.wallTime;
  result.planningCpuTime = solved.cpuTime;
  result.simplifyTime = simplifyTime;
  for (int g : goals.indices)
    if ((req.goals[static_cast<std::size_t>(g)] - waypoints.back()).norm() < 1e-6) result.goalIndex = g;
  if (result.ok()) result.message = std::string(toString(req.planner)) + ": " + result.message;
  progress.report(1.0, "planned");
  return result;
}

}  // namespace

PlanResult plan(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp, const PlanRequest& req,
                const Progress& progress) {
  // The planner checks motions at a joint resolution, the final check also at 1 mm of TCP
  // travel; a path that slips between the two (rare) is planned again with a derived seed,
  // so the outcome stays a function of the request's seed.
  const auto t0 = Clock::now();
  double planningTime = 0.0, planningCpu = 0.0, simplifyTime = 0.0;
  PlanResult r;
  for (int attempt = 0; attempt < 3; ++attempt) {
    PlanRequest a = req;
    a.seed = req.seed + static_cast<std::uint32_t>(attempt) * 7919u;
    r = planOnce(world, T_flange_tcp, a, progress);
    planningTime += r.planningTime;
    planningCpu += r.planningCpuTime;
    simplifyTime += r.simplifyTime;
    const bool collisionOnly = r.status == PlanStatus::CheckFailed && !r.check.issues.empty() &&
                               r.check.issues.front().kind == CheckIssue::Kind::Collision;
    if (!collisionOnly) break;
  }
  r.planningTime = planningTime;
  r.planningCpuTime = planningCpu;
  r.simplifyTime = simplifyTime;
  r.totalTime = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace weldcell::planning
