#include "shell/ProjectOpener.hpp"

namespace weldcell::widgets {

ProjectOpenResult openProjectFile(const QString& path) {
  auto model = project::loadCellModel(std::filesystem::path(path.toStdString()));
  if (!model.ok()) return {nullptr, QString::fromStdString(model.error().message)};
  return {std::make_shared<project::CellModel>(std::move(model).value()), {}};
}

ProjectOpenResult openRecoveredProject(const project::Cell& cell) {
  auto model = project::loadCellModel(cell);
  if (!model.ok()) return {nullptr, QString::fromStdString(model.error().message)};
  return {std::make_shared<project::CellModel>(std::move(model).value()), {}};
}

}  // namespace weldcell::widgets
