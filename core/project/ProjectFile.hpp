#pragma once
/// @file
/// @brief Loading and saving a Cell as a project file (.wcell, versioned JSON).
///
/// Format: doc/PROJECT_FORMAT.md. `"format": "weldcell-project"`, `"version": 2`; lengths in
/// metres, angles in degrees (keys end in `_deg`); paths relative to the project file.

#include <filesystem>
#include <string>

#include "common/Result.hpp"
#include "project/Cell.hpp"

namespace weldcell::project {

/// @brief The newest format version this build reads and the one it writes.
[[nodiscard]] int currentProjectVersion();

/// @brief Reads a project file. Paths in the Cell are absolute (resolved against the file's folder).
///
/// Older versions are migrated; unknown members are kept in the Cell's UnknownFields. Every
/// error names the file and the field: "cell.wcell: sensors[1].intrinsics.fx: must be
/// positive"; corrupt JSON gives the line and column; a future version is refused.
/// Does not open the URDF or meshes the cell names (see CellModel).
Result<Cell> loadProject(const std::filesystem::path& path);

/// @brief Parses project text as if it were the file `path` (for tests, the GUI's paste).
Result<Cell> parseProject(const std::string& text, const std::filesystem::path& path);

/// @brief Serialises a Cell as the current version, paths relative to `path`'s folder.
///
/// The text is checked by reading it back (what cannot be loaded is not written); the error
/// names the field.
Result<std::string> serializeProject(const Cell& cell, const std::filesystem::path& path);

/// @brief Writes the project atomically (temporary file, fsync, rename); the previous file is
/// kept as `path.bak`. On any failure the existing file is left untouched; after a successful
/// save the recovery file (Recovery.hpp) is removed.
Status saveProject(const Cell& cell, const std::filesystem::path& path);

}  // namespace weldcell::project
