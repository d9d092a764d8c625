#pragma once
/// @file
/// @brief Where a single transition starts or ends: "home" or a goal of the cell by name, as
/// the configurations the planner may use. Shared by the planning panel and `weldcell-cli plan`.

#include <string>

#include "collision/CollisionWorld.hpp"
#include "common/Result.hpp"
#include "planning/PlanSequence.hpp"
#include "project/CellModel.hpp"

namespace weldcell::project {

/// @brief "home" -> the home configuration; a goal's name -> its usable IK solutions (within
/// the joint limits and collision-free in `world`, preferred first). Errors: no goal of that
/// name (NotFound, naming the cell file); a goal without a usable solution (Failed:
/// "goal '<name>' has no IK solution within the limits and free of collisions").
Result<planning::NamedGoal> stopConfigurations(const CellModel& model, const collision::CollisionWorld& world,
                                               const std::string& name);

}  // namespace weldcell::project
