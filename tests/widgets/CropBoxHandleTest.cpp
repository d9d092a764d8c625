// The registration crop box edited in 3D: a drag of a face's sphere moves exactly that face by
// the dragged amount (also in a turned work frame), the centre cube moves the whole box, the
// spin boxes follow and the registration gets the new crop; spin-box edits move the handles.
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QUndoStack>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "PanelTestSupport.hpp"
#include "QtTestMain.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/registration/CropBoxEditor.hpp"
#include "widgets/registration/CropBoxHandle.hpp"
#include "widgets/registration/RegistrationPanel.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/viewport/ViewRay.hpp"
#include "widgets/viewport/Viewport.hpp"

using namespace weldcell;
using namespace weldcell::widgets;
using Part = CropBoxHandle::Part;

namespace {

struct Window {
  MainWindow w;
  RegistrationPanel* reg = nullptr;
  CropBoxEditor* editor = nullptr;
  CropBoxHandle* handle = nullptr;
  Window() {
    w.resize(1400, 900);
    if (!w.openProject(test::demoPath(), true)) qFatal("cannot open the demo");
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) qFatal("not exposed");
    w.findChild<QDockWidget*>("RegistrationDock")->raise();
    reg = w.findChild<RegistrationPanel*>();
    editor = reg->cropEditor();
    handle = editor->handle();
    editor->setShown(true);
    w.viewport()->setStandardView(Viewport::StandardView::Iso);
    frameTheBox();
  }
  /// The camera on the crop box, so that it fills the view.
  void frameTheBox() {
    const perception::CropBox c = editor->crop();
    double bounds[6] = {1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p = c.T_world_work * Eigen::Vector3d((i & 1) ? c.box.max().x() : c.box.min().x(),
                                                                 (i & 2) ? c.box.max().y() : c.box.min().y(),
                                                                 (i & 4) ? c.box.max().z() : c.box.min().z());
      for (int k = 0; k < 3; ++k) {
        bounds[2 * k] = std::min(bounds[2 * k], p[k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
      }
    }
    w.viewport()->renderer()->ResetCamera(bounds);
    settle();
  }
  void settle() {
    QCoreApplication::processEvents();
    w.viewport()->renderNow();  // the handles take their on-screen size in the render
  }
  /// The display position of world point p.
  std::array<int, 2> display(const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = worldToDisplay(w.viewport()->renderer(), p);
    return {static_cast<int>(std::lround(d.x())), static_cast<int>(std::lround(d.y()))};
  }
  /// A left drag in the view from display position a to b, through Qt's mouse events.
  void mouseDrag(std::array<int, 2> a, std::array<int, 2> b) {
    Viewport* v = w.viewport();
    auto qt = [v](std::array<int, 2> d) { return QPointF(d[0], v->height() - 1 - d[1]) / v->devicePixelRatioF(); };
    auto send = [v](QEvent::Type t, QPointF at, Qt::MouseButton button, Qt::MouseButtons held) {
      QMouseEvent e(t, at, v->mapToGlobal(at), button, held, Qt::NoModifier);
      QCoreApplication::sendEvent(v, &e);
    };
    send(QEvent::MouseButtonPress, qt(a), Qt::LeftButton, Qt::LeftButton);
    for (int k = 1; k <= 5; ++k) send(QEvent::MouseMove, qt(a) + (qt(b) - qt(a)) * (k / 5.0), Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, qt(b), Qt::LeftButton, Qt::NoButton);
  }
  [[nodiscard]] std::vector<double> spins() const {
    std::vector<double> v;
    for (auto* s : editor->findChildren<QDoubleSpinBox*>()) v.push_back(s->value());
    return v;
  }
};

/// Drags face `part` 60 mm outwards along its axis (to the pixel of the face moved so far) and
/// checks that only that face moved, by the amount dragged.
void dragFaceOutwards(Window& win, Part part, int axis, double sign) {
  QVERIFY(win.handle->isVisible());
  const perception::CropBox before = win.editor->crop();
  const auto grab = win.handle->grabPoint(part);
  QCOMPARE(win.handle->partAt(grab[0], grab[1]), part);
  const Eigen::Vector3d axisWorld = before.T_world_work.linear().col(axis);
  const auto target = win.display(win.handle->partPosition(part) + sign * 0.06 * axisWorld);
  // The dragged amount: how far along the face's axis the mouse went, from the rays under the
  // press and release pixels; and what a pixel is worth there (the target is rounded to one).
  vtkRenderer* r = win.w.viewport()->renderer();
  const Eigen::Vector3d o = win.handle->partPosition(part);
  const double dragged = lineParameterNearest(viewRayAt(r, target[0], target[1]), o, axisWorld, 0.0) -
                         lineParameterNearest(viewRayAt(r, grab[0], grab[1]), o, axisWorld, 0.0);
  const double pixel = 0.06 / (worldToDisplay(r, o + sign * 0.06 * axisWorld) - worldToDisplay(r, o)).head<2>().norm();
  QVERIFY2(std::abs(dragged - sign * 0.06) < 1.5 * pixel, "the mouse went 60 mm along the axis, to a pixel");
  win.mouseDrag(grab, target);
  const perception::CropBox after = win.editor->crop();
  const int moved = 2 * axis + (sign > 0 ? 1 : 0);
  for (int k = 0; k < 3; ++k)
    for (int e = 0; e < 2; ++e) {
      const double b = e == 0 ? before.box.min()[k] : before.box.max()[k];
      const double a = e == 0 ? after.box.min()[k] : after.box.max()[k];
      // the dragged amount, to the spin boxes' whole millimetre
      const double expected = 2 * k + e == moved ? dragged : 0.0;
      QVERIFY2(std::abs(a - b - expected) < 0.0006,
               qPrintable(QString("extent %1: moved %2 mm, dragged %3 mm").arg(2 * k + e).arg((a - b) * 1e3).arg(expected * 1e3)));
    }
  // the spin boxes hold it and the registration gets it
  const std::vector<double> s = win.spins();
  QCOMPARE(s.size(), std::size_t{6});
  QCOMPARE(s[static_cast<std::size_t>(moved)], (sign > 0 ? after.box.max() : after.box.min())[axis] * 1e3);
  const auto settings = win.reg->settings();
  QVERIFY(settings.crop.has_value());
  QVERIFY(settings.crop->box.isApprox(after.box));
  QVERIFY(settings.crop->T_world_work.isApprox(after.T_world_work));
  // the handle sits on the moved face
  QVERIFY((win.handle->partPosition(part) - after.T_world_work * [&] {
             Eigen::Vector3d c = after.box.center();
             c[axis] = sign > 0 ? after.box.max()[axis] : after.box.min()[axis];
             return c;
           }()).norm() < 1e-9);
}

}  // namespace

class CropBoxHandleTest : public QObject {
  Q_OBJECT

