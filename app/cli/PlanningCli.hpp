#pragma once
/// @file
/// @brief Shared by the plan, check, compare, bench, export and weld-path subcommands: a loaded
/// project with its collision world and goal configurations, the planner options, and JSON
/// helpers (degrees at the CLI).

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "common/Units.hpp"
#include "CliOptions.hpp"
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

/// @brief The --objective help of the commands that take one.
inline constexpr const char* kObjectiveHelp =
    "c_pos, c_orient, length or weighted: w_pos c_pos + w_orient c_orient with the cell's weights "
    "(default: the cell's objective; integral_cost is weighted)";

/// @brief --objective: `text` empty keeps `objective` (the cell's).
inline Status parseObjectiveOption(const std::string& text, planning::ObjectiveType& objective) {
  if (text.empty()) return {};
  auto ob = planning::parseObjective(text);
  if (!ob) return ob.error().withContext("--objective");
  objective = *ob;
  return {};
}

/// @brief --planners: a comma list of planner names.
inline Result<std::vector<planning::PlannerType>> parsePlannerList(const std::string& text) {
  std::vector<planning::PlannerType> planners;
  for (const auto& n : splitList(text)) {
    auto pl = planning::parsePlanner(n);
    if (!pl) return pl.error().withContext("--planners");
    planners.push_back(*pl);
  }
  return planners;
}

inline nlohmann::ordered_json degreesJson(const kinematics::JointVector& q) {
  auto a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < q.size(); ++i) a.push_back(units::radToDeg(q[i]));
  return a;
}

}  // namespace weldcell::cli
