#include "widgets/tasks/BackgroundTask.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace weldcell::widgets {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {}

BackgroundTask::~BackgroundTask() {
  if (thread_ != nullptr) {
    token_.cancel();
    thread_->wait();
    delete thread_;
  }
}

bool BackgroundTask::start(std::function<void(const Progress&)> work) {
  if (thread_ != nullptr) return false;
  token_ = CancelToken();
  Progress progress;
  progress.cancel = token_;
  progress.onProgress = [this](double fraction, std::string_view stage) {
    const QString s = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
    QMetaObject::invokeMethod(this, [this, fraction, s] { emit progressed(fraction, s); }, Qt::QueuedConnection);
  };
  thread_ = QThread::create([work = std::move(work), progress] { work(progress); });
  connect(thread_, &QThread::finished, this, [this] {
    thread_->deleteLater();
    thread_ = nullptr;
    emit finished();
  });
  thread_->start();
  return true;
}

void BackgroundTask::cancel() {
  if (thread_ != nullptr) token_.cancel();
}

bool BackgroundTask::waitForFinished(int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (thread_ != nullptr) {
    if (timer.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(5);
  }
  return true;
}

}  // namespace weldcell::widgets
