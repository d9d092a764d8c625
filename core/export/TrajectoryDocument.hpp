#pragma once
/// @file
/// @brief TrajectoryDocument: a timed trajectory with everything the writers need (TCP per
/// sample in the robot base frame, tool, costs, dense-check verdict) — what the JSON
/// trajectory file holds, so that RAPID/CSV can be written from it without the project.

#include <array>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "planning/PlanningTypes.hpp"

namespace weldcell::exporting {

using geometry::Pose;
using planning::Trajectory;

struct ToolInfo {
  std::string name = "tWeldTorch";
  Pose T_flange_tcp = Pose::Identity();
  double mass = 2.0;                                    ///< [kg]
  Eigen::Vector3d cog = Eigen::Vector3d(0, 0, 0.1);     ///< [m] in the flange frame
};

struct TrajectoryCosts {
  std::string planner;
  std::string objective;
  double planningTime = 0.0;  ///< [s]
  double icPos = 0.0;         ///< [m rad]
  double icOrient = 0.0;      ///< [rad]
  double jointLength = 0.0;   ///< [rad]
  double tcpLength = 0.0;     ///< [m]
  double duration = 0.0;      ///< [s]
};

struct CheckVerdict {
  bool performed = false;
  bool passed = false;
  std::string summary;
  /// Read from a trajectory file: a record, not a proof. Writers refuse it (re-check with
  /// exporting::recheck, or override).
  bool fromFile = false;
};

struct TrajectoryDocument {
  std::string robotName;
  Trajectory trajectory;
  std::vector<std::array<double, 7>> tcp;  ///< per point: [x, y, z, qw, qx, qy, qz], base frame [m]
  ToolInfo tool;
  TrajectoryCosts costs;
  CheckVerdict check;
  /// Set by a writer when it exported despite a failed or missing check (recorded in the file).
  bool checkOverridden = false;
};

/// @brief Document from a trajectory: computes the TCP of every sample (FK * T_flange_tcp).
[[nodiscard]] TrajectoryDocument makeDocument(const kinematics::RobotModel& robot, const ToolInfo& tool,
                                              const Trajectory& trajectory);
/// @brief Document from a plan result: trajectory, costs and the dense-check verdict.
[[nodiscard]] TrajectoryDocument makeDocument(const kinematics::RobotModel& robot, const ToolInfo& tool,
                                              const planning::PlanResult& result, const std::string& planner,
                                              const std::string& objective);

/// @brief Ok when the dense check passed in this process; otherwise (failed, not run, or only
/// recorded in the file read) an error telling the user how to re-check or override.
/// With `force` it succeeds and marks the document overridden.
Status exportAllowed(TrajectoryDocument& doc, bool force);

/// @brief The header line writers put in their comment when overridden, else empty.
[[nodiscard]] std::string overrideNote(const TrajectoryDocument& doc);

}  // namespace weldcell::exporting
