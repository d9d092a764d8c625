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
  r.duration_s = r.trajectory.duration();
  const auto cost = TcpCostModel::forGoal(world.robotPtr(), T_flange_tcp, waypoints.back());
  // the reported lengths and integrals at the dense check's joint step, whatever the planner's
  const auto m = measurePath(cost, waypoints, std::min(settings.motionResolution, settings.check.maxJointStep));
  r.joint_path_length = m.jointLength;
  r.tcp_path_length = m.tcpLength;
  r.ic_pos = m.icPos;
  r.ic_orient = m.icOrient;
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
PlanResult planOnce(const collision::CollisionWorld& worldIn, const geometry::Pose& T_flange_tcp, const PlanRequest& req,
                    const Progress& progress) {
  const auto& robot = worldIn.robot();
  const auto dof = static_cast<unsigned>(robot.dof());
  // --- input at the door
  if (req.start.size() != robot.dof() || !finite(req.start))
    return failure(PlanStatus::InvalidInput, "start: expected " + std::to_string(dof) + " finite joint values, got " +
                                                 std::to_string(req.start.size()));
  if (req.goals.empty()) return failure(PlanStatus::InvalidInput, "no goal configuration (is the goal pose reachable?)");
  for (const auto& g : req.goals)
    if (g.size() != robot.dof() || !finite(g))
      return failure(PlanStatus::InvalidInput, "goal: expected " + std::to_string(dof) + " finite joint values");
  if (!(req.timeLimit_s > 0)) return failure(PlanStatus::InvalidInput, "time limit must be positive");
  if (!robot.withinLimits(req.start)) return failure(PlanStatus::StartOutOfLimits, describeLimits(robot, req.start, "start"));
  collision::CollisionWorld world = worldIn;
  if (const auto hit = world.firstCollision(req.start))
    return failure(PlanStatus::StartInCollision, "start: " + hit->first + " collides with " + hit->second);
  std::vector<int> validGoals;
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
  if (validGoals.empty())
    return failure(anyWithinLimits ? PlanStatus::GoalInCollision : PlanStatus::GoalOutOfLimits,
                   firstGoalProblem + (req.goals.size() > 1 ? " (and every other goal configuration)" : ""));
  if (req.goalMode == GoalMode::Nearest) {
    int best = validGoals.front();
    for (int g : validGoals)
      if ((req.goals[static_cast<std::size_t>(g)] - req.start).norm() <
          (req.goals[static_cast<std::size_t>(best)] - req.start).norm())
        best = g;
    validGoals = {best};
  }
  const JointVector& target = req.goals[static_cast<std::size_t>(validGoals.front())];
  const auto cost = TcpCostModel::forGoal(world.robotPtr(), T_flange_tcp, target);

  // --- OMPL, under the process-wide lock (its seed is global)
  detail::installOmplLogHandler();
  std::vector<JointVector> waypoints;
  PlanResult result;
  {
    std::lock_guard<std::mutex> lock(planMutex());
    ompl::RNG::setSeed(req.seed == 0 ? 1u : req.seed);
    auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
    ob::RealVectorBounds bounds(dof);
    for (unsigned i = 0; i < dof; ++i) {
      bounds.setLow(i, robot.limits(static_cast<int>(i)).lower);
      bounds.setHigh(i, robot.limits(static_cast<int>(i)).upper);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<detail::ValidityChecker>(si, world));
    si->setMotionValidator(std::make_shared<detail::JointMotionValidator>(si, req.settings.motionResolution));
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(space);
    detail::fromJoints(req.start, s.get());
    pdef->addStartState(s);
    auto goal = std::make_shared<ob::GoalStates>(si);
    for (int g : validGoals) {
      ob::ScopedState<> gs(space);
      detail::fromJoints(req.goals[static_cast<std::size_t>(g)], gs.get());
      goal->addState(gs);
    }
    pdef->setGoal(goal);
    // BiTRRT: the Metropolis transition test on the state cost; the others optimise IC / length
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
    pdef->setOptimizationObjective(objective);
    auto planner = detail::makePlanner(req.planner, si, req.settings.range);
    planner->setProblemDefinition(pdef);
    planner->setup();

    const auto t0 = Clock::now();
    const double cpu0 = threadCpuSeconds();
    auto lastReport = std::make_shared<std::atomic<double>>(-1.0);
    auto iterations = std::make_shared<std::atomic<std::uint64_t>>(0);
    const double limit = req.timeLimit_s;
    const std::uint64_t maxIt = req.maxIterations;
    ob::PlannerTerminationCondition ptc([&progress, t0, limit, maxIt, lastReport, iterations] {
      const double el = std::chrono::duration<double>(Clock::now() - t0).count();
      if (el - lastReport->load() > 0.05) {
        lastReport->store(el);
        progress.report(std::min(1.0, el / limit), "planning");
      }
      return el >= limit || progress.cancelled() || (maxIt > 0 && ++*iterations > maxIt);
    });
    const ob::PlannerStatus st = planner->solve(ptc);
    result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    result.planning_cpu_s = threadCpuSeconds() - cpu0;
    if (progress.cancelled()) return failure(PlanStatus::Cancelled, "planning cancelled by the user");
    if (st != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
      auto f = failure(PlanStatus::NoSolution, std::string(toString(req.planner)) + " found no path within " +
                                                   std::to_string(req.timeLimit_s) + " s" +
                                                   (maxIt ? " / " + std::to_string(maxIt) + " iterations" : "") +
                                                   " (status: " + st.asString() + ")");
      f.planning_time_s = result.planning_time_s;
      f.planning_cpu_s = result.planning_cpu_s;
      return f;
    }
    auto path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    const auto s0 = Clock::now();
    if (req.settings.simplify) {
      og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
      simplifier.reduceVertices(path);
      simplifier.shortcutPath(path);
      simplifier.collapseCloseVertices(path);
    }
    for (std::size_t k = 0; k < path.getStateCount(); ++k) waypoints.push_back(detail::toJoints(path.getState(static_cast<unsigned>(k)), dof));
    result.simplify_time_s = std::chrono::duration<double>(Clock::now() - s0).count();
  }
  const double planningTime = result.planning_time_s, simplifyTime = result.simplify_time_s;
  const double planningCpu = result.planning_cpu_s;
  result = finishPath(world, T_flange_tcp, waypoints, req.settings);
  result.planning_time_s = planningTime;
  result.planning_cpu_s = planningCpu;
  result.simplify_time_s = simplifyTime;
  for (int g : validGoals)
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
    planningTime += r.planning_time_s;
    planningCpu += r.planning_cpu_s;
    simplifyTime += r.simplify_time_s;
    const bool collisionOnly = r.status == PlanStatus::CheckFailed && !r.check.issues.empty() &&
                               r.check.issues.front().kind == CheckIssue::Kind::Collision;
    if (!collisionOnly) break;
  }
  r.planning_time_s = planningTime;
  r.planning_cpu_s = planningCpu;
  r.simplify_time_s = simplifyTime;
  r.total_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace weldcell::planning
