#pragma once
/// @file
/// @brief Autosave for the GUI: every few minutes while the document is dirty, the cell is
/// written to the project's recovery file (core: project/Recovery.hpp); on opening a project
/// with a newer recovery file, the user is offered to recover it.
///
/// Self-contained: the document is reached through two functions (is it dirty, what is the
/// cell now), so any document class can drive it.

#include <QObject>
#include <QString>
#include <QTimer>
#include <chrono>
#include <functional>
#include <optional>

#include "project/Cell.hpp"

class QWidget;

namespace weldcell::widgets {

class AutosaveController : public QObject {
  Q_OBJECT

 public:
  using DirtyFn = std::function<bool()>;
  /// The cell to autosave; nullopt when there is nothing (no project open).
  using SnapshotFn = std::function<std::optional<project::Cell>()>;
  /// Asks whether to recover: (project path, recovery path) -> yes/no.
  using AskFn = std::function<bool(const QString& project, const QString& recovery)>;

  static constexpr std::chrono::minutes kDefaultInterval{3};

  AutosaveController(DirtyFn isDirty, SnapshotFn snapshot, QObject* parent = nullptr);

  /// @brief The project the recovery file belongs to; empty stops autosaving.
  void setProjectPath(const QString& path);
  [[nodiscard]] QString projectPath() const { return projectPath_; }
  void setInterval(std::chrono::milliseconds interval);
  [[nodiscard]] std::chrono::milliseconds interval() const { return timer_.intervalAsDuration(); }

  /// @brief Writes the recovery file now when dirty; returns whether it was written.
  bool autosaveNow();

  /// @brief When `project` has a recovery file newer than itself, asks (default: a question
  /// dialog over `parent`) and returns the recovered cell; a declined recovery file is
  /// removed. A recovery file that cannot be read is reported and left in place.
  static std::optional<project::Cell> offerRecovery(QWidget* parent, const QString& project, const AskFn& ask = {});

 signals:
  void autosaved(const QString& recoveryPath);
  void autosaveFailed(const QString& message);

 private:
  DirtyFn isDirty_;
  SnapshotFn snapshot_;
  QString projectPath_;
  QTimer timer_;
};

}  // namespace weldcell::widgets
