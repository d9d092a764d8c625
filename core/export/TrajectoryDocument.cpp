#include "export/TrajectoryDocument.hpp"

#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::exporting {

TrajectoryDocument makeDocument(const kinematics::RobotModel& robot, const ToolInfo& tool, const Trajectory& trajectory) {
  TrajectoryDocument doc;
  doc.robotName = robot.name;
  doc.trajectory = trajectory;
  if (doc.trajectory.jointNames.empty()) doc.trajectory.jointNames = robot.activeJointNames();
  doc.tool = tool;
  doc.tcp.reserve(trajectory.points.size());
  for (const auto& p : trajectory.points)
    doc.tcp.push_back(geometry::toXyzQuat(kinematics::forwardKinematics(robot, p.q) * tool.T_flange_tcp));
  doc.costs.duration = trajectory.duration();
  return doc;
}

TrajectoryDocument makeDocument(const kinematics::RobotModel& robot, const ToolInfo& tool,
                                const planning::PlanResult& r, const std::string& planner, const std::string& objective) {
  TrajectoryDocument doc = makeDocument(robot, tool, r.trajectory);
  doc.costs = {planner, objective, r.planningTime, r.icPos, r.icOrient, r.jointLength, r.tcpLength,
               r.duration};
  doc.check = {true, r.check.passed, r.check.summary()};
  return doc;
}

Status exportAllowed(TrajectoryDocument& doc, bool force) {
  if (doc.check.performed && doc.check.passed && !doc.check.fromFile) return {};
  if (force) {
    doc.checkOverridden = true;
    return {};
  }
  if (!doc.check.performed)
    return Error::failed("the trajectory has not been densely checked: run `weldcell-cli check` or pass --force to export anyway");
  if (doc.check.fromFile)
    return Error::failed("the dense check recorded in the trajectory file is not trusted: re-check it against the cell "
                         "(export --project CELL.wcell) or pass --force to export anyway");
  return Error::failed("the trajectory failed the dense check (" + doc.check.summary +
                       "): refusing to export; pass --force to override");
}

std::string overrideNote(const TrajectoryDocument& doc) {
  if (!doc.checkOverridden) return {};
  if (doc.check.fromFile)
    return "WARNING: exported with --force without re-running the dense check (the file records: " +
           (doc.check.performed ? doc.check.summary : std::string("not run")) + ")";
  return "WARNING: exported with --force although the dense check " +
         std::string(doc.check.performed ? "failed: " + doc.check.summary : "was not run");
}

}  // namespace weldcell::exporting
