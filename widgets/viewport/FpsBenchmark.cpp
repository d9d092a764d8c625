#include "widgets/viewport/FpsBenchmark.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMouseEvent>

#include "project/CellPerception.hpp"
#include "widgets/viewport/Viewport.hpp"

namespace weldcell::widgets {

namespace {

void sendMouse(Viewport& viewport, QEvent::Type type, const QPointF& at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, at, viewport.mapToGlobal(at), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                Qt::NoModifier);
  QCoreApplication::sendEvent(&viewport, &e);
}

}  // namespace

FpsResult measureOrbitFps(Viewport& viewport, int frames, double degreesPerFrame, OrbitInput input) {
  FpsResult r;
  double paintSeconds = 0.0;
  const auto conn = QObject::connect(&viewport, &Viewport::frameRendered, [&paintSeconds](double s) { paintSeconds += s; });
  vtkCamera* camera = viewport.renderer()->GetActiveCamera();
  auto finish = [&viewport] { viewport.finishRendering(); };
  viewport.renderNow();  // warm-up: uploads the buffers once
  finish();
  const long long before = viewport.framesRendered();
  // The trackball turns 200° per view width (20° times its motion factor of 10).
  const double step = degreesPerFrame * viewport.width() / 200.0;  // [px]
  QPointF at(viewport.width() / 2.0 - step * frames / 2.0, viewport.height() / 2.0);
  QElapsedTimer timer;
  timer.start();
  if (input == OrbitInput::MouseDrag) sendMouse(viewport, QEvent::MouseButtonPress, at, Qt::LeftButton);
  for (int i = 0; i < frames; ++i) {
    if (input == OrbitInput::MouseDrag) {
      at.rx() += step;
      sendMouse(viewport, QEvent::MouseMove, at, Qt::LeftButton);
    } else {
      camera->Azimuth(degreesPerFrame);
      viewport.renderer()->ResetCameraClippingRange();
    }
    viewport.renderNow();
    finish();
    QCoreApplication::processEvents();
  }
  r.seconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
  r.frames = static_cast<int>(viewport.framesRendered() - before);
  if (input == OrbitInput::MouseDrag) sendMouse(viewport, QEvent::MouseButtonRelease, at, Qt::NoButton);
  QObject::disconnect(conn);
  r.fps = r.seconds > 0 ? r.frames / r.seconds : 0.0;
  r.meanPaintMs = r.frames > 0 ? paintSeconds / r.frames * 1e3 : 0.0;
  return r;
}

Result<perception::PointCloud> sensorCloudOfSize(const project::CellModel& model, std::size_t points) {
  perception::PointCloud out;
  for (std::uint64_t seed = 1; out.size() < points; ++seed) {
    project::CellCaptureOptions o;
    o.T_world_part_real = model.cell.workpiece.T_world_part;
    o.seed = seed;
    auto clouds = project::captureCell(model, o);
    if (!clouds) return clouds.error();
    std::size_t got = 0;
    for (const auto& c : *clouds) {
      got += c.size();
      out.append(c);
    }
    if (got == 0) return Error::failed(model.cell.sourcePath.string() + ": the sensors see nothing");
  }
  out.points.resize(points);
  if (out.normals.size() > points) out.normals.resize(points);
  if (out.colors.size() > points) out.colors.resize(points);
  return out;
}

}  // namespace weldcell::widgets
