#pragma once
/// @file
/// @brief BackgroundJob: one long operation at a time on a worker thread, for a panel with
/// its own progress bar and Cancel button. The work gets a Progress whose reports arrive on
/// the GUI thread (progressed) and whose token Cancel sets; `done` runs on the GUI thread.

#include <QObject>
#include <QString>
#include <functional>

#include "common/Progress.hpp"

class QThread;

namespace weldcell::widgets {

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  explicit BackgroundJob(QObject* parent = nullptr);
  /// @brief Cancels a running job and waits for it (its `done` is not called).
  ~BackgroundJob() override;

  [[nodiscard]] bool running() const { return thread_ != nullptr; }
  /// @brief Starts `work` (refused, false, while another runs). `done` runs after it, on the GUI thread.
  bool start(std::function<void(const Progress&)> work, std::function<void()> done);
  void cancel();
  /// @brief Waits until the job and its `done` have run (tests), processing events.
  void waitForFinished();

 signals:
  void started();
  void progressed(double fraction, const QString& stage);
  void finished();

 private:
  QThread* thread_ = nullptr;
  CancelToken token_;
};

}  // namespace weldcell::widgets
