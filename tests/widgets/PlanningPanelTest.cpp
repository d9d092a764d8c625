// The planning panel drives the core's planner on the demo cell off the GUI thread: a seeded
// transition fills the table and gives the same trajectory as calling the core directly;
// Cancel stops a sequence and leaves the cell as it was.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "planning/MotionPlanner.hpp"
#include "project/CellCollision.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/planning/PlanningPanel.hpp"
#include "widgets/tasks/BackgroundTask.hpp"

using namespace weldcell;
using weldcell::widgets::CellDocument;
using weldcell::widgets::PlanningPanel;

class PlanningPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void seededTransitionFillsTheTableAndMatchesTheCore() {
    const auto model = test::demoCellModel();
    QVERIFY(model);
    QVERIFY(!model->cell.goals.empty());
    CellDocument doc;
    doc.reset(model, test::demoProjectPath());
    PlanningPanel panel(&doc);
    // the cell's objective (integral_cost: weighted c_pos + c_orient) is the one shown and used
    QCOMPARE(panel.findChild<QComboBox*>("objective")->currentData().toInt(), static_cast<int>(planning::ObjectiveType::Weighted));
    QCOMPARE(panel.request().objective, planning::ObjectiveType::Weighted);
    panel.findChild<QComboBox*>("planner")->setCurrentText("BiTRRT");
    panel.findChild<QSpinBox*>("seed")->setValue(7);
    panel.findChild<QDoubleSpinBox*>("timeLimit")->setValue(20.0);
    panel.findChild<QComboBox*>("from")->setCurrentText("home");
    const QString goal = QString::fromStdString(model->cell.goals.front().name);
    panel.findChild<QComboBox*>("to")->setCurrentText(goal);
    QSignalSpy planned(&panel, &PlanningPanel::pathPlanned);
    QVERIFY(panel.planTransition());
    QVERIFY(!panel.planTransition());  // one at a time
    QVERIFY(panel.task()->waitForFinished(300000));
    QCOMPARE(planned.count(), 1);
    const auto path = panel.path();
    QVERIFY(path);
    QVERIFY2(path->passed(), path->verdict().c_str());
    QCOMPARE(path->planner, std::string("BiTRRT"));
    QCOMPARE(path->seed, 7u);

    // the table: one transition, its status and numbers
    auto* table = panel.table();
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 0)->text(), "home -> " + goal);
    QCOMPARE(table->item(0, 1)->text(), QString("success"));
    const auto& leg = path->result.legs.front();
    QCOMPARE(table->item(0, 2)->text(), QString::number(leg.planningTime * 1e3, 'f', 1));
    QCOMPARE(table->item(0, 3)->text(), QString::number(leg.icPos, 'f', 4));
    QCOMPARE(table->item(0, 5)->text(), QString::number(leg.duration, 'f', 2));
    QVERIFY(panel.findChild<QLabel*>("verdict")->text().contains("passed"));

    // the trajectory: from home to a usable IK solution of the goal, labelled, with the TCP path
    const auto& traj = path->trajectory();
    QVERIFY(traj.points.front().q.isApprox(model->home, 1e-9));
    auto world = project::makeCollisionWorld(*model);
    QVERIFY(world.ok());
    const auto goals = project::planningGoals(*model, *world, {goal.toStdString()});
    QVERIFY(goals.ok());
    bool atGoal = false;
    for (const auto& q : goals->front().configurations) atGoal = atGoal || traj.points.back().q.isApprox(q, 1e-6);
    QVERIFY(atGoal);
    QCOMPARE(traj.waypoints.back().label, goal.toStdString());
    QVERIFY(traj.waypoints.back().approach);
    QCOMPARE(path->tcpWorld.size(), traj.points.size());
    QVERIFY((path->tcpWorld.back() - model->cell.goals.front().T_world_tcp.translation()).norm() < 1e-3);
    QVERIFY(path->spans.empty());

    // the GUI planned what the core plans for the same seeded request
    auto r = panel.request();
    r.start = model->home;
    r.goals = goals->front().configurations;
    const auto direct = planning::plan(*world, model->tool.T_flange_tcp, r);
    QVERIFY(direct.ok());
    QCOMPARE(direct.waypoints.size(), leg.waypoints.size());
    for (std::size_t i = 0; i < direct.waypoints.size(); ++i) QVERIFY(direct.waypoints[i].isApprox(leg.waypoints[i], 1e-9));
    QCOMPARE(direct.duration, leg.duration);
  }

  void cancelStopsASequenceAndLeavesTheCell() {
    const auto model = test::demoCellModel();
    CellDocument doc;
    doc.reset(model, test::demoProjectPath());
    PlanningPanel panel(&doc);
    panel.findChild<QDoubleSpinBox*>("timeLimit")->setValue(60.0);
    QVERIFY(panel.planSequence());
    panel.cancel();
    QVERIFY(panel.task()->waitForFinished(120000));
    const auto path = panel.path();
    QVERIFY(path);
    QVERIFY(!path->passed());
    QVERIFY(path->result.legs.empty() || path->result.legs.back().status == planning::PlanStatus::Cancelled);
    QCOMPARE(doc.model(), model);  // the cell is untouched
    QVERIFY(!doc.isDirty());
  }

  void nothingToPlanWithoutACell() {
    CellDocument doc;
    PlanningPanel panel(&doc);
    QVERIFY(!panel.planTransition());
    QVERIFY(!panel.planSequence());
    QVERIFY(!panel.path());
  }
};

WELDCELL_QTEST_MAIN(PlanningPanelTest)
#include "PlanningPanelTest.moc"
