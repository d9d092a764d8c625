#pragma once
/// @file
/// @brief The weld program of a cell: for each weld section (and each pass of its procedure),
/// the weld path on the seam, its rotation map and the optimised joint path, the approach and
/// retract lines along the torch axis, and the transitions between one retract and the next
/// approach planned by the cell's planner on the paper's integral cost; all timed (the welds at
/// the procedure's speed), joined and densely checked.

#include <optional>
#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "planning/PlanningTypes.hpp"
#include "project/CellModel.hpp"
#include "weld/RotationOptimiser.hpp"
#include "weld/WeldProgram.hpp"

namespace weldcell::project {

struct WeldProgramOptions {
  /// Section ids ("b0_crown_heel") to weld, in this order; empty: programSections(model).
  std::vector<std::string> sections;
  /// Reorder the sections (nearest next approach first, from home) to shorten the transitions.
  bool reorder = false;
  bool returnHome = true;  ///< a last transition back to the home configuration
  weld::RotationSampling rotations;
  /// Collision-check every cell of the rotation maps (to show them). false: only where the
  /// optimal path goes (weld::optimiseRotationLazy, the same paths, far fewer checks).
  bool fullMaps = false;
  weld::OptimiserSettings optimiser;
  double tcpAcceleration = 0.5;  ///< [m/s^2] of the linear moves' speed ramps
  double lineStep = 0.005;       ///< [m] between the IK targets of the approach and retract lines
  double weldSampleDt = 0.1;     ///< [s] trajectory sample period during welds (plus every path point)
  /// The transitions' planner request (start and goals are set here); empty: the cell's (planRequestFromCell).
  std::optional<planning::PlanRequest> transitions;
};

/// @brief One pass of one section: the path, its map and the optimised (or followed) joint path.
struct SectionWeld {
  std::string id;    ///< the section's id
  int section = -1;  ///< index into CellModel::sections
  int pass = 0;
  weld::WeldPath path;
  weld::RotationMap map;
  weld::WeldSolution solution;
  /// The section has the operator's rotation curve (Workpiece::rotationCurves) and `solution`
  /// comes from it, never from the optimiser: one piece following it, or — the curve refused
  /// or its approach or retract line blocked — no piece and one gap over the whole path whose
  /// reason gives the seam position and the cause.
  bool operatorCurve = false;
};

struct WeldProgramPlan {
  weld::WeldProgram program;
  std::vector<SectionWeld> welds;              ///< in program order
  std::vector<std::string> transitionNames;    ///< "home -> b0_crown_heel", ...
  std::vector<planning::PlanResult> transitions;
  /// Every section welded (whole or in pieces) and every transition planned: the program is all there.
  bool complete = false;
  bool ok = false;      ///< complete, the dense check passed and every weld speed held
  std::string message;  ///< the first problem, naming the section and the seam span; "" when ok
};

/// @brief The path, map and optimised joint path of pass `pass` of section `sectionIndex`;
/// a section with the operator's rotation curve follows it (weld::followRotationCurve) instead,
/// see SectionWeld::operatorCurve. `near`: the configuration the weld should start close to
/// (default: home).
/// Errors: a mesh workpiece (no sections), an index out of range, an invalid procedure or pass
/// (naming the section and the field), cancellation.
[[nodiscard]] Result<SectionWeld> planSectionWeld(const CellModel& model, const collision::CollisionWorld& world,
                                                  int sectionIndex, int pass, const WeldProgramOptions& options = {},
                                                  const std::optional<kinematics::JointVector>& near = std::nullopt,
                                                  const Progress& progress = Progress::none());

/// @brief Every section's id in the workpiece's program order (Workpiece::programOrder, then
/// the sections it does not name in their own order), skipped ones included (the program tree).
[[nodiscard]] std::vector<std::string> orderedSections(const CellModel& model);

/// @brief The ids of the sections the program welds, in the workpiece's program order
/// (Workpiece::programOrder, then the sections it does not name in their own order), the
/// skipped ones left out; ids naming no section are ignored.
[[nodiscard]] std::vector<std::string> programSections(const CellModel& model);

/// @brief The index of the section with this id, or an error listing the ids.
[[nodiscard]] Result<int> findSection(const CellModel& model, const std::string& id);

/// @brief The whole program (see the file comment): options.sections, or programSections(model)
/// when that is empty. Errors are bad input (as planSectionWeld, an unknown section id, every
/// section skipped) or cancellation; a section that cannot be welded, a transition the
/// planner cannot find or a failed dense check give a plan with ok = false and the message.
[[nodiscard]] Result<WeldProgramPlan> planWeldProgram(const CellModel& model, const collision::CollisionWorld& world,
                                                      const WeldProgramOptions& options = {},
                                                      const Progress& progress = Progress::none());

}  // namespace weldcell::project
