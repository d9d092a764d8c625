#pragma once
/// @file
/// @brief The two weld jobs the workbench runs off the GUI thread, Qt-free, on a snapshot of
/// the cell: the weld preview (every programmed section's passes: weld path, fully checked
/// rotation map and joint path, as project::planSectionWeld makes them — what the 3D view, the
/// optimisation map and the program tree show, redone after every edit) and the whole weld
/// program (project::planWeldProgram: welds, transitions, timing, the dense check) as a
/// PlannedPath the timeline, the plots and the export dialog play and write.

#include <memory>
#include <string>
#include <vector>

#include "common/Progress.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "widgets/planning/PlannedPath.hpp"

namespace weldcell::widgets {

/// @brief The weld preview of a cell.
struct WeldPreview {
  std::shared_ptr<const project::CellModel> model;
  std::vector<project::SectionWeld> welds;  ///< program order, each section's passes together
  std::string message;                      ///< why there is nothing (no cell, a mesh part, a bad procedure)
  /// @brief The weld of pass `pass` of the section with id `id`, or null.
  [[nodiscard]] const project::SectionWeld* find(const std::string& id, int pass = 0) const;
};

/// @brief The preview of every section of project::programSections(model) (skipped sections
/// left out), each pass from home. Cancelled: the welds done so far.
[[nodiscard]] WeldPreview runWeldPreview(std::shared_ptr<const project::CellModel> model,
                                         const Progress& progress = Progress::none());

/// @brief The whole program as a path: result.trajectory the program's, result.check its
/// dense check, legStart each segment's start, arcSpans its welds, `weld` the plan. A setup
/// failure gives a path with no trajectory and result.message saying why.
[[nodiscard]] PlannedPath runWeldProgramJob(std::shared_ptr<const project::CellModel> model,
                                            const Progress& progress = Progress::none());

}  // namespace weldcell::widgets
