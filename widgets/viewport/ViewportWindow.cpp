#include "widgets/viewport/ViewportWindow.hpp"

#include <QCoreApplication>
#include <QDropEvent>
#include <QEvent>
#include <QExposeEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWidget>

namespace weldcell::widgets {

ViewportWindow::ViewportWindow(QObject* eventTarget, std::function<void()> initialize,
                               std::function<void(int, int)> render)
    : eventTarget_(eventTarget), initialize_(std::move(initialize)), render_(std::move(render)) {
  setSurfaceType(QSurface::OpenGLSurface);
  setFormat(QSurfaceFormat::defaultFormat());
}

ViewportWindow::~ViewportWindow() = default;

QOpenGLContext* ViewportWindow::glContext() const {
  return context_.get();
}

bool ViewportWindow::ensureContext() {
  if (context_) return true;
  if (handle() == nullptr) create();
  auto context = std::make_unique<QOpenGLContext>();
  context->setFormat(requestedFormat());
  if (QOpenGLContext* shared = QOpenGLContext::globalShareContext()) context->setShareContext(shared);
  if (!context->create()) return false;
  context_ = std::move(context);
  return true;
}

bool ViewportWindow::makeContextCurrent() {
  if (!ensureContext()) return false;
  if (QOpenGLContext::currentContext() == context_.get() && context_->surface() == this) return true;
  if (!context_->makeCurrent(this)) return false;
  if (!initialized_) {
    initialized_ = true;
    initialize_();
  }
  return true;
}

void ViewportWindow::doneContextCurrent() {
  if (context_ && QOpenGLContext::currentContext() == context_.get()) context_->doneCurrent();
}

void ViewportWindow::requestFrame() {
  framePending_ = true;
  requestUpdate();
}

bool ViewportWindow::renderNow() {
  if (!isExposed() || !makeContextCurrent()) return false;
  framePending_ = false;
  const qreal dpr = devicePixelRatio();
  render_(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  context_->swapBuffers(this);
  return true;
}

void ViewportWindow::exposeEvent(QExposeEvent*) {
  if (isExposed()) renderNow();
}

namespace {

/// Sends `copy` (the event re-made at the receiver's position) to `w` and hands its answer
/// back to the original `d`.
template <class Event>
bool resend(QWidget* w, QDropEvent* d, Event&& copy) {
  QCoreApplication::sendEvent(w, &copy);
  d->setDropAction(copy.dropAction());
  d->setAccepted(copy.isAccepted());
  return true;
}

/// Hands a drag-and-drop event on the view to the nearest widget at or above `target` that
/// accepts drops (the main window: files dropped on the 3D view are imported).
bool forwardDrop(QObject* target, QEvent* e) {
  auto* w = qobject_cast<QWidget*>(target);
  while (w != nullptr && !w->acceptDrops()) w = w->parentWidget();
  if (w == nullptr) return false;
  if (e->type() == QEvent::DragLeave) {
    QDragLeaveEvent leave;
    return QCoreApplication::sendEvent(w, &leave);
  }
  auto* d = static_cast<QDropEvent*>(e);
  const QPointF at = qobject_cast<QWidget*>(target)->mapTo(w, d->position());
  const auto actions = d->possibleActions();
  switch (e->type()) {
    case QEvent::Drop: return resend(w, d, QDropEvent(at, actions, d->mimeData(), d->buttons(), d->modifiers()));
    case QEvent::DragEnter:
      return resend(w, d, QDragEnterEvent(at.toPoint(), actions, d->mimeData(), d->buttons(), d->modifiers()));
    default: return resend(w, d, QDragMoveEvent(at.toPoint(), actions, d->mimeData(), d->buttons(), d->modifiers()));
  }
}

}  // namespace

bool ViewportWindow::event(QEvent* e) {
  switch (e->type()) {
    case QEvent::UpdateRequest:
      if (framePending_) renderNow();
      return true;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::Enter:
    case QEvent::Leave:
      // the same coordinates: the window fills the widget at its origin
      if (eventTarget_ != nullptr) return QCoreApplication::sendEvent(eventTarget_, e);
      return false;
    case QEvent::DragEnter:
    case QEvent::DragMove:
    case QEvent::DragLeave:
    case QEvent::Drop:
      return forwardDrop(eventTarget_, e);
    default:
      return QWindow::event(e);
  }
}

}  // namespace weldcell::widgets
