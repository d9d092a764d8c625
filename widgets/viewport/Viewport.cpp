#include "widgets/viewport/Viewport.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <vector>

#include "widgets/viewport/GroundGrid.hpp"
#include "widgets/viewport/ViewportWindow.hpp"

namespace weldcell::widgets {

struct Viewport::Impl {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderer> overlay = vtkSmartPointer<vtkRenderer>::New();  // tools over the scene
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor =
      vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  vtkSmartPointer<vtkCallbackCommand> makeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkSmartPointer<vtkCallbackCommand> isCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkSmartPointer<vtkCallbackCommand> renderRequest = vtkSmartPointer<vtkCallbackCommand>::New();
  GroundGrid grid;
  bool initialized = false;
  long long frames = 0;
  vtkSmartPointer<vtkCallbackCommand> styleStart = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkSmartPointer<vtkCallbackCommand> styleEnd = vtkSmartPointer<vtkCallbackCommand>::New();
  std::vector<ViewportInteraction*> interactions;
  ViewportInteraction* toolDrag = nullptr;  ///< the interaction that owns the current left drag
  bool cameraMoving = false;
  QTimer settle;  ///< calls the camera still after the last wheel step
  QPoint pressAt{-1, -1};  ///< display position of the left press, for clicks
  ViewportWindow* surface = nullptr;  ///< owned by its container
};

QSurfaceFormat Viewport::defaultFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);  // VTK does its own multisampling/FXAA
  return f;
}

Viewport::Viewport(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);

  auto& d = *impl_;
  d.surface = new ViewportWindow(
      this, [this] { initializeGL(); }, [this](int w, int h) { paintGL(w, h); });
  QWidget* container = QWidget::createWindowContainer(d.surface, this);
  container->setFocusPolicy(Qt::NoFocus);  // keys reach the view through the surface
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container);
  d.window->SetMultiSamples(0);
  d.window->SetNumberOfLayers(2);
  d.renderer->SetLayer(0);
  d.window->AddRenderer(d.renderer);
  // Layer 1, same camera, its own (cleared) depth buffer: the 3D handles stay visible and
  // grabbable inside or behind the workpiece and the robot.
  d.overlay->SetLayer(1);
  d.overlay->SetActiveCamera(d.renderer->GetActiveCamera());
  d.overlay->InteractiveOff();
  d.window->AddRenderer(d.overlay);
  d.window->SetInteractor(d.interactor);
  d.interactor->SetRenderWindow(d.window);
  d.interactor->EnableRenderOff();  // renders happen in paintGL only
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  d.interactor->SetInteractorStyle(style);

  d.renderer->GradientBackgroundOn();
  d.renderer->SetBackground(0.80, 0.83, 0.87);
  d.renderer->SetBackground2(0.36, 0.40, 0.46);
  d.renderer->UseFXAAOn();

  // VTK asks to make its context current / whether it is current: answer with Qt's.
  d.makeCurrent->SetClientData(d.surface);
  d.makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<ViewportWindow*>(client)->makeContextCurrent();  // a no-op when current already
  });
  d.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, d.makeCurrent);
  d.isCurrent->SetClientData(d.surface);
  d.isCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    QOpenGLContext* context = static_cast<ViewportWindow*>(client)->glContext();
    *static_cast<bool*>(call) = context != nullptr && QOpenGLContext::currentContext() == context;
  });
  d.window->AddObserver(vtkCommand::WindowIsCurrentEvent, d.isCurrent);
  // The interactor's render requests become Qt repaints.
  d.renderRequest->SetClientData(this);
  d.renderRequest->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Viewport*>(client)->requestRender();
  });
  d.interactor->AddObserver(vtkCommand::RenderEvent, d.renderRequest);

  // The trackball style brackets every camera motion with start/end interaction events.
  d.styleStart->SetClientData(this);
  d.styleStart->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<Viewport*>(client);
    self->impl_->settle.stop();
    self->setCameraMoving(true);
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, d.styleStart);
  d.styleEnd->SetClientData(this);
  d.styleEnd->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Viewport*>(client)->impl_->settle.start();  // a button release stops it at once
  });
  style->AddObserver(vtkCommand::EndInteractionEvent, d.styleEnd);
  d.settle.setSingleShot(true);
  d.settle.setInterval(250);
  connect(&d.settle, &QTimer::timeout, this, [this] { setCameraMoving(false); });

  d.grid.addTo(d.renderer);
  d.interactor->Initialize();
  setStandardView(StandardView::Iso);
}

Viewport::~Viewport() {
  const bool current = impl_->initialized && impl_->surface->makeContextCurrent();
  impl_->renderer->RemoveAllViewProps();
  impl_->overlay->RemoveAllViewProps();
  if (current) impl_->window->Finalize();  // frees VTK's OpenGL objects in their context
  impl_->surface->doneContextCurrent();
}

