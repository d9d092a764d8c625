// Level of detail of the cloud layer in the main window: while the camera moves under the
// user's hand (a left drag, a burst of wheel steps) a big cloud draws its every-k-th-point
// subsample; when it stops, every point again. Asserted on what the actor's mapper draws. The
// registration's single-colour cloud actor thins out the same way, and big meshes (the demo
// cell's K joint) are drawn decimated (MeshDetail.hpp).
#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkRenderer.h>

#include "PanelTestSupport.hpp"
#include "QtTestMain.hpp"
#include "widgets/clouds/CloudPanel.hpp"
#include "widgets/flow/FlowDocks.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/scene/CloudActor.hpp"
#include "widgets/scene/CloudDetail.hpp"
#include "widgets/scene/CloudLayer.hpp"
#include "widgets/scene/MeshDetail.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/viewport/Viewport.hpp"

using namespace weldcell;
using namespace weldcell::widgets;

namespace {

/// A grid of `n` points over the bench, 5 mm apart.
perception::PointCloud gridCloud(std::size_t n) {
  perception::PointCloud c;
  c.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    c.points.emplace_back(static_cast<float>(i % 400) * 0.005f - 1.0f, static_cast<float>(i / 400 % 400) * 0.005f - 1.0f,
                          0.8f + static_cast<float>(i / 160000) * 0.01f);
  return c;
}

void send(Viewport* v, QEvent::Type t, QPointF at, Qt::MouseButton button, Qt::MouseButtons held) {
  QMouseEvent e(t, at, v->mapToGlobal(at), button, held, Qt::NoModifier);
  QCoreApplication::sendEvent(v, &e);
}

}  // namespace

class CloudDetailTest : public QObject {
  Q_OBJECT

 private slots:
  void bigCloudThinsOutWhileTheCameraMoves() {
    MainWindow w;
    w.resize(1400, 900);
    QVERIFY(w.openProject(test::demoPath(), true));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    CloudLayer* layer = w.flowDocks()->cloudLayer();
    constexpr std::size_t kBig = 400'000, kSmall = 15'000;
    w.flowDocks()->clouds()->addCloud("big", gridCloud(kBig));
    w.flowDocks()->clouds()->addCloud("small", gridCloud(kSmall));
    QCOMPARE(layer->count(), 2);
    QCOMPARE(layer->drawnPointCount(0), kBig);
    Viewport* v = w.viewport();
    std::vector<std::size_t> drawn;  // the big cloud's points in every frame rendered
    connect(v, &Viewport::frameRendered, this, [&] { drawn.push_back(layer->drawnPointCount(0)); });
    v->renderNow();
    QCOMPARE(drawn.back(), kBig);
    const std::size_t jointTriangles = w.scene()->drawnTriangleCount("workpiece");
    QVERIFY(jointTriangles > kLowDetailTriangles);

    // a left drag in an empty corner orbits
    const QPointF at(20, 20);
    send(v, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    for (int k = 1; k <= 4; ++k) {
      send(v, QEvent::MouseMove, at + QPointF(10 * k, 2 * k), Qt::NoButton, Qt::LeftButton);
      v->renderNow();
    }
    QVERIFY(v->isCameraMoving());
    QVERIFY(!v->renderer()->GetUseFXAA());  // the moving frames skip the full-screen pass
    const std::size_t stride = (kBig + CloudLayer::kLowDetailPoints - 1) / CloudLayer::kLowDetailPoints;
    const std::size_t thin = (kBig + stride - 1) / stride;
    QVERIFY(thin <= CloudLayer::kLowDetailPoints);
    QCOMPARE(layer->drawnPointCount(0), thin);
    QCOMPARE(layer->drawnPointCount(1), kSmall);  // small clouds stay whole
    QVERIFY(w.scene()->drawnTriangleCount("workpiece") <= kLowDetailTriangles);
    // a frame drawn while moving holds the subsample (asked for again: a synchronous repaint
    // of the GL widget does not always reach paintGL under Xvfb)
    const std::size_t framesBefore = drawn.size();
    v->requestRender();
    QTRY_VERIFY(drawn.size() > framesBefore);
    QCOMPARE(drawn.back(), thin);
    send(v, QEvent::MouseButtonRelease, at + QPointF(40, 8), Qt::LeftButton, Qt::NoButton);
    QVERIFY(!v->isCameraMoving());
    QVERIFY(v->renderer()->GetUseFXAA());
    QCOMPARE(layer->drawnPointCount(0), kBig);
    QCOMPARE(w.scene()->drawnTriangleCount("workpiece"), jointTriangles);
    // the stop asks for a frame at full detail
    QTRY_COMPARE(drawn.back(), kBig);

    // wheel steps: thin until the camera has been still for the settle delay
    v->setSettleDelayMs(100);
    const QPointF centre(v->width() / 2.0, v->height() / 2.0);
    QWheelEvent wheel(centre, v->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                      false);
    QCoreApplication::sendEvent(v, &wheel);
    QVERIFY(v->isCameraMoving());
    QCOMPARE(layer->drawnPointCount(0), thin);
    QTRY_VERIFY(!v->isCameraMoving());
    QCOMPARE(layer->drawnPointCount(0), kBig);
    QTRY_COMPARE(drawn.back(), kBig);
  }

  void everyKthPointIsDeterministicAndWithinTheBudget() {
    const auto c = gridCloud(400'001);
    const auto thin = everyKthPoint(c, 100'000);
    QCOMPARE(thin.size(), std::size_t{80'001});  // k = 5
    QCOMPARE(thin.points[1], c.points[5]);
    QCOMPARE(everyKthPoint(c, 100'000).points.back(), thin.points.back());
    QCOMPARE(everyKthPoint(gridCloud(10), 100).size(), std::size_t{10});
  }

  void cloudActorThinsOutToo() {
    const std::size_t stride = (400'000 + CloudLayer::kLowDetailPoints - 1) / CloudLayer::kLowDetailPoints;
    const std::size_t thin = (400'000 + stride - 1) / stride;
    Viewport v;
    CloudActor actor(v.renderer(), Eigen::Vector3d(0.2, 0.5, 0.9));
    actor.setCloud(gridCloud(400'000));
    QCOMPARE(actor.drawnPointCount(), std::size_t{400'000});
    actor.setLowDetail(true);
    QCOMPARE(actor.drawnPointCount(), thin);
    actor.setCloud(gridCloud(15'000));  // a small cloud is drawn whole even in low detail
    QCOMPARE(actor.drawnPointCount(), std::size_t{15'000});
    actor.setCloud(gridCloud(400'000));
    QCOMPARE(actor.drawnPointCount(), thin);
    actor.setLowDetail(false);
    QCOMPARE(actor.drawnPointCount(), std::size_t{400'000});
  }
};

WELDCELL_QTEST_MAIN(CloudDetailTest)
#include "CloudDetailTest.moc"
