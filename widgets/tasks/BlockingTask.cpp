#include "widgets/tasks/BlockingTask.hpp"

#include <QEventLoop>
#include <QPointer>
#include <QProgressDialog>
#include <QThread>

namespace weldcell::widgets {

void runBlockingTask(QWidget* parent, const QString& title, bool quiet, const std::function<void(const Progress&)>& work) {
  Progress progress;
  QPointer<QProgressDialog> dialog;
  if (parent && !quiet) {
    dialog = new QProgressDialog(title, QObject::tr("Cancel"), 0, 1000, parent);
    dialog->setWindowTitle(title);
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setMinimumDuration(400);
    dialog->setAutoClose(false);
    dialog->setAutoReset(false);
    dialog->setValue(0);
    const CancelToken token = progress.cancel;
    QObject::connect(dialog, &QProgressDialog::canceled, dialog, [token] { token.cancel(); });
    progress.onProgress = [dialog](double fraction, std::string_view stage) {
      const QString text = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
      const int value = static_cast<int>(fraction * 1000.0);
      QMetaObject::invokeMethod(
          dialog.data(), [dialog, text, value] {
            if (!dialog) return;
            dialog->setLabelText(text);
            dialog->setValue(value);
          },
          Qt::QueuedConnection);
    };
  }
  QEventLoop loop;
  QThread* thread = QThread::create([&work, &progress] { work(progress); });
  QObject::connect(thread, &QThread::finished, &loop, &QEventLoop::quit);
  thread->start();
  // With the window-modal dialog the user can only press Cancel; without one, no input at all.
  loop.exec(dialog ? QEventLoop::AllEvents : QEventLoop::ExcludeUserInputEvents);
  thread->wait();
  delete thread;
  delete dialog.data();
}

}  // namespace weldcell::widgets
