#include "export/ExportGate.hpp"

#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::exporting {

planning::CheckReport recheck(TrajectoryDocument& doc, const collision::CollisionWorld& world,
                              const Pose& T_flange_tcp, const RecheckOptions& options) {
  const auto& robot = world.robot();
  planning::CheckReport report;
  if (doc.trajectory.jointNames != robot.activeJointNames()) {
    report.passed = false;
    report.issues.push_back({planning::CheckIssue::Kind::Format, 0.0,
                             "the trajectory's joint_names are not those of robot '" + robot.name + "'"});
  } else {
    report = planning::checkTrajectory(world, T_flange_tcp, doc.trajectory, options.check);
  }
  doc.check = {true, report.passed, report.summary(), false};
  doc.checkOverridden = false;  // an override read from the file does not carry over; the writer decides again
  if (report.passed) {
    doc.tcp.clear();
    for (const auto& p : doc.trajectory.points)
      doc.tcp.push_back(geometry::toXyzQuat(kinematics::forwardKinematics(robot, p.q) * T_flange_tcp));
  }
  return report;
}

}  // namespace weldcell::exporting
