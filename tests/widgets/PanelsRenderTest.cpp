// Render tests of the main states against baselines (tests/data/baselines, with a tolerance):
// the demo cell on its pedestal, a goal in collision in red with the robot at it, and the
// registration before/after views. Picking in the view selects in the tree and the properties.
#include <QDockWidget>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QTreeWidget>
#include <QUndoStack>

#include "PanelTestSupport.hpp"
#include "QtTestMain.hpp"
#include "RenderBaseline.hpp"
#include "project/CellEdits.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/goals/GoalHandle.hpp"
#include "widgets/goals/GoalsPanel.hpp"
#include "widgets/properties/PropertiesPanel.hpp"
#include "widgets/registration/RegistrationPanel.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/scene/RobotActors.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/shell/SceneTreeDock.hpp"
#include "widgets/viewport/Viewport.hpp"

using namespace weldcell::widgets;
using Kind = ObjectRef::Kind;

namespace {

struct Window {
  MainWindow w;
  Window() {
    w.resize(1400, 900);
    if (!w.openProject(weldcell::test::demoPath(), true)) qFatal("cannot open the demo");
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) qFatal("not exposed");
    w.viewport()->setStandardView(Viewport::StandardView::Iso);
    w.viewport()->fitToView();
  }
  QImage view() {
    QCoreApplication::processEvents();
    return w.viewport()->grabFramebuffer();
  }
  /// The whole window, for looking at the panels (not compared).
  void saveWindow(const QString& name) {
    QCoreApplication::processEvents();
    w.grabWindow().save(QDir::temp().filePath("weldcell-window-" + name + ".png"));
  }
};

}  // namespace

class PanelsRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void demoCellMatchesTheBaseline() {
    Window win;
    QVERIFY(win.w.scene()->propCount("robot") > win.w.scene()->robot()->actorCount());  // the pedestal is drawn
    const QString why = weldcell::test::baselineMismatch(win.view(), "demo-cell");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void unreachableGoalIsRed() {
    Window win;
    CellDocument* doc = win.w.document();
    auto T = doc->model()->cell.goals[0].T_world_tcp;
    T.translation().y() -= 1.6;  // beside the bench, beyond the arm's reach
    auto edited = weldcell::project::setGoalPose(doc->model()->cell, 0, T);
    QVERIFY(edited.ok());
    QVERIFY(doc->applyCellEdit("sink goal", *edited));
    doc->selection()->setCurrent({Kind::Goal, 0});
    auto* goals = win.w.findChild<GoalsPanel*>();
    QVERIFY(goals);
    QVERIFY(!goals->reachOf(0).reachable());
    const Eigen::Vector3d c = win.w.scene()->colourOf({Kind::Goal, 0});
    QVERIFY2(c.x() > 0.8 && c.y() < 0.5 && c.z() < 0.5, "the goal marker is red");
    QVERIFY2(goals->statusText().contains("collision") || goals->statusText().contains("unreachable"), qPrintable(goals->statusText()));
    win.saveWindow("goal-unreachable");
    const QString why = weldcell::test::baselineMismatch(win.view(), "goal-unreachable");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void pickingSelectsInTreeAndProperties() {
    Window win;
    CellDocument* doc = win.w.document();
    // the workbench's centre projected into the view is on the bench (or the part lying on it)
    win.view();
    vtkRenderer* r = win.w.viewport()->renderer();
    const Eigen::Vector3d p = doc->model()->cell.workbench.T_world_bench.translation() + Eigen::Vector3d(0, 0.5, 0.3);
    r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    r->WorldToDisplay();
    const double* dp = r->GetDisplayPoint();  // the renderer's own array: picking overwrites it
    const double d[2] = {dp[0], dp[1]};
    const ObjectRef picked = win.w.scene()->pick(static_cast<int>(d[0]), static_cast<int>(d[1]));
    QVERIFY2(picked.kind == Kind::Workbench || picked.kind == Kind::Workpiece || picked.kind == Kind::Fixture,
             qPrintable(QString::number(static_cast<int>(picked.kind))));
    emit win.w.viewport()->clicked(static_cast<int>(d[0]), static_cast<int>(d[1]));
    QCOMPARE(doc->selection()->current(), picked);
    QVERIFY(win.w.sceneDock()->tree()->currentItem() == win.w.sceneDock()->itemOf(picked));
    auto* props = win.w.findChild<PropertiesPanel*>();
    QVERIFY(props && !props->title().contains("Select an object"));
    win.saveWindow("picked");
    // and the tree selects in 3D: the fixture is tinted
    const Eigen::Vector3d before = win.w.scene()->colourOf({Kind::Fixture, 0});
    win.w.sceneDock()->tree()->setCurrentItem(win.w.sceneDock()->itemOf({Kind::Fixture, 0}));  // as a click does
    QCOMPARE(doc->selection()->current(), (ObjectRef{Kind::Fixture, 0}));
    QVERIFY(!win.w.scene()->colourOf({Kind::Fixture, 0}).isApprox(before));
  }

  void handleDragMovesTheGoalInOneUndoStep() {
    Window win;
    CellDocument* doc = win.w.document();
    doc->selection()->setCurrent({Kind::Goal, 1});
    win.saveWindow("goal-handle");
    auto* goals = win.w.findChild<GoalsPanel*>();
    GoalHandle* handle = goals->handle();
    QVERIFY(handle);
    win.view();
    const auto grab = handle->grabPoint(GoalHandle::Part::MoveZ);
    QCOMPARE(handle->partAt(grab[0], grab[1]), GoalHandle::Part::MoveZ);
    const Eigen::Vector3d p0 = doc->model()->cell.goals[1].T_world_tcp.translation();
    const Eigen::Vector3d z = doc->model()->cell.goals[1].T_world_tcp.linear().col(2);
    QVERIFY(handle->press(grab[0], grab[1]));
    for (int k = 1; k <= 5; ++k) handle->drag(grab[0], grab[1] + 4 * k);
    handle->release(grab[0], grab[1] + 20);
    QCOMPARE(doc->undoStack()->count(), 1);
    const Eigen::Vector3d moved = doc->model()->cell.goals[1].T_world_tcp.translation() - p0;
    QVERIFY2(moved.norm() > 0.005, "the goal moved");
    QVERIFY2((moved - moved.dot(z) * z).norm() < 1e-6, "along its z axis only");
    // IK followed: the robot shows the goal's solution
    if (goals->reachOf(1).reachable())
      QVERIFY(doc->model()->tcpInWorld(doc->displayedJoints()).isApprox(doc->model()->cell.goals[1].T_world_tcp, 1e-6));
    doc->undoStack()->undo();
    QVERIFY(doc->model()->cell.goals[1].T_world_tcp.translation().isApprox(p0));
  }

  void goalHandleIsDrawnOverTheWorkpiece() {
    // The saddle goal lies on the seam, half of the handle inside the chord and brace: every
    // arrow and ring must still show its colour where it is grabbed.
    Window win;
    CellDocument* doc = win.w.document();
    doc->selection()->setCurrent({Kind::Goal, 1});
    GoalHandle* handle = win.w.findChild<GoalsPanel*>()->handle();
    QVERIFY(handle && handle->goal() == 1);
    const QImage img = win.view();
    using P = GoalHandle::Part;
    const P parts[6] = {P::MoveX, P::MoveY, P::MoveZ, P::TurnX, P::TurnY, P::TurnZ};
    for (int i = 0; i < 6; ++i) {
      const auto g = handle->grabPoint(parts[i]);
      const int channel = i % 3;  // x red, y green, z blue
      bool seen = false;
      for (int dy = -2; dy <= 2 && !seen; ++dy)
        for (int dx = -2; dx <= 2 && !seen; ++dx) {
          const QPoint at(g[0] + dx, img.height() - 1 - (g[1] + dy));
          if (!img.rect().contains(at)) continue;
          const QColor c = img.pixelColor(at);
          const int v[3] = {c.red(), c.green(), c.blue()};
          seen = v[channel] > v[(channel + 1) % 3] + 40 && v[channel] > v[(channel + 2) % 3] + 40;
        }
      QVERIFY2(seen, qPrintable(QString("part %1 is hidden at %2, %3").arg(i).arg(g[0]).arg(g[1])));
    }
  }

  void fitToViewFramesTheCellNotTheGoalHandle() {
    Window win;
    CellDocument* doc = win.w.document();
    doc->selection()->setCurrent({Kind::Goal, 1});  // the robot at the goal, the handle on it
    auto* goals = win.w.findChild<GoalsPanel*>();
    QVERIFY(goals->handle() && goals->handle()->goal() == 1);
    win.w.viewport()->setStandardView(Viewport::StandardView::Iso);
    win.view();
    for (int k = 0; k < 3; ++k) win.w.viewport()->fitToView();  // must not zoom out step by step
    double with[3];
    win.w.viewport()->renderer()->GetActiveCamera()->GetPosition(with);
    goals->handle()->setGoal(-1);  // the same scene without the handle
    win.w.viewport()->fitToView();
    double without[3];
    win.w.viewport()->renderer()->GetActiveCamera()->GetPosition(without);
    for (int i = 0; i < 3; ++i)
      QVERIFY2(std::abs(with[i] - without[i]) < 1e-6, qPrintable(QString::number(with[i] - without[i])));
  }

  void registrationBeforeAndAfter() {
    Window win;
    auto* reg = win.w.findChild<RegistrationPanel*>();
    QVERIFY(reg);
    win.w.findChild<QDockWidget*>("RegistrationDock")->raise();
    reg->capture();
    reg->waitForJob();
    reg->runRegistration();
    reg->waitForJob();
    QVERIFY2(reg->result() && reg->result()->converged, qPrintable(reg->errorText()));
    win.w.viewport()->setStandardView(Viewport::StandardView::Top);
    win.w.viewport()->fitToView();
    reg->setShowAfter(false);
    QString why = weldcell::test::baselineMismatch(win.view(), "registration-before");
    QVERIFY2(why.isEmpty(), qPrintable(why));
    reg->setShowAfter(true);
    win.saveWindow("registration-after");
    why = weldcell::test::baselineMismatch(win.view(), "registration-after");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }
};

WELDCELL_QTEST_MAIN(PanelsRenderTest)
#include "PanelsRenderTest.moc"
