#pragma once
/// @file
/// @brief The export document of a planned sequence (home -> goal 1 -> ... of planSequence):
/// the joined trajectory, costs summed over the legs and the dense check of the whole.

#include <string>

#include "export/TrajectoryDocument.hpp"
#include "planning/PlanSequence.hpp"

namespace weldcell::exporting {

/// @brief Document of `seq.trajectory`; costs are the sums over seq.legs (planning time, IC
/// values, joint and TCP path lengths), the duration that of the joined trajectory, and the
/// verdict seq.check (performed only when every leg planned: planSequence checks the joined
/// trajectory then; otherwise the summary is seq.message).
[[nodiscard]] TrajectoryDocument makeSequenceDocument(const kinematics::RobotModel& robot, const ToolInfo& tool,
                                                      const planning::SequenceResult& seq, const std::string& planner,
                                                      const std::string& objective);

}  // namespace weldcell::exporting
