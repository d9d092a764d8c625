#pragma once
/// @file
/// @brief The transitions of a cell's planner comparison (paper Figs. 5 and 7): home -> a,
/// a -> b, ... through named goals, each with every usable IK configuration as its goal set.
///
/// Header-only for the same reason as CellCollision.hpp (core/project does not link planning).

#include <string>
#include <vector>

#include "planning/ComparisonStudy.hpp"
#include "project/CellCollision.hpp"

namespace weldcell::project {

/// @brief Transitions "home->a", "a->b", ... through `goalNames` (empty: every goal of the
/// cell, in order). A transition starts at the first (preferred) configuration of the previous
/// stop. Errors name the cell and the goal: unknown, or without a usable IK solution.
inline Result<std::vector<planning::Transition>> comparisonTransitions(const CellModel& model,
                                                                      const collision::CollisionWorld& world,
                                                                      std::vector<std::string> goalNames = {}) {
  if (goalNames.empty())
    for (const auto& g : model.cell.goals) goalNames.push_back(g.name);
  if (goalNames.empty()) return Error::invalid(model.cell.sourcePath.string() + ": the cell has no goals");
  auto goals = planningGoals(model, world, goalNames);
  if (!goals) return goals.error();
  std::vector<planning::Transition> out;
  std::string prevName = "home";
  kinematics::JointVector prev = model.home;
  for (const auto& g : *goals) {
    if (g.configurations.empty())
      return Error::failed(model.cell.sourcePath.string() + ": goal '" + g.name +
                           "' has no IK solution within the limits and free of collisions");
    out.push_back({prevName + "->" + g.name, prev, g.configurations});
    prevName = g.name;
    prev = g.configurations.front();
  }
  return out;
}

}  // namespace weldcell::project
