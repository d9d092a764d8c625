#include "project/StopConfigurations.hpp"

#include "project/CellCollision.hpp"

namespace weldcell::project {

Result<planning::NamedGoal> stopConfigurations(const CellModel& model, const collision::CollisionWorld& world,
                                               const std::string& name) {
  if (name == "home") return planning::NamedGoal{"home", {model.home}};
  auto goals = planningGoals(model, world, {name});
  if (!goals) return goals.error();
  if (goals->front().configurations.empty())
    return Error::failed("goal '" + name + "' has no IK solution within the limits and free of collisions");
  return std::move(goals->front());
}

}  // namespace weldcell::project
