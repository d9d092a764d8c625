#pragma once
/// @file
/// @brief Where along a timed trajectory the dense check fails: time spans (not only the first
/// time of each kind, as CheckReport gives) of position-limit, velocity, acceleration and
/// collision failures — what a timeline paints red.

#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "planning/TrajectoryCheck.hpp"

namespace weldcell::planning {

/// @brief A time interval over which one kind of check fails.
struct CheckSpan {
  CheckIssue::Kind kind = CheckIssue::Kind::Collision;
  double t0 = 0.0;  ///< [s] start of the first failing sample interval
  double t1 = 0.0;  ///< [s] end of the last one (t1 >= t0)
  std::string message;  ///< the first failure inside the span, e.g. "collision link_4-post"
};

/// @brief Every span where the trajectory fails, sorted by start time; spans of one kind that
/// touch are merged. The same tests and step bounds as checkTrajectory (joint steps <=
/// settings.maxJointStep and TCP steps <= settings.maxTcpStep between samples), but every
/// failing sample interval is recorded instead of the first of each kind. Inside a collision
/// span only the samples are queried (its end is found at sample resolution). A trajectory
/// whose format is invalid (sizes, time order) gives one Format span over its whole length.
[[nodiscard]] std::vector<CheckSpan> failingSpans(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                                                  const Trajectory& trajectory, const CheckSettings& settings = {});

}  // namespace weldcell::planning
