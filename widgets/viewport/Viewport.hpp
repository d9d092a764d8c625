#pragma once
/// @file
/// @brief Viewport: a VTK 3D view inside a Qt6 widget.
///
/// Debian's VTK Qt module is built for Qt5, so WeldCell bridges VTK itself: the widget embeds
/// a native OpenGL window (ViewportWindow.hpp says why not a QOpenGLWidget) and owns a
/// vtkGenericOpenGLRenderWindow that renders into its own framebuffer inside that window's
/// context; each frame blits that framebuffer into the window's. Mouse, wheel and key events go to a
/// vtkGenericRenderWindowInteractor (trackball camera: left orbit, middle/shift-left pan,
/// wheel/right zoom). Sizes are in device pixels, so the view is sharp on HiDPI screens.
/// While the camera moves (a drag of the trackball, or a burst of wheel steps) the view says
/// so (cameraMovingChanged), so heavy layers can draw less, and renders without FXAA; a full
/// frame follows the stop.

#include <QImage>
#include <QSurfaceFormat>
#include <QWidget>
#include <QWindow>
#include <memory>

class vtkRenderer;
class vtkGenericOpenGLRenderWindow;
class vtkRenderWindowInteractor;

namespace weldcell::widgets {

/// @brief A tool that takes over left-button drags that start on it (e.g. a 3D handle).
/// Positions are VTK display coordinates: device pixels, origin bottom left.
class ViewportInteraction {
 public:
  virtual ~ViewportInteraction() = default;
  /// @brief True when the press is the tool's (the camera then does not move until release).
  virtual bool press(int x, int y) = 0;
  virtual void drag(int x, int y) = 0;
  virtual void release(int x, int y) = 0;
  /// @brief Mouse moved with no button held (hover feedback).
  virtual void hover(int /*x*/, int /*y*/) {}
};

class ViewportWindow;

class Viewport : public QWidget {
  Q_OBJECT

 public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  /// @brief The surface format VTK needs (OpenGL 3.2 core); set it as the default before
  /// constructing the QApplication.
  static QSurfaceFormat defaultFormat();

  [[nodiscard]] vtkRenderer* renderer() const;
  /// @brief Drawn over the scene with the same camera (depth cleared first): for 3D handles.
  [[nodiscard]] vtkRenderer* overlayRenderer() const;
  [[nodiscard]] vtkGenericOpenGLRenderWindow* renderWindow() const;
  [[nodiscard]] vtkRenderWindowInteractor* interactor() const;

  enum class StandardView { Front, Back, Left, Right, Top, Iso };
  void setStandardView(StandardView view);
  /// @brief Fits the camera to every visible actor.
  void fitToView();
  void setGridVisible(bool visible);
  void setAxesVisible(bool visible);
  /// @brief Adds a tool that may take over left drags (several: the first whose press takes
  /// it, in the order added). Not owned; remove it before it dies.
  void addInteraction(ViewportInteraction* interaction);
  void removeInteraction(ViewportInteraction* interaction);
  /// @brief True while the user moves the camera (and for settleDelayMs after a wheel step).
  [[nodiscard]] bool isCameraMoving() const;
  /// @brief How long the view waits after the last wheel step before it calls the camera still [ms].
  void setSettleDelayMs(int ms);
  /// @brief Frames rendered since construction (for FPS measurement).
  [[nodiscard]] long long framesRendered() const;

  /// @brief Asks for a frame (rendered when the event loop runs, once however often asked).
  void requestRender();
  /// @brief Renders a frame now (when the view is on screen).
  void renderNow();
  /// @brief Renders a frame and returns it (device pixels), on screen or not; null without OpenGL.
  [[nodiscard]] QImage grabFramebuffer();
  /// @brief Waits until OpenGL has finished the frames asked so far (for timing).
  void finishRendering();
  /// @brief The native window the view draws in (it has the keyboard focus when the user
  /// clicked the view; its events come to this widget).
  [[nodiscard]] QWindow* surface() const;

  QSize sizeHint() const override { return {900, 700}; }

 signals:
  /// @brief Emitted after each rendered frame with its render time [s].
  void frameRendered(double seconds);
  /// @brief A left click (press and release without moving) at VTK display position (x, y).
  void clicked(int x, int y);
  /// @brief The camera started (true) or stopped (false) moving under the user's hand.
  void cameraMovingChanged(bool moving);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  void initializeGL();
  void paintGL(int pixelWidth, int pixelHeight);
  [[nodiscard]] QPoint displayPosition(const QPointF& pos) const;
  void setCameraMoving(bool moving);
  void stopCameraOnRelease();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace weldcell::widgets
