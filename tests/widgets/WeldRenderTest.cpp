// Render tests of weld programming on the demo cell, against baselines in tests/data/baselines:
// the optimisation map of b0_crown_heel (cells, the chosen rotation, the curve's control points)
// and the weld paths on the seams in the 3D view, by feasibility and by AWS zone, with the torch
// drawn at a path point.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QDir>
#include <QImage>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/scene/WeldPathLayer.hpp"
#include "widgets/viewport/Viewport.hpp"
#include "widgets/weld/RotationMapWidget.hpp"
#include "widgets/weld/WeldJobs.hpp"

using namespace weldcell;
using namespace weldcell::widgets;

namespace {

std::shared_ptr<const WeldPreview> demoPreview() {
  static const auto preview = std::make_shared<const WeldPreview>(runWeldPreview(test::demoCellModel()));
  return preview;
}

}  // namespace

class WeldRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void optimisationMapMatchesTheBaseline() {
    const auto preview = demoPreview();
    const auto* w = preview->find("b0_crown_heel");
    QVERIFY(w != nullptr);
    RotationMapWidget map;
    map.resize(640, 340);
    map.setWeld(preview, w, {});
    map.show();
    QVERIFY(QTest::qWaitForWindowExposed(&map));
    const QImage image = map.grab().toImage();
    // reachable (green), colliding (red) and out-of-limits (purple) cells are all on this map
    QVERIFY(test::pixelsNear(image, QColor(0x4c, 0xaf, 0x50), 12) > 5000);
    QVERIFY(test::pixelsNear(image, QColor(0xe5, 0x39, 0x35), 12) > 500);
    QVERIFY(test::pixelsNear(image, QColor(0x8e, 0x24, 0xaa), 12) > 500);
    const QString why = test::matchesBaseline(image, "rotation-map");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void weldPathsOnTheSeamsMatchTheBaselines() {
    Viewport viewport;
    CellScene scene(viewport.renderer());
    WeldPathLayer paths(viewport.renderer());
    const auto model = test::demoCellModel();
    scene.show(model);
    viewport.resize(800, 600);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    const auto preview = demoPreview();
    paths.setPreview(preview);
    QCOMPARE(paths.lineCount(), static_cast<int>(preview->welds.size()));  // whole: one line each
    // the camera on the joint, from above the brace side
    const Eigen::Vector3d c = model->cell.workpiece.T_world_part.translation();
    vtkCamera* cam = viewport.renderer()->GetActiveCamera();
    cam->SetFocalPoint(c.x(), c.y(), c.z() + 0.15);
    cam->SetPosition(c.x() + 1.1, c.y() - 1.3, c.z() + 1.2);
    cam->SetViewUp(0, 0, 1);
    viewport.renderer()->ResetCameraClippingRange();
    viewport.requestRender();
    const QImage feasible = viewport.grabFramebuffer();
    QVERIFY2(test::pixelsNear(feasible, QColor(40, 170, 70), 30) > 150, "no welded (green) path in the view");
    QString why = test::matchesBaseline(feasible, "weld-paths-feasibility");
    QVERIFY2(why.isEmpty(), qPrintable(why));
    paths.setColouring(WeldPathLayer::Colouring::Zone);
    paths.setSelectedSection("b0_crown_heel");
    paths.setTorch("b0_crown_heel", 0, 60);
    QVERIFY(!paths.torchPoint().hasNaN());
    viewport.requestRender();
    const QImage zones = viewport.grabFramebuffer();
    zones.save(QDir::temp().filePath("weldcell-weld-paths-zones.png"));  // to look at when it fails
    QVERIFY2(test::pixelsNear(zones, QColor(255, 217, 25), 40) > 20, "no torch (yellow) in the view");
    why = test::matchesBaseline(zones, "weld-paths-zones");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }
};

WELDCELL_QTEST_MAIN(WeldRenderTest)
#include "WeldRenderTest.moc"
