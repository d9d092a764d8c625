#include "export/SequenceDocument.hpp"

namespace weldcell::exporting {

TrajectoryDocument makeSequenceDocument(const kinematics::RobotModel& robot, const ToolInfo& tool,
                                        const planning::SequenceResult& seq, const std::string& planner,
                                        const std::string& objective) {
  TrajectoryDocument doc = makeDocument(robot, tool, seq.trajectory);
  doc.costs.planner = planner;
  doc.costs.objective = objective;
  for (const auto& l : seq.legs) {
    doc.costs.planningTime += l.planningTime;
    doc.costs.icPos += l.icPos;
    doc.costs.icOrient += l.icOrient;
    doc.costs.jointLength += l.jointLength;
    doc.costs.tcpLength += l.tcpLength;
  }
  doc.costs.duration = seq.trajectory.duration();
  // planSequence checks the joined trajectory once every leg planned (the last leg is then a success)
  const bool checked = !seq.legs.empty() && seq.legs.back().ok();
  doc.check = {checked, checked && seq.check.passed, checked ? seq.check.summary() : seq.message};
  return doc;
}

}  // namespace weldcell::exporting
