#pragma once
/// @file
/// @brief The door to a controller: before a trajectory is written for a robot, the dense check
/// runs again here against the cell (limits, velocity, acceleration, collisions at <= 0.5 deg
/// and <= 1 mm steps), and the start must be the previous segment's end.

#include <optional>

#include "collision/CollisionWorld.hpp"
#include "export/TrajectoryDocument.hpp"
#include "planning/TrajectoryCheck.hpp"

namespace weldcell::exporting {

struct RecheckOptions {
  planning::CheckSettings check;  ///< step bounds; check.expectedStart: the previous segment's end
};

/// @brief Re-runs the dense check of `doc` against `world` and replaces doc.check with its
/// verdict (performed, in this process); recomputes the TCP of every sample from the robot.
/// Joint names that are not the robot's fail the check. Returns the full report.
planning::CheckReport recheck(TrajectoryDocument& doc, const collision::CollisionWorld& world,
                              const Pose& T_flange_tcp, const RecheckOptions& options = {});

}  // namespace weldcell::exporting
