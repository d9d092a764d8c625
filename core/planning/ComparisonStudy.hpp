#pragma once
/// @file
/// @brief The planner comparison (paper Figs. 5 and 7): planners x transitions x trials, each
/// trial recording success, planning time, joint and TCP path length, IC(c_pos), IC(c_orient)
/// and duration, plus its cost-vs-time curve; summaries with median and spread.

#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/Progress.hpp"
#include "planning/PlanningTypes.hpp"

namespace weldcell::planning {

struct Transition {
  std::string name;                ///< "home->b0_saddle_+y"
  JointVector start;
  std::vector<JointVector> goals;  ///< candidate goal configurations
};

struct ComparisonSpec {
  std::vector<PlannerType> planners = allPlanners();
  std::vector<Transition> transitions;
  int trials = 15;     ///< per planner and transition (the paper's 15)
  PlanRequest base;    ///< objective, time limit, settings; trial k uses seed base.seed + k
};

struct TrialRecord {
  PlannerType planner = PlannerType::BiTRRT;
  std::string transition;
  int trial = 0;
  std::uint32_t seed = 0;
  PlanStatus status = PlanStatus::NoSolution;
  double planningTime = 0, jointLength = 0, tcpLength = 0, icPos = 0, icOrient = 0, duration = 0;  ///< as in PlanResult
  std::vector<CostSample> costCurve;
  [[nodiscard]] bool success() const { return status == PlanStatus::Success; }
};

/// @brief Median and spread of one metric over the successful trials.
struct MetricSummary {
  int n = 0;
  double median = 0, p25 = 0, p75 = 0, min = 0, max = 0;
};

struct PlannerSummary {
  PlannerType planner = PlannerType::BiTRRT;
  int trials = 0;
  int successes = 0;
  MetricSummary planningTime, jointLength, tcpLength, icPos, icOrient, duration;
};

struct ComparisonResult {
  std::vector<TrialRecord> trials;
  std::vector<PlannerSummary> summary;  ///< one per planner, over every transition
};

[[nodiscard]] MetricSummary summarizeMetric(std::vector<double> values);
[[nodiscard]] std::vector<PlannerSummary> summarize(const std::vector<TrialRecord>& trials,
                                                    const std::vector<PlannerType>& planners);

/// @brief Runs every trial in order (planner-major); cancellable between and inside trials.
[[nodiscard]] ComparisonResult runComparison(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                                             const ComparisonSpec& spec, const Progress& progress = Progress::none());

}  // namespace weldcell::planning
