#include "common/BackgroundJob.hpp"

#include <QCoreApplication>
#include <QThread>

namespace weldcell::widgets {

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
  if (!thread_) return;
  token_.cancel();
  thread_->wait();
  delete thread_;
}

bool BackgroundJob::start(std::function<void(const Progress&)> work, std::function<void()> done) {
  if (thread_) return false;
  token_ = CancelToken();
  Progress progress;
  progress.cancel = token_;
  progress.onProgress = [this](double fraction, std::string_view stage) {
    const QString text = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
    QMetaObject::invokeMethod(this, [this, fraction, text] { emit progressed(fraction, text); }, Qt::QueuedConnection);
  };
  thread_ = QThread::create([work = std::move(work), progress] { work(progress); });
  connect(thread_, &QThread::finished, this, [this, done = std::move(done)] {
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
    if (done) done();
    emit finished();
  });
  thread_->start();
  emit started();
  return true;
}

void BackgroundJob::cancel() { token_.cancel(); }

void BackgroundJob::waitForFinished() {
  while (thread_) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

}  // namespace weldcell::widgets
