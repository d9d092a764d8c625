#pragma once
/// @file
/// @brief BackgroundTask: runs one long core operation on a worker thread (never the GUI
/// thread) with the core's Progress + CancelToken; progress and the result come back on the
/// GUI thread as signals. A panel owns one and shows its own progress bar and Cancel button.

#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "common/Progress.hpp"

class QThread;

namespace weldcell::widgets {

class BackgroundTask : public QObject {
  Q_OBJECT

 public:
  explicit BackgroundTask(QObject* parent = nullptr);
  /// @brief Cancels a running operation and waits for it (its result is dropped).
  ~BackgroundTask() override;

  /// @brief Starts `work` on a new thread; false (and nothing started) while one runs.
  /// `work` gets a Progress whose reports arrive as progressed() and whose token cancel()
  /// sets; when it returns, finished() is emitted on this object's thread.
  bool start(std::function<void(const Progress&)> work);
  [[nodiscard]] bool isRunning() const { return thread_ != nullptr; }
  /// @brief Asks the running operation to stop (cooperative: it ends at its next check).
  void cancel();
  [[nodiscard]] bool cancelRequested() const { return token_.cancelled(); }
  /// @brief Blocks until the running operation ended and finished() was emitted (tests).
  /// Returns false on timeout.
  bool waitForFinished(int timeoutMs);

 signals:
  void progressed(double fraction, const QString& stage);
  void finished();

 private:
  QThread* thread_ = nullptr;
  CancelToken token_;
};

/// @brief Starts `work` returning a value on `task`; `done` gets the value on the GUI thread.
template <typename T>
bool startTask(BackgroundTask& task, std::function<T(const Progress&)> work, std::function<void(T)> done) {
  auto slot = std::make_shared<std::unique_ptr<T>>();
  auto conn = std::make_shared<QMetaObject::Connection>();
  const bool started = task.start([slot, work = std::move(work)](const Progress& p) { *slot = std::make_unique<T>(work(p)); });
  if (!started) return false;
  *conn = QObject::connect(&task, &BackgroundTask::finished, &task, [slot, conn, done = std::move(done)] {
    QObject::disconnect(*conn);
    if (*slot) done(std::move(**slot));
  });
  return true;
}

}  // namespace weldcell::widgets
