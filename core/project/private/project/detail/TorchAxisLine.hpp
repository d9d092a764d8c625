#pragma once
/// @file
/// @brief Internal: the approach and retract lines of a weld — the TCP moved back along the
/// torch axis from a weld end, with a joint solution at each step in the weld's configuration.

#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/Result.hpp"
#include "project/CellModel.hpp"
#include "weld/WeldProgram.hpp"

namespace weldcell::project::detail {

/// @brief Targets from `atSeam` (first, its q kept) back `distance` [m] along its torch axis in
/// steps of at most `step`, each solved nearest the previous in the same arm configuration,
/// within the limits and collision-free. The error names `what` and where the line fails.
[[nodiscard]] Result<std::vector<weld::ProgramTarget>> torchAxisLine(const CellModel& model,
                                                                     const collision::CollisionWorld& world,
                                                                     const geometry::Pose& T_base_part,
                                                                     const weld::ProgramTarget& atSeam, double distance,
                                                                     double step, const std::string& what);

}  // namespace weldcell::project::detail
