#include "widgets/shell/ProjectOpener.hpp"

#include <QObject>

namespace weldcell::widgets {

ProjectOpenResult openProjectFile(const QString& path, const Progress& progress) {
  auto model = project::loadCellModel(std::filesystem::path(path.toStdString()), {}, progress);
  if (!model.ok()) {
    if (model.error().code == Error::Code::Cancelled) return {nullptr, QObject::tr("Opening %1 was cancelled").arg(path)};
    return {nullptr, QString::fromStdString(model.error().message)};
  }
  return {std::make_shared<project::CellModel>(std::move(model).value()), {}};
}

ProjectOpenResult openRecoveredProject(const project::Cell& cell) {
  auto model = project::loadCellModel(cell);
  if (!model.ok()) return {nullptr, QString::fromStdString(model.error().message)};
  return {std::make_shared<project::CellModel>(std::move(model).value()), {}};
}

}  // namespace weldcell::widgets
