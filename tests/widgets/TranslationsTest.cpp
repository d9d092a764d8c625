// The German translation is compiled into the binary and translates the shell.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>

#include "QtTestMain.hpp"
#include "widgets/flow/FlowDocks.hpp"
#include "widgets/planning/PlanStatusText.hpp"
#include "widgets/planning/PlanningPanel.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/shell/Translations.hpp"
#include "widgets/tasks/BackgroundTask.hpp"

class TranslationsTest : public QObject {
  Q_OBJECT

 private slots:
  void germanTranslatesTheMenus() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "de"), QString("de"));
    weldcell::widgets::MainWindow w;
    QStringList menus;
    for (QAction* a : w.menuBar()->actions()) menus << a->text().remove('&');
    QCOMPARE(menus, (QStringList{"Datei", "Bearbeiten", "Ansicht", "Planung", "Hilfe"}));
  }

  void germanTranslatesTheCropBoxEditor() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "de"), QString("de"));
    QCOMPARE(QCoreApplication::translate("weldcell::widgets::CropBoxEditor", "Show crop box"), QString("Zuschnittquader zeigen"));
    const QString tip = QCoreApplication::translate(
        "weldcell::widgets::CropBoxEditor", "In the 3D view, drag a sphere to move that face of the box, the cube to move the whole box");
    QVERIFY2(tip.startsWith("In der 3D-Ansicht"), qPrintable(tip));
  }

  void germanTranslatesThePlanningStatusesAndVerdicts() {
    using weldcell::planning::PlanStatus;
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "de"), QString("de"));
    QCOMPARE(weldcell::widgets::planStatusText(PlanStatus::Success), QString("Erfolg"));
    QCOMPARE(weldcell::widgets::planStatusText(PlanStatus::NoSolution), QString("keine Lösung"));
    QCOMPARE(weldcell::widgets::planStatusText(PlanStatus::CheckFailed), QString("Prüfung nicht bestanden"));
    weldcell::widgets::PlannedPath failed;  // a leg that found no path: nothing checked
    failed.result.legs.resize(1);
    failed.result.legs.front().status = PlanStatus::NoSolution;
    QCOMPARE(weldcell::widgets::checkVerdictText(failed), QString("nicht geprüft: keine Lösung"));
  }

  void germanPlanningTableAndStatusBarAfterAPlan() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "de"), QString("de"));
    weldcell::widgets::MainWindow w;
    w.resize(1400, 900);
    w.show();
    QVERIFY(w.openProject(QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell", true));
    auto* panel = w.flowDocks()->planning();
    panel->findChild<QComboBox*>("planner")->setCurrentText("BiTRRT");
    panel->findChild<QSpinBox*>("seed")->setValue(7);
    panel->findChild<QDoubleSpinBox*>("timeLimit")->setValue(20.0);
    panel->findChild<QComboBox*>("from")->setCurrentText("home");
    QVERIFY(w.cellModel() && !w.cellModel()->cell.goals.empty());
    panel->findChild<QComboBox*>("to")->setCurrentText(QString::fromStdString(w.cellModel()->cell.goals.front().name));
    QVERIFY(panel->planTransition());
    QVERIFY(panel->task()->waitForFinished(300000));
    QCoreApplication::processEvents();
    const auto path = panel->path();
    QVERIFY(path);
    QVERIFY2(path->passed(), path->verdict().c_str());
    QCOMPARE(panel->table()->item(0, 1)->text(), QString("Erfolg"));
    const QString verdict = panel->findChild<QLabel*>("verdict")->text();
    QVERIFY2(verdict.contains("bestanden (") && verdict.contains("Zustände geprüft"), qPrintable(verdict));
    QVERIFY2(!verdict.contains("passed"), qPrintable(verdict));
    const QString status = w.statusBar()->currentMessage();
    QCOMPARE(status, QString("Geplant: Übergang geplant und geprüft"));
  }

  void unknownLanguageFallsBackToEnglish() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "xx"), QString("en"));
  }
};

WELDCELL_QTEST_MAIN(TranslationsTest)
#include "TranslationsTest.moc"
