// Render test: the main window opens the bundled demo cell, every object group of the cell is
// in the scene, and the rendered view shows it (the fixtures' colour appears
// in the image, and hiding the workpiece and fixtures changes it).
#include <QDir>
#include <QImage>
#include <QTreeWidget>
#include <fstream>

#include "QtTestMain.hpp"
#include "TestData.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/shell/SceneTreeDock.hpp"
#include "widgets/viewport/Viewport.hpp"

using weldcell::widgets::MainWindow;

namespace {

const QString kDemo = QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell";

int countNear(const QImage& image, const QColor& c, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) < tolerance && std::abs(p.green() - c.green()) < tolerance &&
          std::abs(p.blue() - c.blue()) < tolerance)
        ++n;
    }
  return n;
}

}  // namespace

class CellSceneRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void opensDemoCellWithEveryGroup() {
    MainWindow w;
    QVERIFY2(w.openProject(kDemo, true), qPrintable(kDemo));
    auto* scene = w.scene();
    for (const char* g : {"robot", "workbench", "workpiece", "fixtures", "sensors", "goals", "seams"})
      QVERIFY2(scene->propCount(g) > 0, g);
    QCOMPARE(scene->propCount("sensors"), static_cast<std::size_t>(4));  // two sensors: frustum + body each
    QVERIFY(w.sceneDock()->tree()->topLevelItemCount() >= 7);
    QVERIFY(w.windowTitle().contains("tky-demo.wcell"));
  }

  void rendersTheCellAndHidingChangesIt() {
    MainWindow w;
    w.resize(1200, 800);
    QVERIFY(w.openProject(kDemo, true));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QImage shown = w.viewport()->grabFramebuffer();
    QVERIFY(!shown.isNull());
    shown.save(QDir::temp().filePath("weldcell-cell-render.png"));
    // the orange fixtures (and the bronze torch) are distinctive colours
    const int orange = countNear(shown, QColor(217, 115, 31), 60);
    QVERIFY2(orange > 20, qPrintable(QString("orange pixels: %1").arg(orange)));
    w.scene()->setGroupVisible("workpiece", false);
    w.scene()->setGroupVisible("fixtures", false);
    const QImage hidden = w.viewport()->grabFramebuffer();
    QCOMPARE(hidden.size(), shown.size());
    int changed = 0;
    for (int y = 0; y < shown.height(); ++y)
      for (int x = 0; x < shown.width(); ++x) changed += shown.pixel(x, y) != hidden.pixel(x, y) ? 1 : 0;
    QVERIFY2(changed > shown.width() * shown.height() / 100, qPrintable(QString("changed pixels: %1").arg(changed)));
    QVERIFY(countNear(hidden, QColor(217, 115, 31), 60) < orange);
  }

  void corruptProjectLeavesTheOpenCellAlone() {
    weldcell::test::TempDir dir;
    const auto bad = dir / "broken.wcell";
    { std::ofstream(bad) << "{ \"format\": \"weldcell-project\", "; }
    MainWindow w;
    QVERIFY(w.openProject(kDemo, true));
    QVERIFY(!w.openProject(QString::fromStdString(bad.string()), true));
    QVERIFY(w.projectPath().endsWith("tky-demo.wcell"));
    QVERIFY(w.scene()->propCount("workpiece") > 0);
  }
};

WELDCELL_QTEST_MAIN(CellSceneRenderTest)
#include "CellSceneRenderTest.moc"
