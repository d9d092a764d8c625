#pragma once
/// @file
/// @brief Shared by the plan, check, compare and export subcommands: a loaded project with its
/// collision world and goal configurations, and JSON helpers (degrees at the CLI).

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "Command.hpp"
#include "common/Units.hpp"
#include "project/CellCollision.hpp"

namespace weldcell::cli {

struct PlanningProject {
  project::CellModel model;
  std::optional<collision::CollisionWorld> world;
  planning::PlanRequest defaults;  ///< from the cell's planner settings
};

inline Result<PlanningProject> loadPlanningProject(const std::string& path) {
  auto model = project::loadCellModel(path);
  if (!model) return model.error();
  PlanningProject p;
  auto world = project::makeCollisionWorld(*model);
  if (!world) return world.error();
  auto defaults = project::planRequestFromCell(*model);
  if (!defaults) return defaults.error();
  p.model = std::move(*model);
  p.world = std::move(*world);
  p.defaults = *defaults;
  return p;
}

/// @brief "home" or a goal name -> its configurations (home: one; a goal: its usable IK solutions).
inline Result<planning::NamedGoal> resolveStop(const PlanningProject& p, const std::string& name) {
  if (name == "home") return planning::NamedGoal{"home", {p.model.home}};
  auto goals = project::planningGoals(p.model, *p.world, {name});
  if (!goals) return goals.error();
  auto g = goals->front();
  if (g.configurations.empty())
    return Error::failed(p.model.cell.sourcePath.string() + ": goal '" + name +
                         "' has no IK solution within the limits and free of collisions");
  return g;
}

inline nlohmann::ordered_json degreesJson(const kinematics::JointVector& q) {
  auto a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < q.size(); ++i) a.push_back(units::radToDeg(q[i]));
  return a;
}

}  // namespace weldcell::cli
