// The main window shell: menus, docks, About text, opening projects from the command line.
#include <QAction>
#include <QDockWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QTabBar>
#include <QStatusBar>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include "QtTestMain.hpp"
#include "TestData.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/registration/RegistrationPanel.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/shell/AboutDialog.hpp"
#include "widgets/shell/DockTitles.hpp"
#include "widgets/shell/LogDock.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/viewport/Viewport.hpp"

using weldcell::widgets::MainWindow;

namespace {

/// The main window on the demo cell, on screen.
bool showDemo(MainWindow& w) {
  w.resize(1200, 800);
  if (!w.openProject(QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell", true)) return false;
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void hasMenusAndDocks() {
    MainWindow w;
    QStringList menus;
    for (QAction* a : w.menuBar()->actions()) menus << a->text().remove('&');
    QCOMPARE(menus, (QStringList{"File", "Edit", "View", "Planning", "Help"}));
    QStringList docks;
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) docks << d->objectName();
    for (const char* name : {"SceneDock", "PropertiesDock", "RegistrationDock", "GoalsDock", "PlanningDock", "LogDock",
                             "TimelineDock", "PlotsDock", "ComparisonDock", "CloudsDock"})
      QVERIFY2(docks.contains(name), name);
    QVERIFY(w.viewport() != nullptr);
    QVERIFY(w.statusBar() != nullptr);
  }

  void registrationDockKeepsRegisterAndCancelInView() {
    // at 1400x900 the forms scroll; Register and Cancel sit in a bar below them, never below the fold
    MainWindow w;
    w.resize(1400, 900);
    QVERIFY(w.openProject(QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell", true));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* dock = w.findChild<QDockWidget*>("RegistrationDock");
    QVERIFY(dock);
    dock->raise();
    QCoreApplication::processEvents();
    auto* panel = w.findChild<weldcell::widgets::RegistrationPanel*>();
    QVERIFY(panel);
    for (QPushButton* b : {panel->registerButton(), panel->cancelButton()}) {
      QVERIFY(b->isVisible());
      const QRect inDock(b->mapTo(dock, QPoint(0, 0)), b->size());
      QVERIFY2(dock->rect().contains(inDock), qPrintable(QString("%1 at %2,%3 %4x%5, dock %6x%7")
                                                              .arg(b->text()).arg(inDock.x()).arg(inDock.y())
                                                              .arg(inDock.width()).arg(inDock.height())
                                                              .arg(dock->width()).arg(dock->height())));
      QCOMPARE(b->visibleRegion().boundingRect(), b->rect());  // not clipped by a scroll area
    }
  }

  void dockTabsAreShortWithTheFullNameAsTooltip() {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QMap<QString, QString> tips;  // tab text -> tooltip
    for (QTabBar* bar : w.findChildren<QTabBar*>())
      for (int i = 0; i < bar->count(); ++i) {
        tips[bar->tabText(i)] = bar->tabToolTip(i);
        if (!bar->isVisible()) continue;
        // readable: the tab is as wide as its text (not elided to "Registra…")
        QVERIFY2(bar->tabRect(i).width() >= bar->fontMetrics().horizontalAdvance(bar->tabText(i)),
                 qPrintable(bar->tabText(i)));
      }
    QCOMPARE(tips.value("Register"), QString("Registration"));
    QCOMPARE(tips.value("Plan"), QString("Planning"));
    QCOMPARE(tips.value("Compare"), QString("Planner Comparison"));
    QCOMPARE(tips.value("Clouds"), QString("Point Clouds"));
    QVERIFY(tips.contains("Goals"));
    QCOMPARE(weldcell::widgets::dockFullName(w.findChild<QDockWidget*>("RegistrationDock")), QString("Registration"));
  }

  void shortcutsWorkWithTheFocusInTheView() {
    // the view is a native window: its keys must still reach the main window's shortcuts
    MainWindow w;
    QVERIFY(showDemo(w));
    QWindow* view = w.viewport()->surface();
    QTRY_VERIFY(view->isExposed());
    view->requestActivate();
    QTRY_COMPARE(QGuiApplication::focusWindow(), view);
    vtkCamera* camera = w.viewport()->renderer()->GetActiveCamera();
    QTest::keyClick(view, Qt::Key_7);  // View > Top
    QTRY_VERIFY(camera->GetDirectionOfProjection()[2] < -0.999);
    QTest::keyClick(view, Qt::Key_1);  // View > Front
    QTRY_VERIFY(camera->GetDirectionOfProjection()[1] > 0.999);
    // an edit, then Ctrl+Z typed in the view undoes it
    QUndoStack* undo = w.undoStack();
    QVERIFY(w.importFile(QString(WELDCELL_SOURCE_DIR) + "/resources/tools/swan_neck_torch/meshes/swan_neck_torch.stl",
                         "fixture"));
    const int edits = undo->index();
    QVERIFY(edits > 0);
    view->requestActivate();
    QTRY_COMPARE(QGuiApplication::focusWindow(), view);
    QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(undo->index(), edits - 1);
  }

  void aFileDroppedOnTheViewIsImported() {
    // drag-and-drop events that reach the view's native window go to the main window
    MainWindow w;
    QVERIFY(showDemo(w));
    QSignalSpy dropped(&w, &MainWindow::cloudDropped);
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QString(WELDCELL_SOURCE_DIR) + "/tests/data/fuzz/seeds/small.pcd")});
    QWindow* view = w.viewport()->surface();
    const QPoint at(w.viewport()->width() / 2, w.viewport()->height() / 2);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &drop);
    QCOMPARE(dropped.count(), 1);
    QMimeData text;
    text.setText("not a file");
    QDragEnterEvent refused(at, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &refused);
    QVERIFY(!refused.isAccepted());
  }