 private slots:
  void faceDragMovesThatFaceByTheDraggedAmount() {
    Window win;
    dragFaceOutwards(win, Part::MaxX, 0, +1.0);
    QCOMPARE(win.w.document()->undoStack()->count(), 0);  // the crop is the panel's, not the cell's
    dragFaceOutwards(win, Part::MinY, 1, -1.0);
    dragFaceOutwards(win, Part::MaxZ, 2, +1.0);
  }

  void faceDragFollowsATurnedWorkFrame() {
    Window win;
    project::Cell cell = win.w.document()->model()->cell;
    cell.T_world_work.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    QVERIFY(win.w.document()->applyCellEdit("turn the work frame", std::move(cell)));
    win.editor->reset();
    win.frameTheBox();
    QVERIFY(!win.editor->crop().T_world_work.linear().isIdentity(1e-6));
    dragFaceOutwards(win, Part::MaxX, 0, +1.0);
    dragFaceOutwards(win, Part::MinY, 1, -1.0);
  }

  void centreDragMovesTheWholeBox() {
    Window win;
    const perception::CropBox before = win.editor->crop();
    const auto grab = win.handle->grabPoint(Part::Centre);
    QCOMPARE(win.handle->partAt(grab[0], grab[1]), Part::Centre);
    win.mouseDrag(grab, {grab[0] + 40, grab[1] + 25});
    const perception::CropBox after = win.editor->crop();
    QVERIFY2((after.box.sizes() - before.box.sizes()).cwiseAbs().maxCoeff() < 0.0015, "the size is kept");
    const Eigen::Vector3d moved = after.T_world_work.linear() * (after.box.center() - before.box.center());
    QVERIFY2(moved.norm() > 0.03, "the box moved");
    // in the view plane: no motion along the line of sight
    const double* dop = win.w.viewport()->renderer()->GetActiveCamera()->GetDirectionOfProjection();
    QVERIFY(std::abs(moved.dot(Eigen::Vector3d(dop[0], dop[1], dop[2]))) < 0.003);
    // and the box follows the mouse: its centre is under the release point
    win.settle();
    const auto now = win.display(win.handle->partPosition(Part::Centre));
    QVERIFY2(std::abs(now[0] - grab[0] - 40) <= 2 && std::abs(now[1] - grab[1] - 25) <= 2,
             qPrintable(QString("centre at %1 %2").arg(now[0] - grab[0]).arg(now[1] - grab[1])));
  }

  void spinBoxesMoveTheHandles() {
    Window win;
    const Eigen::Vector3d p0 = win.handle->partPosition(Part::MinZ);
    auto boxes = win.editor->findChildren<QDoubleSpinBox*>();
    QCOMPARE(boxes.size(), 6);
    boxes[4]->setValue(boxes[4]->value() - 50.0);  // min z
    const Eigen::Vector3d z = win.editor->crop().T_world_work.linear().col(2);
    QVERIFY((win.handle->partPosition(Part::MinZ) - (p0 - 0.05 * z)).norm() < 1e-9);
    // hidden with the box
    win.editor->setShown(false);
    QVERIFY(!win.handle->isVisible());
    const auto grab = win.handle->grabPoint(Part::MaxX);
    QCOMPARE(win.handle->partAt(grab[0], grab[1]), Part::None);
  }

  void cameraStillOrbitsBesideTheHandles() {
    Window win;
    vtkCamera* camera = win.w.viewport()->renderer()->GetActiveCamera();
    const Eigen::Vector3d eye0(camera->GetPosition());
    const perception::CropBox before = win.editor->crop();
    // a drag in an empty corner of the view orbits
    win.mouseDrag({30, 30}, {90, 40});
    QVERIFY((Eigen::Vector3d(camera->GetPosition()) - eye0).norm() > 1e-3);
    QVERIFY(win.editor->crop().box.isApprox(before.box));
  }
};

WELDCELL_QTEST_MAIN(CropBoxHandleTest)
#include "CropBoxHandleTest.moc"
