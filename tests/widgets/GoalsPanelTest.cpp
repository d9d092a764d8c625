// The goals panel: goals added, renamed, reordered and deleted (each one undo step); selecting
// a goal solves its IK and shows the robot there; choosing and preferring a solution; jogging;
// an unreachable goal is reported.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QSignalSpy>
#include <QSlider>
#include <QUndoStack>

#include "PanelTestSupport.hpp"
#include "QtTestMain.hpp"
#include "common/Units.hpp"
#include "project/CellEdits.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/goals/GoalsPanel.hpp"
#include "widgets/goals/JogPanel.hpp"

using namespace weldcell::widgets;
using weldcell::test::demoCell;
using Kind = ObjectRef::Kind;

class GoalsPanelTest : public QObject {
  Q_OBJECT

  CellDocument* doc_ = nullptr;
  GoalsPanel* panel_ = nullptr;

  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& g : doc_->model()->cell.goals) n.push_back(g.name);
    return n;
  }

 private slots:
  void initTestCase() {
    doc_ = new CellDocument(this);
    panel_ = new GoalsPanel(doc_, nullptr, nullptr);
  }
  void cleanupTestCase() { delete panel_; }
  void init() { doc_->reset(demoCell(), {}); }

  void listShowsTheGoals() {
    QCOMPARE(panel_->list()->count(), static_cast<int>(demoCell()->cell.goals.size()));
    QCOMPARE(panel_->list()->item(0)->text(), QString::fromStdString(demoCell()->cell.goals[0].name));
  }

  void selectingAGoalShowsTheRobotAtItsSolution() {
    panel_->list()->setCurrentRow(1);
    QCOMPARE(doc_->selection()->goal(), 1);
    const auto& goal = doc_->model()->cell.goals[1];
    const auto q = doc_->displayedJoints();
    QVERIFY(doc_->model()->tcpInWorld(q).isApprox(goal.T_world_tcp, 1e-6));
    QVERIFY(panel_->solutions()->count() >= 1);
    QVERIFY2(panel_->statusText().contains("reachable"), qPrintable(panel_->statusText()));
    QCOMPARE(doc_->undoStack()->count(), 0);  // showing is not an edit
  }

  void choosingAndPreferringASolution() {
    panel_->list()->setCurrentRow(0);
    if (panel_->solutions()->count() < 2) QSKIP("goal 0 has a single IK solution");
    const auto first = doc_->displayedJoints();
    panel_->solutions()->setCurrentIndex(1);
    QVERIFY(!doc_->displayedJoints().isApprox(first));
    QVERIFY(doc_->model()->tcpInWorld(doc_->displayedJoints()).isApprox(doc_->model()->cell.goals[0].T_world_tcp, 1e-6));
    const auto chosen = doc_->displayedJoints();
    panel_->preferSelectedSolution();
    QCOMPARE(doc_->undoStack()->count(), 1);
    QVERIFY(doc_->model()->cell.goals[0].preferredConfiguration.has_value());
    QVERIFY(doc_->model()->cell.goals[0].preferredConfiguration->isApprox(chosen));
  }

  void addAtTcpRenameReorderDelete() {
    const auto n0 = doc_->model()->cell.goals.size();
    panel_->list()->setCurrentRow(0);
    auto q = doc_->displayedJoints();
    q[0] += 0.2;
    doc_->setDisplayedJoints(q);
    panel_->addAtTcp();
    QCOMPARE(doc_->model()->cell.goals.size(), n0 + 1);
    QCOMPARE(doc_->selection()->goal(), 1);  // inserted after the selected goal, and selected
    QCOMPARE(doc_->model()->cell.goals[1].name, std::string("goal"));
    QVERIFY(doc_->model()->cell.goals[1].T_world_tcp.isApprox(doc_->model()->tcpInWorld(q), 1e-9));

    panel_->list()->item(1)->setText("seam start");
    QCOMPARE(doc_->model()->cell.goals[1].name, std::string("seam start"));
    panel_->list()->item(1)->setText(QString::fromStdString(doc_->model()->cell.goals[0].name));  // taken
    QCOMPARE(doc_->model()->cell.goals[1].name, std::string("seam start"));
    QCOMPARE(panel_->list()->item(1)->text(), QString("seam start"));

    panel_->moveSelected(+1);
    QCOMPARE(doc_->model()->cell.goals[2].name, std::string("seam start"));
    QCOMPARE(doc_->selection()->goal(), 2);
    panel_->moveSelected(-1);
    panel_->moveSelected(-1);
    QCOMPARE(doc_->model()->cell.goals[0].name, std::string("seam start"));

    panel_->deleteSelected();
    QCOMPARE(doc_->model()->cell.goals.size(), n0);
    QCOMPARE(doc_->undoStack()->count(), 6);  // add, rename, 3 moves, delete
    while (doc_->undoStack()->canUndo()) doc_->undoStack()->undo();
    QCOMPARE(names(), [] {
      std::vector<std::string> n;
      for (const auto& g : demoCell()->cell.goals) n.push_back(g.name);
      return n;
    }());
  }

  void goalsFromTheSeams() {
    weldcell::project::Cell empty = demoCell()->cell;
    empty.goals.clear();
    QVERIFY(doc_->applyCellEdit("clear", empty));
    QCOMPARE(panel_->list()->count(), 0);
    panel_->addFromSections();
    QCOMPARE(doc_->model()->cell.goals.size(), demoCell()->sections.size());
    QCOMPARE(doc_->undoStack()->count(), 2);
    panel_->addFromSections();  // nothing left to add
    QCOMPARE(doc_->undoStack()->count(), 2);
  }

  void unreachableGoalIsReported() {
    QSignalSpy status(panel_, &GoalsPanel::statusMessage);
    auto far = doc_->model()->cell.goals[0].T_world_tcp;
    far.translation() += Eigen::Vector3d(5.0, 0, 0);
    auto edited = weldcell::project::setGoalPose(doc_->model()->cell, 0, far);
    QVERIFY(edited.ok());
    QVERIFY(doc_->applyCellEdit("move away", *edited));
    panel_->list()->setCurrentRow(0);
    QVERIFY2(panel_->statusText().contains("unreachable"), qPrintable(panel_->statusText()));
    QVERIFY(!panel_->reachOf(0).reachable());
    QVERIFY(!status.isEmpty());
    QVERIFY(panel_->list()->item(0)->foreground().color() == QColor(200, 20, 20));
  }

  void jogMovesTheDisplayedJointsWithinTheLimits() {
    JogPanel* jog = panel_->jog();
    QCOMPARE(jog->jointCount(), 6);
    const auto& limits = doc_->model()->robot.limits(0);
    QVERIFY(std::abs(jog->slider(0)->maximum() / 10.0 - weldcell::units::radToDeg(limits.upper)) < 0.2);
    jog->slider(0)->setValue(300);  // 30 degrees
    QVERIFY(std::abs(doc_->displayedJoints()[0] - weldcell::units::degToRad(30.0)) < 1e-9);
    QVERIFY(std::abs(jog->spinBox(0)->value() - 30.0) < 1e-9);
    QVERIFY(jog->tcpText().contains("mm"));
    QCOMPARE(doc_->undoStack()->count(), 0);
  }
};

WELDCELL_QTEST_MAIN(GoalsPanelTest)
#include "GoalsPanelTest.moc"
