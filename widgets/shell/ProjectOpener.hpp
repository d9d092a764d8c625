#pragma once
/// @file
/// @brief Opening a project file for the GUI: the core's loader, errors as text.

#include <QString>
#include <memory>

#include "common/Progress.hpp"
#include "project/CellModel.hpp"

namespace weldcell::widgets {

struct ProjectOpenResult {
  std::shared_ptr<project::CellModel> model;  ///< null on failure
  QString message;                            ///< the reason on failure, naming the file
  [[nodiscard]] bool ok() const { return model != nullptr; }
};

/// @brief Loads the project and every resource it names (robot, tool, meshes).
ProjectOpenResult openProjectFile(const QString& path, const Progress& progress = Progress::none());

/// @brief Loads the resources of a cell recovered from its autosave (project/Recovery.hpp).
ProjectOpenResult openRecoveredProject(const project::Cell& cell);

}  // namespace weldcell::widgets
