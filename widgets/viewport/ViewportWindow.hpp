#pragma once
/// @file
/// @brief ViewportWindow: the native OpenGL window the Viewport renders into.
///
/// A QOpenGLWidget is composed into its top-level window by Qt: every frame redraws and swaps
/// the whole main window (docks and all), which under Mesa's llvmpipe cost more than the 3D
/// scene itself. So the view is a native window (QWindow, OpenGL surface, its own context)
/// embedded with QWidget::createWindowContainer, as VTK's QVTKOpenGLWindow and RViz's render
/// panel do: a frame swaps only the view. Input events are handed to the owning widget unchanged
/// (positions are the same: the window fills the widget); drag and drop to the nearest ancestor
/// that accepts drops.

#include <QWindow>
#include <functional>
#include <memory>

class QOpenGLContext;

namespace weldcell::widgets {

class ViewportWindow : public QWindow {
  Q_OBJECT

 public:
  /// @param eventTarget receives the window's input events (mouse, wheel, keys, enter/leave).
  /// @param render draws a frame into the current context's default framebuffer (device pixels).
  /// @param initialize called once, the context current, before the first render.
  ViewportWindow(QObject* eventTarget, std::function<void()> initialize, std::function<void(int, int)> render);
  ~ViewportWindow() override;

  /// @brief Asks for a frame at the next update request (several asks make one frame).
  void requestFrame();
  /// @brief Renders and swaps now (a no-op until the window is exposed); a frame asked for and
  /// not yet drawn is then drawn by this one. True when it drew.
  bool renderNow();
  /// @brief Makes the window's context current (creating it and the platform window if
  /// needed), for work outside a frame; false when no OpenGL context can be made.
  bool makeContextCurrent();
  void doneContextCurrent();
  [[nodiscard]] QOpenGLContext* glContext() const;

 protected:
  bool event(QEvent* e) override;
  void exposeEvent(QExposeEvent* e) override;

 private:
  bool ensureContext();
  QObject* eventTarget_;
  std::function<void()> initialize_;
  std::function<void(int, int)> render_;
  std::unique_ptr<QOpenGLContext> context_;
  bool initialized_ = false;
  bool framePending_ = false;
};

}  // namespace weldcell::widgets
