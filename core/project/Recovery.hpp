#pragma once
/// @file
/// @brief Autosave: the recovery file of a project (its unsaved edits, written atomically
/// every few minutes), found after a crash when it is newer than the project, and loaded.
///
/// The recovery file of `cell.wcell` is `cell.wcell.recovery` next to it: a complete project
/// file (same format), so relative paths resolve as for the project. A successful save
/// removes it.

#include <filesystem>
#include <optional>

#include "common/Result.hpp"
#include "project/Cell.hpp"

namespace weldcell::project {

/// @brief `path` + ".recovery".
[[nodiscard]] std::filesystem::path recoveryPathFor(const std::filesystem::path& project);

/// @brief Writes `cell` as the recovery file of `project` (atomically; the project is untouched).
Status writeRecovery(const Cell& cell, const std::filesystem::path& project);

/// @brief The recovery file of `project` when it exists and is newer than the project (or the
/// project no longer exists); nullopt otherwise.
[[nodiscard]] std::optional<std::filesystem::path> findNewerRecovery(const std::filesystem::path& project);

/// @brief Loads the recovery file of `project` as that project (sourcePath = `project`);
/// errors name the recovery file.
Result<Cell> loadRecovery(const std::filesystem::path& project);

/// @brief Removes the recovery file (after a save, or when the user declines to recover).
void discardRecovery(const std::filesystem::path& project);

}  // namespace weldcell::project
