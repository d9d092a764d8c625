#pragma once
/// @file
/// @brief The planning job the panel runs off the GUI thread: on a snapshot of the cell, one
/// transition (from home or a goal to a goal, as `weldcell-cli plan`) or the whole sequence
/// home -> goal 1 -> ... (project::planCellSequence, as `weldcell-cli demo`), then the
/// failing spans of the dense check and the TCP path for the view. Qt-free.

#include <memory>
#include <string>

#include "collision/CollisionWorld.hpp"
#include "common/Progress.hpp"
#include "widgets/planning/PlannedPath.hpp"

namespace weldcell::widgets {

struct PlanJobSpec {
  std::shared_ptr<const project::CellModel> model;
  planning::PlanRequest request;  ///< planner, objective, time limit, seed, settings (start/goals ignored)
  bool sequence = false;
  bool returnHome = false;        ///< sequence: a last leg back home
  std::string from = "home";      ///< transition: "home" or a goal name
  std::string to;                 ///< transition: a goal name (or "home")
};

/// @brief Completes a planned `path` for the view: each leg's start time (result.legs), where a
/// failed dense check fails (planning::failingSpans with `check`) and the TCP path in the world.
void finishPlannedPath(PlannedPath& path, const collision::CollisionWorld& world, const planning::CheckSettings& check,
                       const Progress& progress = Progress::none());

/// @brief Runs the job; a setup failure (no cell, unknown goal, no IK solution) gives a path
/// with result.ok false, no legs and result.message saying why.
[[nodiscard]] PlannedPath runPlanJob(const PlanJobSpec& spec, const Progress& progress = Progress::none());

/// @brief A one-leg path through given joint waypoints (not planned: planning::finishPath
/// times it, measures its costs and checks it densely), named "from -> to". For previews of
/// known motions and for tests.
[[nodiscard]] PlannedPath pathThroughWaypoints(const std::shared_ptr<const project::CellModel>& model,
                                               const std::vector<kinematics::JointVector>& waypoints,
                                               const std::string& from, const std::string& to);

}  // namespace weldcell::widgets
