#include "widgets/shell/FileImport.hpp"

#include <QFileInfo>
#include <QInputDialog>
#include <QObject>

#include "project/CellEdits.hpp"
#include "widgets/document/CellDocument.hpp"

namespace weldcell::widgets {

ImportKind importKindOf(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == "wcell") return ImportKind::Project;
  if (ext == "stl" || ext == "obj" || ext == "dae") return ImportKind::Mesh;
  if (ext == "pcd") return ImportKind::Cloud;
  if (ext == "ply") return ImportKind::MeshOrCloud;
  return ImportKind::Unknown;
}

QString importFilter() {
  return QObject::tr("Projects, meshes and clouds (*.wcell *.stl *.obj *.dae *.ply *.pcd);;All files (*)");
}

QString askImportRole(QWidget* parent, const QString& path, ImportKind kind, const QString& forced) {
  if (!forced.isEmpty()) return forced;
  QStringList labels{QObject::tr("Workpiece (replaces the current one)"), QObject::tr("Fixture")};
  QStringList roles{"workpiece", "fixture"};
  if (kind == ImportKind::MeshOrCloud) {
    labels << QObject::tr("Point cloud");
    roles << "cloud";
  }
  bool ok = false;
  const QString choice = QInputDialog::getItem(parent, QObject::tr("Import %1").arg(QFileInfo(path).fileName()),
                                               QObject::tr("Import the file as:"), labels, 1, false, &ok);
  if (!ok) return {};
  return roles.value(static_cast<int>(labels.indexOf(choice)));
}

bool importMesh(CellDocument* doc, const QString& path, const QString& role, QString* error) {
  const auto model = doc->model();
  if (!model) {
    *error = QObject::tr("Open a project before importing %1").arg(path);
    return false;
  }
  const std::filesystem::path file(QFileInfo(path).absoluteFilePath().toStdString());
  const bool workpiece = role == "workpiece";
  auto edited = workpiece ? project::setWorkpieceMesh(model->cell, file)
                          : project::addMeshFixture(model->cell, file, model->cell.workbench.T_world_top());
  if (!edited) {
    *error = QString::fromStdString(edited.error().message);
    return false;
  }
  const QString name = QFileInfo(path).fileName();
  QString reason;
  QObject ctx;
  QObject::connect(doc, &CellDocument::editRejected, &ctx, [&reason](const QString& r) { reason = r; });
  if (!doc->applyCellEdit(workpiece ? QObject::tr("Import workpiece %1").arg(name) : QObject::tr("Import fixture %1").arg(name),
                          std::move(edited).value())) {
    *error = reason;
    return false;
  }
  return true;
}

}  // namespace weldcell::widgets
