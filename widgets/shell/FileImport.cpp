#include "widgets/shell/FileImport.hpp"

#include <QFileInfo>
#include <QInputDialog>
#include <QObject>

#include "geometry/JointSeams.hpp"
#include "project/CellEdits.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/tasks/BlockingTask.hpp"

namespace weldcell::widgets {

ImportKind importKindOf(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == "wcell") return ImportKind::Project;
  if (ext == "stl" || ext == "obj" || ext == "dae" || ext == "step" || ext == "stp") return ImportKind::Mesh;
  if (ext == "pcd") return ImportKind::Cloud;
  if (ext == "ply") return ImportKind::MeshOrCloud;
  return ImportKind::Unknown;
}

QString importFilter() {
  return QObject::tr("Projects, meshes and clouds (*.wcell *.step *.stp *.stl *.obj *.dae *.ply *.pcd);;All files (*)");
}

QString askImportRole(QWidget* parent, const QString& path, ImportKind kind, const QString& forced) {
  if (!forced.isEmpty()) return forced;
  QStringList labels{QObject::tr("Workpiece with its seams (find the tubes and their intersections)"),
                     QObject::tr("Workpiece without seams"), QObject::tr("Fixture")};
  QStringList roles{"workpiece-seams", "workpiece", "fixture"};
  if (kind == ImportKind::MeshOrCloud) {
    labels << QObject::tr("Point cloud");
    roles << "cloud";
  }
  bool ok = false;
  const QString choice = QInputDialog::getItem(parent, QObject::tr("Import %1").arg(QFileInfo(path).fileName()),
                                               QObject::tr("Import the file as (replacing the current workpiece):"), labels, 0, false, &ok);
  if (!ok) return {};
  return roles.value(static_cast<int>(labels.indexOf(choice)));
}

bool importMesh(CellDocument* doc, const QString& path, const QString& role, QString* error, QWidget* parent, bool quiet) {
  const auto model = doc->model();
  if (!model) {
    *error = QObject::tr("Open a project before importing %1").arg(path);
    return false;
  }
  const std::filesystem::path file(QFileInfo(path).absoluteFilePath().toStdString());
  const bool seams = role == "workpiece-seams";
  const bool workpiece = role == "workpiece" || seams;
  const QString name = QFileInfo(path).fileName();
  auto edited = workpiece ? project::setWorkpieceMesh(model->cell, file)
                          : project::addMeshFixture(model->cell, file, model->cell.workbench.T_world_top());
  if (edited && seams) {
    auto found = runBlocking<Result<geometry::JointSeams>>(parent, QObject::tr("Finding the seams of %1").arg(name), quiet,
                                                           [&file](const Progress& p) { return geometry::findJointSeams(file, {}, p); });
    if (!found) {
      *error = QObject::tr("No seams found: %1 (import it as a workpiece without seams to use it as it is)")
                   .arg(QString::fromStdString(found.error().message));
      return false;
    }
    edited = project::setWorkpieceFoundJoint(*edited, found->joint);
  }
  if (!edited) {
    *error = QString::fromStdString(edited.error().message);
    return false;
  }
  QString reason;
  QObject ctx;
  QObject::connect(doc, &CellDocument::editRejected, &ctx, [&reason](const QString& r) { reason = r; });
  const QString step = seams ? QObject::tr("Import workpiece %1 with its seams").arg(name)
                       : workpiece ? QObject::tr("Import workpiece %1").arg(name)
                                   : QObject::tr("Import fixture %1").arg(name);
  if (!doc->applyCellEdit(step,
                          std::move(edited).value())) {
    *error = reason;
    return false;
  }
  return true;
}

}  // namespace weldcell::widgets