vtkRenderer* Viewport::renderer() const { return impl_->renderer; }
vtkRenderer* Viewport::overlayRenderer() const { return impl_->overlay; }
vtkGenericOpenGLRenderWindow* Viewport::renderWindow() const { return impl_->window; }
vtkRenderWindowInteractor* Viewport::interactor() const { return impl_->interactor; }
long long Viewport::framesRendered() const { return impl_->frames; }

void Viewport::initializeGL() {
  auto& w = *impl_->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToNoBlit();
  w.SetReadyForRendering(true);
  w.InitializeFromCurrentContext();
  impl_->initialized = true;
}

void Viewport::requestRender() { impl_->surface->requestFrame(); }
void Viewport::renderNow() { impl_->surface->renderNow(); }
QWindow* Viewport::surface() const { return impl_->surface; }

void Viewport::finishRendering() {
  if (!impl_->surface->makeContextCurrent()) return;
  impl_->surface->glContext()->functions()->glFinish();
}

QImage Viewport::grabFramebuffer() {
  auto& d = *impl_;
  if (!d.surface->makeContextCurrent()) return {};
  const double dpr = devicePixelRatioF();
  const int pw = std::max(1, static_cast<int>(width() * dpr));
  const int ph = std::max(1, static_cast<int>(height() * dpr));
  paintGL(pw, ph);
  QImage image(pw, ph, QImage::Format_RGBA8888);
  vtkOpenGLState* state = d.window->GetState();
  state->PushFramebufferBindings();
  d.window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
  d.window->GetDisplayFramebuffer()->ActivateReadBuffer(0);
  QOpenGLFunctions* f = d.surface->glContext()->functions();
  f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f->glReadPixels(0, 0, pw, ph, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  state->PopFramebufferBindings();
  // OpenGL's rows run bottom up; a view is opaque whatever VTK left in alpha
  return image.mirrored().convertToFormat(QImage::Format_RGB32);
}

void Viewport::resizeEvent(QResizeEvent* e) {
  const double dpr = devicePixelRatioF();
  impl_->interactor->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  impl_->interactor->ConfigureEvent();
  QWidget::resizeEvent(e);
}

void Viewport::paintGL(int pw, int ph) {
  auto& d = *impl_;
  if (!d.initialized) return;
  QElapsedTimer timer;
  timer.start();
  if (d.window->GetSize()[0] != pw || d.window->GetSize()[1] != ph) {
    d.window->SetSize(pw, ph);
    d.interactor->SetSize(pw, ph);
  }
  vtkOpenGLState* state = d.window->GetState();
  d.window->Render();  // into VTK's own framebuffer

  // Blit VTK's display framebuffer into the window's.
  QOpenGLContext* context = d.surface->glContext();
  QOpenGLExtraFunctions* f = context->extraFunctions();
  state->PushFramebufferBindings();
  d.window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
  d.window->GetDisplayFramebuffer()->ActivateReadBuffer(0);
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, context->defaultFramebufferObject());
  state->vtkglDisable(GL_SCISSOR_TEST);
  f->glBlitFramebuffer(0, 0, pw, ph, 0, 0, pw, ph, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();
  ++d.frames;
  emit frameRendered(static_cast<double>(timer.nsecsElapsed()) * 1e-9);
}

namespace {
void setEventInfo(vtkRenderWindowInteractor* i, const QPointF& pos, Qt::KeyboardModifiers mods, double dpr,
                  int repeat = 0) {
  i->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr), static_cast<int>(pos.y() * dpr),
                              (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  i->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}
}  // namespace

void Viewport::addInteraction(ViewportInteraction* interaction) {
  if (interaction != nullptr) impl_->interactions.push_back(interaction);
}

void Viewport::removeInteraction(ViewportInteraction* interaction) {
  auto& v = impl_->interactions;
  v.erase(std::remove(v.begin(), v.end(), interaction), v.end());
  if (impl_->toolDrag == interaction) impl_->toolDrag = nullptr;
}

bool Viewport::isCameraMoving() const { return impl_->cameraMoving; }

void Viewport::setSettleDelayMs(int ms) { impl_->settle.setInterval(std::max(0, ms)); }

void Viewport::setCameraMoving(bool moving) {
  if (moving == impl_->cameraMoving) return;
  impl_->cameraMoving = moving;
  // FXAA is a full-screen pass (about half of a frame of the demo cell under llvmpipe): the
  // moving frames go without it, the still frame after the stop has it again
  impl_->renderer->SetUseFXAA(!moving);
  emit cameraMovingChanged(moving);
  requestRender();  // the stop earns one more frame at full detail
}

QPoint Viewport::displayPosition(const QPointF& pos) const {
  const double dpr = devicePixelRatioF();
  return {static_cast<int>(pos.x() * dpr), static_cast<int>(height() * dpr) - static_cast<int>(pos.y() * dpr) - 1};
}

void Viewport::mousePressEvent(QMouseEvent* e) {
  auto* i = impl_->interactor.Get();
  setEventInfo(i, e->position(), e->modifiers(), devicePixelRatioF());
  if (e->button() == Qt::LeftButton) {
    const QPoint d = displayPosition(e->position());
    impl_->pressAt = d;
    for (ViewportInteraction* tool : impl_->interactions)
      if (tool->press(d.x(), d.y())) {
        impl_->toolDrag = tool;
        return;
      }
  }
  switch (e->button()) {
    case Qt::LeftButton: i->InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: i->InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: i->InvokeEvent(vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void Viewport::mouseDoubleClickEvent(QMouseEvent* e) {
  auto* i = impl_->interactor.Get();
  setEventInfo(i, e->position(), e->modifiers(), devicePixelRatioF(), 1);
  if (e->button() == Qt::LeftButton) i->InvokeEvent(vtkCommand::LeftButtonDoubleClickEvent);
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  auto* i = impl_->interactor.Get();
  setEventInfo(i, e->position(), e->modifiers(), devicePixelRatioF());
  if (e->button() == Qt::LeftButton) {
    const QPoint d = displayPosition(e->position());
    const bool click = (d - impl_->pressAt).manhattanLength() <= 3;
    impl_->pressAt = {-1, -1};
    if (ViewportInteraction* tool = impl_->toolDrag) {
      impl_->toolDrag = nullptr;
      tool->release(d.x(), d.y());
      return;
    }
    i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
    stopCameraOnRelease();
    if (click) emit clicked(d.x(), d.y());
    return;
  }
  switch (e->button()) {
    case Qt::LeftButton: i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: i->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: i->InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
  stopCameraOnRelease();
}

void Viewport::stopCameraOnRelease() {
  // the hand let go: the camera is still now (the wheel's end waits for the settle timer)
  if (impl_->settle.isActive()) {
    impl_->settle.stop();
    setCameraMoving(false);
  }
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  auto* i = impl_->interactor.Get();
  setEventInfo(i, e->position(), e->modifiers(), devicePixelRatioF());
  const QPoint d = displayPosition(e->position());
  if (impl_->toolDrag) {
    impl_->toolDrag->drag(d.x(), d.y());
    return;
  }
  if (e->buttons() == Qt::NoButton)
    for (ViewportInteraction* tool : impl_->interactions) tool->hover(d.x(), d.y());
  i->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void Viewport::wheelEvent(QWheelEvent* e) {
  auto* i = impl_->interactor.Get();
  setEventInfo(i, e->position(), e->modifiers(), devicePixelRatioF());
  const int delta = e->angleDelta().y();
  if (delta > 0) i->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (delta < 0) i->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  e->accept();
}

void Viewport::keyPressEvent(QKeyEvent* e) {
  // Keys are the application's (shortcuts); VTK's own key bindings (e.g. 'q' quits,
  // 'w' wireframe) would surprise users, so only pass modifiers for shift-pan.
  QWidget::keyPressEvent(e);
}

void Viewport::keyReleaseEvent(QKeyEvent* e) {
  QWidget::keyReleaseEvent(e);
}

void Viewport::enterEvent(QEnterEvent* e) {
  impl_->interactor->InvokeEvent(vtkCommand::EnterEvent);
  QWidget::enterEvent(e);
}

void Viewport::leaveEvent(QEvent* e) {
  impl_->interactor->InvokeEvent(vtkCommand::LeaveEvent);
  QWidget::leaveEvent(e);
}

void Viewport::setStandardView(StandardView view) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  double dir[3] = {1, 1, 1};
  double up[3] = {0, 0, 1};
  switch (view) {
    case StandardView::Front: dir[0] = 0; dir[1] = -1; dir[2] = 0; break;
    case StandardView::Back: dir[0] = 0; dir[1] = 1; dir[2] = 0; break;
    case StandardView::Left: dir[0] = -1; dir[1] = 0; dir[2] = 0; break;
    case StandardView::Right: dir[0] = 1; dir[1] = 0; dir[2] = 0; break;
    case StandardView::Top: dir[0] = 0; dir[1] = 0; dir[2] = 1; up[0] = 0; up[1] = 1; up[2] = 0; break;
    case StandardView::Iso: dir[0] = 1; dir[1] = -1.2; dir[2] = 0.8; break;
  }
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(dir);
  cam->SetViewUp(up);
  fitToView();
}

void Viewport::fitToView() {
  impl_->renderer->ResetCamera();
  impl_->renderer->ResetCameraClippingRange();
  requestRender();
}

void Viewport::setGridVisible(bool visible) {
  impl_->grid.setGridVisible(visible);
  requestRender();
}

void Viewport::setAxesVisible(bool visible) {
  impl_->grid.setAxesVisible(visible);
  requestRender();
}

}  // namespace weldcell::widgets
