// The main window shell: menus, docks, About text, opening projects from the command line.
#include <QAction>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>

#include "QtTestMain.hpp"
#include "TestData.hpp"
#include "shell/AboutDialog.hpp"
#include "shell/LogDock.hpp"
#include "shell/MainWindow.hpp"

using weldcell::widgets::MainWindow;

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

  void aboutNamesLibraryVersions() {
    const QString text = weldcell::widgets::aboutText();
    for (const char* lib : {"Qt", "VTK", "PCL", "OMPL", "FCL", "assimp", "Eigen"}) QVERIFY2(text.contains(lib), lib);
    QVERIFY(text.contains(QString(qVersion())));
  }

  void missingProjectIsReportedAndNothingChanges() {
    MainWindow w;
    QVERIFY(!w.openProject("/nonexistent/cell.wcell", true));
    QVERIFY(w.projectPath().isEmpty());
    QVERIFY(w.logDock()->text().contains("/nonexistent/cell.wcell"));
    QVERIFY(w.statusBar()->currentMessage().contains("/nonexistent/cell.wcell"));
  }
};

WELDCELL_QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