  void windowScreenshotHoldsTheView() {
    // QWidget::grab leaves a native window out; grabWindow draws the view into the shot
    MainWindow w;
    QVERIFY(showDemo(w));
    const QImage view = w.viewport()->grabFramebuffer();
    const QImage shot = w.grabWindow().toImage();
    QVERIFY(!view.isNull());
    int same = 0, samples = 0;
    for (int y = 10; y < view.height(); y += 37)
      for (int x = 10; x < view.width(); x += 37, ++samples) {
        const QPoint at = w.viewport()->mapTo(&w, QPoint(x, y));
        if (shot.pixel(at) == view.pixel(x, y)) ++same;
      }
    QVERIFY2(same == samples, qPrintable(QString("%1 of %2 samples match").arg(same).arg(samples)));
  }

  void logCountsARepeatedMessageOnOneLine() {
    weldcell::widgets::LogDock log;
    log.append("info", "collision", "matrix loaded");
    log.append("info", "collision", "matrix loaded");
    log.append("info", "collision", "matrix loaded");
    log.append("warning", "planning", "slow");
    log.append("info", "collision", "matrix loaded");
    const QStringList lines = log.text().split('\n');
    QCOMPARE(lines.size(), 3);
    QVERIFY2(lines[0].endsWith("[collision] matrix loaded  (\u00d73)"), qPrintable(lines[0]));
    QVERIFY(lines[1].endsWith("[planning] slow"));
    QVERIFY(lines[2].endsWith("[collision] matrix loaded"));
  }

  void aboutNamesLibraryVersions() {
    const QString text = weldcell::widgets::aboutText();
    for (const char* lib : {"Qt", "VTK", "PCL", "OMPL", "FCL", "OpenCASCADE", "Eigen", "tinyxml2"}) QVERIFY2(text.contains(lib), lib);
    QVERIFY(text.contains(QString(qVersion())));
  }

  void missingProjectIsReportedAndNothingChanges() {
    MainWindow w;
    QVERIFY(!w.openProject("/nonexistent/cell.wcell", true));
    QVERIFY(w.projectPath().isEmpty());
    QVERIFY(w.logDock()->text().contains("/nonexistent/cell.wcell"));
    QVERIFY(w.statusBar()->currentMessage().contains("/nonexistent/cell.wcell"));
  }

