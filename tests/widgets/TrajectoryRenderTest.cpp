// Render test: the demo cell with a trajectory mid-play — the timeline moves the robot (through
// the document's displayed joints) and the TCP trail is drawn up to the marker — compared with
// tests/data/baselines/trajectory-midplay.png; and a 1M-point cloud in the view, with the frame
// rate of an orbit logged (not asserted: speed is measured, never a pass condition).
#include <QImage>
#include <algorithm>
#include <limits>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/planning/PlanJob.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/scene/CloudLayer.hpp"
#include "widgets/scene/RobotActors.hpp"
#include "widgets/scene/TrailLayer.hpp"
#include "widgets/timeline/TimelinePanel.hpp"
#include "widgets/viewport/FpsBenchmark.hpp"
#include "widgets/viewport/Viewport.hpp"

using namespace weldcell;
using namespace weldcell::widgets;

namespace {

/// A view of the cell alone (no docks), so the baseline does not depend on the window layout.
struct View {
  Viewport viewport;
  CellScene scene{viewport.renderer()};
  TrailLayer trail{viewport.renderer()};
  CellDocument doc;
  TimelinePanel timeline{&doc};

  View() {
    doc.reset(test::demoCellModel(), test::demoProjectPath());
    scene.show(doc.model());
    QObject::connect(&doc, &CellDocument::displayedJointsChanged, &viewport, [this] {
      scene.robot()->setConfiguration(doc.displayedJoints());
      viewport.requestRender();
    });
    QObject::connect(&timeline, &TimelinePanel::timeChanged, &viewport, [this](double t) {
      trail.setTime(t);
      viewport.requestRender();
    });
    viewport.resize(800, 600);
    viewport.show();
  }
  void showPath(const std::shared_ptr<const PlannedPath>& p) {
    std::vector<double> t;
    std::vector<bool> failing;
    for (const auto& pt : p->trajectory().points) {
      t.push_back(pt.t);
      failing.push_back(false);
    }
    trail.setPath(p->tcpWorld, t, failing);
    timeline.setPath(p);
  }
};

}  // namespace

class TrajectoryRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void trajectoryMidPlayMatchesTheBaseline() {
    View v;
    QVERIFY(QTest::qWaitForWindowExposed(&v.viewport));
    const auto model = v.doc.model();
    QVERIFY(!model->cell.goals.empty());
    // a known motion (no planner: the image must not depend on a random tree): home, a point
    // above the first goal, the goal
    kinematics::JointVector q1 = model->home, q2 = model->home;
    q1[0] += units::degToRad(-35.0);
    q1[1] += units::degToRad(15.0);
    q2[0] += units::degToRad(-60.0);
    q2[1] += units::degToRad(25.0);
    q2[2] += units::degToRad(-15.0);
    const auto path = std::make_shared<const PlannedPath>(pathThroughWaypoints(model, {model->home, q1, q2}, "home", "preview"));
    QVERIFY(path->hasTrajectory());
    v.showPath(path);
    v.viewport.setStandardView(Viewport::StandardView::Iso);
    v.timeline.setTime(0.0);
    const QImage start = v.viewport.grabFramebuffer();
    v.timeline.setTime(0.5 * path->trajectory().duration());
    const QImage mid = v.viewport.grabFramebuffer();
    QVERIFY(!mid.isNull());
    // the robot moved and the travelled trail (blue) is drawn
    QVERIFY(test::compareImages(start, mid).fractionDiffering > 0.002);
    QVERIFY2(test::pixelsNear(mid, QColor(20, 120, 255), 40) > 30, "no travelled TCP trail in the image");
    const QString why = test::matchesBaseline(mid, "trajectory-midplay");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void millionPointCloudRendersAndLogsItsFrameRate() {
    View v;
    QVERIFY(QTest::qWaitForWindowExposed(&v.viewport));
    auto cloud = sensorCloudOfSize(*v.doc.model(), 1'000'000);
    QVERIFY2(cloud.ok(), cloud.ok() ? "" : cloud.error().message.c_str());
    QCOMPARE(cloud->size(), std::size_t{1'000'000});
    CloudLayer layer(v.viewport.renderer());
    const QImage without = v.viewport.grabFramebuffer();
    layer.add("sensors", *cloud);
    QCOMPARE(layer.totalPoints(), std::size_t{1'000'000});
    layer.setPointSize(2.0);
    const QImage bySource = v.viewport.grabFramebuffer();
    QVERIFY(test::compareImages(without, bySource).fractionDiffering > 0.01);
    layer.setColourMode(CloudLayer::ColourMode::ByHeight);
    QVERIFY(layer.heightRange().y() > layer.heightRange().x());
    const QImage byHeight = v.viewport.grabFramebuffer();
    QVERIFY(test::compareImages(bySource, byHeight).fractionDiffering > 0.01);
    // as in the main window (FlowDocks): the layer thins out while the camera moves
    QObject::connect(&v.viewport, &Viewport::cameraMovingChanged, &v.viewport, [&layer](bool moving) { layer.setLowDetail(moving); });
    int movingFrames = 0;
    std::size_t drawnMoving = 0;  // the most points drawn in a frame while the camera moved
    const auto conn = QObject::connect(&v.viewport, &Viewport::frameRendered, &v.viewport, [&] {
      if (!v.viewport.isCameraMoving()) return;
      ++movingFrames;
      drawnMoving = std::max(drawnMoving, layer.drawnPointCount(0));
    });
    // a user's orbit: a left drag through the view's mouse handling (level of detail on)
    const auto lod = measureOrbitFps(v.viewport, 60, 2.0, OrbitInput::MouseDrag);
    QObject::disconnect(conn);
    QCOMPARE(lod.frames, 60);
    QCOMPARE(movingFrames, 60);
    QVERIFY2(drawnMoving > 0 && drawnMoving <= CloudLayer::kLowDetailPoints, "the orbit drew the subsample");
    QVERIFY(!v.viewport.isCameraMoving());
    QCOMPARE(layer.drawnPointCount(0), std::size_t{1'000'000});
    // every point in every frame: the camera turned directly
    const auto full = measureOrbitFps(v.viewport, 60, 2.0, OrbitInput::CameraTurn);
    QCOMPARE(full.frames, 60);
    qInfo("orbit, demo cell + 1M points, 800x600: %.1f frames/s (%.1f ms in paintGL) while dragging (%zu points drawn), "
          "%.1f frames/s (%.1f ms) at full detail",
          lod.fps, lod.meanPaintMs, drawnMoving, full.fps, full.meanPaintMs);
  }
};

WELDCELL_QTEST_MAIN(TrajectoryRenderTest)
#include "TrajectoryRenderTest.moc"
