#pragma once
/// @file
/// @brief Files dropped on the window or imported: projects open, meshes become the workpiece
/// or a fixture (one undo step), point clouds go to the cloud layer.

#include <QString>
#include <QStringList>

class QWidget;

namespace weldcell::widgets {

class CellDocument;

enum class ImportKind { Project, Mesh, Cloud, MeshOrCloud, Unknown };

/// @brief By extension: .wcell; .stl .obj .dae .step .stp (mesh); .pcd (cloud); .ply (either).
[[nodiscard]] ImportKind importKindOf(const QString& path);
/// @brief The file-dialog filter of every importable kind.
[[nodiscard]] QString importFilter();

/// @brief What to make of a mesh or cloud file: "workpiece-seams" (the workpiece, its tubes
/// found and its seams with them: the first choice), "workpiece", "fixture" or "cloud"; empty
/// when the user cancelled. `forced` (tests) skips the question.
[[nodiscard]] QString askImportRole(QWidget* parent, const QString& path, ImportKind kind, const QString& forced);

/// @brief Makes `path` the workpiece or a new fixture (on the bench top) as one undo step.
/// "workpiece-seams" first finds the part's tubes and seams (geometry::findJointSeams: the
/// B-rep's cylinders of a STEP part, cylinders fitted to a mesh) off the GUI thread behind a
/// progress dialog (`parent`; none when `quiet`) and stores them with the workpiece, in the same
/// undo step; when none are found nothing changes. False with the reason in `error`.
bool importMesh(CellDocument* doc, const QString& path, const QString& role, QString* error, QWidget* parent = nullptr,
                bool quiet = true);

}  // namespace weldcell::widgets
