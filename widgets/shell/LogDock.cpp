#include "widgets/shell/LogDock.hpp"

#include <QDateTime>
#include <QMetaObject>
#include <QPlainTextEdit>
#include <QPointer>
#include <QTextCursor>

#include "common/Diagnostics.hpp"

namespace weldcell::widgets {

LogDock::LogDock(QWidget* parent) : QDockWidget(tr("Log"), parent), view_(new QPlainTextEdit(this)) {
  setObjectName("LogDock");
  view_->setReadOnly(true);
  view_->setMaximumBlockCount(5000);
  view_->setPlaceholderText(tr("Messages from WeldCell's core appear here."));
  setWidget(view_);

  for (const auto& d : diagnostics::recent())
    append(QString::fromStdString(std::string(toString(d.severity))), QString::fromStdString(d.source),
           QString::fromStdString(d.message));
  QPointer<LogDock> self(this);
  diagnostics::setHandler([self](const Diagnostic& d) {
    const QString sev = QString::fromStdString(std::string(toString(d.severity)));
    const QString src = QString::fromStdString(d.source);
    const QString msg = QString::fromStdString(d.message);
    if (self)
      QMetaObject::invokeMethod(self, [self, sev, src, msg] { if (self) self->append(sev, src, msg); },
                                Qt::QueuedConnection);
  });
}

LogDock::~LogDock() { diagnostics::setHandler(nullptr); }

void LogDock::append(const QString& severity, const QString& source, const QString& message) {
  const QString time = QDateTime::currentDateTime().toString("HH:mm:ss");
  QString line = QString("%1  %2  [%3] %4").arg(time, severity.leftJustified(7), source, message);
  const QString key = severity + '\n' + source + '\n' + message;
  if (key == last_ && repeats_ > 0) {
    ++repeats_;
    line += QString("  (\u00d7%1)").arg(repeats_);
    QTextCursor c = view_->textCursor();
    c.movePosition(QTextCursor::End);
    c.select(QTextCursor::BlockUnderCursor);  // the last line and the break before it
    c.removeSelectedText();
  } else {
    last_ = key;
    repeats_ = 1;
  }
  view_->appendPlainText(line);
  if (severity == "warning" || severity == "error") emit problemReported(message);
}

QString LogDock::text() const { return view_->toPlainText(); }

}  // namespace weldcell::widgets