  void dirtyMarkerSaveAsAndReopen() {
    MainWindow w;
    const QString demo = QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell";
    QVERIFY(w.openProject(demo, true));
    QVERIFY(w.windowTitle().contains("[*]"));
    QVERIFY(!w.isWindowModified());
    weldcell::project::Cell c = w.cellModel()->cell;
    c.workbench.T_world_bench.translation().x() += 0.05;
    QVERIFY(w.document()->applyCellEdit("Move workbench", c));
    QVERIFY(w.isWindowModified());
    QCOMPARE(w.undoStack()->count(), 1);
    // Edit menu: Ctrl+Z undoes, Ctrl+Shift+Z redoes
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
      if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_Z)) undo = a;
      if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)) redo = a;
    }
    QVERIFY(undo && redo);
    undo->trigger();
    QVERIFY(!w.isWindowModified());
    redo->trigger();
    QVERIFY(w.isWindowModified());

    QTemporaryDir dir;
    const QString path = dir.filePath("moved.wcell");
    QString error;
    QVERIFY2(w.document()->saveAs(path, &error), qPrintable(error));
    QVERIFY(!w.isWindowModified());
    QVERIFY(w.windowTitle().contains("moved.wcell"));
    MainWindow again;
    QVERIFY(again.openProject(path, true));
    QVERIFY(std::abs(again.cellModel()->cell.workbench.T_world_bench.translation().x() - c.workbench.T_world_bench.translation().x()) < 1e-9);
  }

  void anImportedStepPartBecomesTheWorkpieceWithItsSeams() {
    // the import's first choice: the part's tubes found (a STEP B-rep's cylinders), stored with
    // the workpiece in the same undo step; its weld sections follow
    MainWindow w;
    QVERIFY(w.openProject(QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell", true));
    const QString step = QString(WELDCELL_SOURCE_DIR) + "/tests/data/step/t-joint.step";
    QVERIFY(w.importFile(step, "workpiece-seams"));
    const auto& wp = w.cellModel()->cell.workpiece;
    QVERIFY(!wp.isParametric());
    QVERIFY(wp.foundJoint.has_value());
    QCOMPARE(wp.foundJoint->braces.size(), std::size_t{1});
    QVERIFY(wp.foundJoint->source == weldcell::geometry::TubeSource::Step);
    QVERIFY(w.cellModel()->workpiece.triangleCount() > 100);
    QCOMPARE(w.undoStack()->count(), 1);
    QCOMPARE(w.undoStack()->undoText(), QString("Import workpiece t-joint.step with its seams"));
    QCOMPARE(w.cellModel()->sections.size(), std::size_t{4});  // crown heel, saddles, crown toe
    QVERIFY(w.scene()->propCount("seams") > 0);
    // a part without tubes: nothing changes, the reason is logged
    QVERIFY(!w.importFile(QString(WELDCELL_SOURCE_DIR) + "/resources/tools/swan_neck_torch/meshes/swan_neck_torch.stl",
                          "workpiece-seams"));
    QVERIFY(w.logDock()->text().contains("No seams found"));
    QCOMPARE(w.undoStack()->count(), 1);
    QVERIFY(w.cellModel()->cell.workpiece.foundJoint.has_value());
    w.undoStack()->undo();
    QVERIFY(w.cellModel()->cell.workpiece.isParametric());
  }

  void importedMeshBecomesAFixtureAndCloudsAreRouted() {
    MainWindow w;
    QVERIFY(w.openProject(QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell", true));
    const auto n = w.cellModel()->cell.fixtures.size();
    const QString stl = QString(WELDCELL_SOURCE_DIR) + "/resources/tools/swan_neck_torch/meshes/swan_neck_torch.stl";
    QVERIFY(w.importFile(stl, "fixture"));
    QCOMPARE(w.cellModel()->cell.fixtures.size(), n + 1);
    QCOMPARE(w.cellModel()->cell.fixtures.back().name, std::string("swan_neck_torch"));
    QVERIFY(w.cellModel()->fixtureMeshes.back() != nullptr);
    QCOMPARE(w.undoStack()->count(), 1);
    QSignalSpy clouds(&w, &MainWindow::cloudDropped);
    QVERIFY(w.importFile(QString(WELDCELL_SOURCE_DIR) + "/tests/data/fuzz/seeds/small.pcd", "cloud"));
    QCOMPARE(clouds.count(), 1);
    QVERIFY(!w.importFile("/nonexistent/scene.pcd", "cloud"));  // no dialog: reported, nothing routed
    QCOMPARE(clouds.count(), 1);
    QVERIFY(w.logDock()->text().contains("/nonexistent/scene.pcd"));
    QVERIFY(!w.importFile("/data/notes.txt", "fixture"));
    QVERIFY(!w.importFile("/nonexistent/part.stl", "workpiece"));
    QVERIFY(w.logDock()->text().contains("/nonexistent/part.stl"));
    QCOMPARE(w.undoStack()->count(), 1);
  }
};

WELDCELL_QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
