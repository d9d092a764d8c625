// The timeline: scrubbing and playing set the document's displayed joints to the trajectory's
// state at that time; speed, loop and the red spans of a failing trajectory.
#include <QSignalSpy>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/planning/PlanJob.hpp"
#include "widgets/timeline/TimelineBar.hpp"
#include "widgets/timeline/TimelinePanel.hpp"

using namespace weldcell;
using weldcell::widgets::CellDocument;
using weldcell::widgets::PlannedPath;
using weldcell::widgets::TimelinePanel;
using TimelineBarSpan = weldcell::widgets::TimelineBar::Span;

namespace {

/// Home, the arm tilted back (away from the workpiece), then joint 1 turned by `j1` [deg] and
/// joint 2 moved by `j2` [deg] more.
std::shared_ptr<const PlannedPath> swing(double j1, double j2) {
  const auto model = test::demoCellModel();
  kinematics::JointVector back = model->home;
  back[1] -= units::degToRad(35.0);
  kinematics::JointVector q = back;
  q[0] += units::degToRad(j1);
  q[1] += units::degToRad(j2);
  return std::make_shared<const PlannedPath>(widgets::pathThroughWaypoints(model, {model->home, back, q}, "home", "swing"));
}

}  // namespace

class TimelinePanelTest : public QObject {
  Q_OBJECT

 private slots:
  void scrubbingShowsTheTrajectoryStateAtThatTime() {
    CellDocument doc;
    doc.reset(test::demoCellModel(), test::demoProjectPath());
    TimelinePanel timeline(&doc);
    const auto path = swing(40.0, 0.0);
    QVERIFY2(path->passed(), path->verdict().c_str());
    timeline.setPath(path);
    const double T = path->trajectory().duration();
    QVERIFY(T > 0.2);
    QSignalSpy moved(&doc, &CellDocument::displayedJointsChanged);
    timeline.setTime(0.37 * T);
    QVERIFY(moved.count() >= 1);
    QVERIFY(doc.displayedJoints().isApprox(path->trajectory().positionAt(0.37 * T), 1e-12));
    QVERIFY(!doc.displayedJoints().isApprox(doc.model()->home, 1e-3));

    // with the mouse, on the bar
    timeline.resize(900, 60);
    timeline.show();
    QVERIFY(QTest::qWaitForWindowExposed(&timeline));
    auto* bar = timeline.bar();
    const int x = static_cast<int>(bar->xOf(0.8 * T));
    QTest::mouseClick(bar, Qt::LeftButton, {}, QPoint(x, bar->height() / 2));
    QVERIFY(std::abs(timeline.time() - 0.8 * T) < T / 100);
    QVERIFY(doc.displayedJoints().isApprox(path->trajectory().positionAt(timeline.time()), 1e-12));
    QVERIFY(bar->failing().empty());
  }

  void playsAtTheChosenSpeedAndLoops() {
    CellDocument doc;
    doc.reset(test::demoCellModel(), test::demoProjectPath());
    TimelinePanel timeline(&doc);
    const auto path = swing(40.0, 0.0);
    timeline.setPath(path);
    const double T = path->trajectory().duration();
    timeline.setSpeed(2.0);
    QCOMPARE(timeline.speed(), 2.0);
    timeline.play();
    QVERIFY(timeline.isPlaying());
    timeline.advance(0.1);
    QVERIFY(std::abs(timeline.time() - 0.2) < 1e-12);
    timeline.setSpeed(0.25);
    timeline.advance(0.4);
    QVERIFY(std::abs(timeline.time() - 0.3) < 1e-12);
    QVERIFY(doc.displayedJoints().isApprox(path->trajectory().positionAt(0.3), 1e-12));
    timeline.advance(10.0 * T);  // past the end without loop: stops there
    QCOMPARE(timeline.time(), T);
    QVERIFY(!timeline.isPlaying());
    QVERIFY(doc.displayedJoints().isApprox(path->trajectory().points.back().q, 1e-12));
    timeline.setLoop(true);
    timeline.setSpeed(1.0);
    timeline.setTime(0.9 * T);
    timeline.play();
    timeline.advance(0.2 * T);
    QVERIFY(timeline.isPlaying());
    QVERIFY(std::abs(timeline.time() - 0.1 * T) < 1e-9);
    timeline.pause();
  }

  void aFailingTrajectoryIsRedWhereItFails() {
    CellDocument doc;
    doc.reset(test::demoCellModel(), test::demoProjectPath());
    TimelinePanel timeline(&doc);
    // joint 2 driven past its upper limit (+155 deg)
    const auto model = test::demoCellModel();
    const double over = units::radToDeg(model->robot.limits(1).upper - (model->home[1] - units::degToRad(35.0))) + 10.0;
    const auto path = swing(0.0, over);
    QVERIFY(!path->passed());
    QVERIFY(!path->spans.empty());
    timeline.setPath(path);
    const auto& spans = timeline.bar()->failing();
    QCOMPARE(spans.size(), path->spans.size());
    const double T = path->trajectory().duration();
    const TimelineBarSpan* limit = nullptr;
    for (const auto& s : spans)
      if (s.text.startsWith("position_limit")) limit = &s;
    QVERIFY(limit != nullptr);
    QVERIFY(limit->t1 > 0.99 * T);  // it ends beyond the limit
    QVERIFY(limit->t0 > 0.0);       // and starts within it
    QVERIFY(limit->text.contains("joint"));
  }
};

WELDCELL_QTEST_MAIN(TimelinePanelTest)
#include "TimelinePanelTest.moc"
