#pragma once
/// @file
/// @brief PlannedPath: what the planning panel produces and the timeline, the plots and the
/// export dialog consume — a planned transition or sequence on a snapshot of the cell, with
/// its dense check, where along it the check fails, and the TCP path in the world.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "export/TrajectoryDocument.hpp"
#include "planning/CheckSpans.hpp"
#include "planning/PlanSequence.hpp"
#include "project/CellModel.hpp"

namespace weldcell::project {
struct WeldProgramPlan;
}

namespace weldcell::widgets {

/// @brief A span of the trajectory with the arc on: one weld of a section's pass.
struct ArcSpan {
  double t0 = 0.0, t1 = 0.0;  ///< [s]
  double speed = 0.0;         ///< [m/s] the procedure's travel speed
  std::string section;        ///< "b0_crown_heel"
  int pass = 0;
};

struct PlannedPath {
  std::shared_ptr<const project::CellModel> model;  ///< the cell it was planned on
  bool sequence = false;            ///< planSequence (home -> goal 1 -> ...) or one transition
  std::string planner, objective;   ///< as the core names them ("BiTRRT", "c_pos")
  std::uint32_t seed = 0;
  planning::SequenceResult result;  ///< one leg for a transition; trajectory and dense check
  bool checkPerformed = false;      ///< result.check was run (false when a leg failed to plan)
  std::vector<planning::CheckSpan> spans;  ///< where the trajectory fails the check
  std::vector<double> legStart;     ///< [s] start of each planned leg in result.trajectory
  std::vector<Eigen::Vector3d> tcpWorld;  ///< TCP per trajectory point, world frame [m]
  /// The weld program this path plays (widgets/weld/WeldJobs.hpp), null for transitions only.
  std::shared_ptr<const project::WeldProgramPlan> weld;
  std::vector<ArcSpan> arcSpans;  ///< the welds, in time order (empty without `weld`)

  /// @brief The arc-on span at time t [s], or null.
  [[nodiscard]] const ArcSpan* arcAt(double t) const {
    for (const auto& a : arcSpans)
      if (t >= a.t0 && t <= a.t1) return &a;
    return nullptr;
  }

  [[nodiscard]] const planning::Trajectory& trajectory() const { return result.trajectory; }
  [[nodiscard]] bool hasTrajectory() const { return !result.trajectory.empty(); }
  /// @brief Planned every leg and passed the dense check.
  [[nodiscard]] bool passed() const { return result.ok && checkPerformed && result.check.passed; }
  /// @brief "passed (N states checked)", the first failure, or why nothing was checked.
  [[nodiscard]] std::string verdict() const;
  /// @brief The export document (core/export) of the trajectory with costs and verdict.
  [[nodiscard]] exporting::TrajectoryDocument document() const;
};

}  // namespace weldcell::widgets
