#pragma once
/// @file
/// @brief The dense re-check of a timed trajectory: joint limits, velocities, accelerations
/// and collisions at <= 0.5 deg joint steps and <= 1 mm TCP steps. Nothing is exported
/// that fails it (unless the user overrides, which the export records).

#include <optional>
#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/Units.hpp"
#include "planning/Trajectory.hpp"

namespace weldcell::planning {

struct CheckSettings {
  double maxJointStep = units::degToRad(0.5);  ///< [rad] between checked states
  double maxTcpStep = 1e-3;                                     ///< [m] between checked states
  double limitTolerance = 1e-9;                                 ///< [rad] on position limits
  double rateTolerance = 1e-6;                                  ///< relative, on velocity/acceleration limits
  /// The end of the previous segment: the trajectory must start there (within startTolerance).
  std::optional<JointVector> expectedStart;
  double startTolerance = 1e-6;  ///< [rad] per joint
  /// Interpolated states per sample interval at most; a larger jump is an issue, not a hang.
  int maxStatesPerInterval = 200'000;
};

struct CheckIssue {
  enum class Kind { Format, Start, PositionLimit, Velocity, Acceleration, Collision };
  Kind kind = Kind::Format;
  double t = 0.0;  ///< [s] first time of the issue
  std::string message;
};

struct CheckReport {
  bool passed = false;
  std::vector<CheckIssue> issues;  ///< the first issue of each kind, in time order
  std::size_t statesChecked = 0;   ///< collision-checked configurations
  double maxJointStep = 0.0;       ///< [rad] largest step actually used
  double maxTcpStep = 0.0;         ///< [m] largest step actually used
  /// @brief "passed (N states)" or the first issue, e.g. "t = 1.234 s: collision link_4-post".
  [[nodiscard]] std::string summary() const;
};

/// @brief Checks every sample and, between samples, linearly interpolated states dense
/// enough for both step bounds. Accelerations are finite differences of qd. With
/// settings.expectedStart, a start elsewhere is an issue (Kind::Start).
[[nodiscard]] CheckReport checkTrajectory(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                                          const Trajectory& trajectory, const CheckSettings& settings = {});

[[nodiscard]] const char* toString(CheckIssue::Kind k);

}  // namespace weldcell::planning
