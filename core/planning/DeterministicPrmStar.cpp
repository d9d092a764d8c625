#include "planning/detail/DeterministicPrmStar.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalSampleableRegion.h>

#include <vector>

namespace weldcell::planning::detail {

namespace ob = ompl::base;

DeterministicPrmStar::DeterministicPrmStar(const ob::SpaceInformationPtr& si, unsigned batch)
    : ompl::geometric::PRMstar(si), batch_(batch) {
  setName("PRMstar");
}

// OMPL 1.5's PRM::solve without its solution-checking thread and timed batches; the rest
// (milestones, connection strategy, solution construction) is PRM's own.
ob::PlannerStatus DeterministicPrmStar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  while (const ob::State* st = pis_.nextStart()) startM_.push_back(addMilestone(si_->cloneState(st)));
  if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
  if (!goal->couldSample()) return ob::PlannerStatus::INVALID_GOAL;
  // every goal state up front (GoalStates has finitely many)
  while (goal->maxSampleCount() > goalM_.size()) {
    const ob::State* st = goalM_.empty() ? pis_.nextGoal(ptc) : pis_.nextGoal();
    if (st == nullptr) break;
    goalM_.push_back(addMilestone(si_->cloneState(st)));
  }
  if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
  if (!sampler_) sampler_ = si_->allocValidStateSampler();
  if (!simpleSampler_) simpleSampler_ = si_->allocStateSampler();

  std::vector<ob::State*> work(5);  // PRM's MAX_RANDOM_BOUNCE_STEPS
  si_->allocStates(work);
  bestCost_ = opt_->infiniteCost();
  ob::PathPtr solution;
  bool satisfied = false;
  bool grow = true;
  while (!ptc) {
    ob::PathPtr candidate;
    satisfied = maybeConstructSolution(startM_, goalM_, candidate);
    if (candidate) solution = candidate;
    if (satisfied) break;
    unsigned polls = 0;
    const unsigned limit = grow ? batch_ : batch_ / 2;
    const ob::PlannerTerminationCondition step([&ptc, &polls, limit] { return ptc() || ++polls > limit; });
    if (grow) growRoadmap(step, work[0]);
    else expandRoadmap(step, work);
    grow = !grow;
  }
  if (!satisfied) {
    ob::PathPtr candidate;
    maybeConstructSolution(startM_, goalM_, candidate);
    if (candidate) solution = candidate;
  }
  si_->freeStates(work);
  if (!solution) return ob::PlannerStatus::TIMEOUT;
  ob::PlannerSolution psol(solution);
  psol.setPlannerName(getName());
  psol.setOptimized(opt_, bestCost_, satisfied);
  pdef_->addSolutionPath(psol);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace weldcell::planning::detail
