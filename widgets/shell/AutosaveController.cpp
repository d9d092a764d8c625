#include "widgets/shell/AutosaveController.hpp"

#include <QFileInfo>
#include <QMessageBox>

#include "project/Recovery.hpp"

namespace weldcell::widgets {

namespace {
std::filesystem::path toPath(const QString& s) { return std::filesystem::path(s.toStdString()); }
}  // namespace

AutosaveController::AutosaveController(DirtyFn isDirty, SnapshotFn snapshot, QObject* parent)
    : QObject(parent), isDirty_(std::move(isDirty)), snapshot_(std::move(snapshot)) {
  timer_.setInterval(kDefaultInterval);
  connect(&timer_, &QTimer::timeout, this, [this] { autosaveNow(); });
}

void AutosaveController::setProjectPath(const QString& path) {
  projectPath_ = path;
  if (path.isEmpty()) timer_.stop();
  else timer_.start();
}

void AutosaveController::setInterval(std::chrono::milliseconds interval) { timer_.setInterval(interval); }

bool AutosaveController::autosaveNow() {
  if (projectPath_.isEmpty() || !isDirty_ || !isDirty_()) return false;
  const auto cell = snapshot_ ? snapshot_() : std::nullopt;
  if (!cell) return false;
  const auto project = toPath(projectPath_);
  if (auto st = project::writeRecovery(*cell, project); !st) {
    emit autosaveFailed(QString::fromStdString(st.error().message));
    return false;
  }
  emit autosaved(QString::fromStdString(project::recoveryPathFor(project).string()));
  return true;
}

std::optional<project::Cell> AutosaveController::offerRecovery(QWidget* parent, const QString& projectPath,
                                                               const AskFn& ask) {
  const auto project = toPath(projectPath);
  const auto recovery = project::findNewerRecovery(project);
  if (!recovery) return std::nullopt;
  const QString r = QString::fromStdString(recovery->string());
  const bool yes = ask ? ask(projectPath, r)
                       : QMessageBox::question(parent, tr("Recover unsaved changes?"),
                                               tr("%1 has unsaved changes from an earlier session (autosaved in %2, "
                                                  "newer than the project). Recover them?")
                                                   .arg(QFileInfo(projectPath).fileName(), r)) == QMessageBox::Yes;
  if (!yes) {
    project::discardRecovery(project);
    return std::nullopt;
  }
  auto cell = project::loadRecovery(project);
  if (!cell) {
    if (!ask) QMessageBox::warning(parent, tr("Cannot recover"), QString::fromStdString(cell.error().message));
    return std::nullopt;
  }
  return std::move(cell).value();
}

}  // namespace weldcell::widgets
