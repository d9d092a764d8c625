#pragma once
/// @file
/// @brief Joint-space motion planning between weld sections (OMPL inside): validity from the
/// collision world, BiTRRT (default) and its rivals on the paper's integral costs, then
/// simplification, time parameterisation and the dense re-check.

#include "collision/CollisionWorld.hpp"
#include "common/Progress.hpp"
#include "planning/PlanningTypes.hpp"

namespace weldcell::planning {

/// @brief Plans from request.start to one of request.goals and returns a checked, timed
/// trajectory, or a status saying why not (bad start/goal, no solution in time, cancelled,
/// dense check failed). Never throws for bad input; the time limit always holds for the
/// planner stage.
///
/// Reproducibility and threads: OMPL's seed is process-global, so plan() holds a process-wide
/// lock while it seeds OMPL, plans and simplifies; concurrent calls are safe but serialised.
/// Every planner runs in the calling thread (PRMstar too: its roadmap grows in fixed batches
/// with a solution check after each), so one seed reproduces the path whenever the run ends by
/// itself — the first solution (BiTRRT, RRTConnect, any planner with stopAtFirstSolution) or
/// maxIterations. An anytime run stopped by timeLimit depends on how much the machine did.
/// `world` is copied, so the caller's instance is never touched. A path that passes the
/// planner's joint-resolution motion checks but fails the dense check on a collision (rare:
/// the dense check also steps <= 1 mm of TCP travel) is planned again, at most twice, with
/// seeds derived from request.seed; planningTime sums the attempts.
[[nodiscard]] PlanResult plan(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                              const PlanRequest& request, const Progress& progress = Progress::none());

/// @brief The post-planning half of plan(): time-parameterises `waypoints`, measures lengths
/// and integral costs (target: the TCP pose at waypoints.back()), and runs the dense check.
/// Sets status Success or CheckFailed. Useful for paths that come from elsewhere.
[[nodiscard]] PlanResult finishPath(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                                    const std::vector<JointVector>& waypoints, const PlanSettings& settings);

}  // namespace weldcell::planning
