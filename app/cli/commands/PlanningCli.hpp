#pragma once
/// @file
/// @brief Shared by the plan, check, compare and export subcommands: a loaded project with its
/// collision world and goal configurations, and JSON helpers (degrees at the CLI).

#include <nlohmann/json.hpp>

#include <numbers>
#include <optional>
#include <string>

#include "Command.hpp"
#include "project/CellCollision.hpp"
#include "project/StopConfigurations.hpp"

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

/// @brief "home" or a goal name -> its configurations (project::stopConfigurations); a goal
/// without a usable IK solution is named with the project file, as the CLI's errors are.
inline Result<planning::NamedGoal> resolveStop(const PlanningProject& p, const std::string& name) {
  auto g = project::stopConfigurations(p.model, *p.world, name);
  if (!g && g.error().code == Error::Code::Failed) return g.error().withContext(p.model.cell.sourcePath.string());
  return g;
}

inline nlohmann::ordered_json degreesJson(const kinematics::JointVector& q) {
  auto a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < q.size(); ++i) a.push_back(q[i] * 180.0 / std::numbers::pi);
  return a;
}

}  // namespace weldcell::cli
