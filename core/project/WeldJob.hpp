#pragma once
/// @file
/// @brief The main job as one core function, run alike by the GUI and the CLI: registration of
/// the real workpiece (when clouds are given) moves the virtual one and its goals, then the weld
/// program (weld paths, transitions, timing, the dense check, WeldProgramPlanner.hpp) is made
/// and written (RAPID with ArcWelding instructions, CSV, JSON) — only when it is whole and
/// checked, unless forced.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "perception/PointCloud.hpp"
#include "perception/Registration.hpp"
#include "project/CellModel.hpp"
#include "project/WeldProgramPlanner.hpp"

namespace weldcell::project {

enum class ProgramFormat { Rapid, Csv, Json };
[[nodiscard]] const char* extension(ProgramFormat f);  ///< ".mod", ".csv", ".json"
[[nodiscard]] Result<ProgramFormat> parseProgramFormat(const std::string& text);  ///< "rapid", "csv", "json"

struct WeldJobOptions {
  /// Clouds of the real cell (world frame, e.g. captureCell or captureCellLive); empty: no
  /// registration, the workpiece stays where the cell has it.
  std::vector<perception::PointCloud> clouds;
  /// Registration settings; empty: cellRegistrationSettings(model).
  std::optional<perception::RegistrationSettings> registration;
  WeldProgramOptions program;
  std::filesystem::path outDir;   ///< empty: nothing is written
  std::string stem = "weldcell";  ///< files <stem>.mod/.csv/.json
  std::vector<ProgramFormat> formats{ProgramFormat::Rapid, ProgramFormat::Csv, ProgramFormat::Json};
  bool force = false;  ///< write a program that failed its check or a weld speed (recorded in the files)
};

struct WeldJobResult {
  std::optional<perception::RegistrationResult> registration;
  CellModel model;  ///< the cell as welded (workpiece and goals at the registered pose)
  WeldProgramPlan plan;
  std::vector<std::filesystem::path> written;
  double registrationTime = 0.0, programTime = 0.0, exportTime = 0.0;  ///< wall time of each stage [s]
};

/// @brief Registration (optional) -> weld program -> export. Errors: bad input, a registration
/// that did not converge (nothing moved, nothing written), cancellation, a failed write. A
/// program that is not whole or not checked returns with plan.ok = false and writes nothing
/// (unless force).
[[nodiscard]] Result<WeldJobResult> runWeldJob(const CellModel& model, const WeldJobOptions& options,
                                               const Progress& progress = Progress::none());

}  // namespace weldcell::project
