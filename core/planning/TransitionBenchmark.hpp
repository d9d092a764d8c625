#pragma once
/// @file
/// @brief The planning benchmark of issue 5: each planner over many seeds on a sequence of
/// transitions (home -> goal 1 -> goal 2 -> ...), with solve and total times kept apart.

#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/Progress.hpp"
#include "planning/PlanSequence.hpp"
#include "planning/PlanningTypes.hpp"

namespace weldcell::planning {

struct TransitionBenchmarkSpec {
  std::vector<PlannerType> planners{PlannerType::BiTRRT, PlannerType::RRTConnect};
  JointVector home;
  std::vector<NamedGoal> goals;  ///< visited in order; each leg starts where the previous one ended
  int seeds = 50;                ///< seed s = 1..seeds; leg i of seed s plans with seed 1000 s + i
  PlanRequest base;              ///< objective, time limit (the "within" budget), settings
};

/// @brief Distribution of one time [s] over every plan of a planner.
struct TimeStats {
  double median = 0, p90 = 0, max = 0, mean = 0;
};

struct PlannerBenchmark {
  PlannerType planner = PlannerType::BiTRRT;
  int plans = 0;
  int solved = 0;          ///< status Success: found within the time limit and passed the dense check
  TimeStats solve;         ///< PlanResult::planningTime: the planner's solve(), wall clock (what the targets mean)
  TimeStats solveCpu;      ///< PlanResult::planningCpuTime: the same in CPU time (robust on a loaded machine)
  TimeStats total;         ///< PlanResult::totalTime: setup + solve + simplify + timing + dense check
  std::string firstFailure;  ///< "seed 3, home -> g1: ..." (empty when every plan succeeded)
};

[[nodiscard]] TimeStats timeStats(std::vector<double> seconds);

/// @brief Runs every planner x seed x leg; a failed leg's successor starts at the failed goal's
/// first configuration. Cancellable between plans (what is done so far is returned).
[[nodiscard]] std::vector<PlannerBenchmark> benchmarkTransitions(const collision::CollisionWorld& world,
                                                                 const geometry::Pose& T_flange_tcp,
                                                                 const TransitionBenchmarkSpec& spec,
                                                                 const Progress& progress = Progress::none());

}  // namespace weldcell::planning
