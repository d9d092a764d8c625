// Render test: the VTK view inside the Qt6 viewport (a native OpenGL window) draws a known scene (a red cube in
// front of the grid) and the image is not blank: the centre is red, the corners are background.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QImage>

#include "QtTestMain.hpp"

using weldcell::widgets::Viewport;

class ViewportRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void rendersKnownScene() {
    Viewport view;
    view.resize(400, 300);
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(0.5);
    cube->SetYLength(0.5);
    cube->SetZLength(0.5);
    cube->SetCenter(0, 0, 0.25);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(cube->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    view.renderer()->AddActor(actor);
    view.setGridVisible(false);
    view.setAxesVisible(false);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setStandardView(Viewport::StandardView::Front);
    view.renderer()->GetActiveCamera()->Zoom(0.6);
    const QImage image = view.grabFramebuffer();
    QVERIFY(!image.isNull());
    QVERIFY(view.framesRendered() > 0);
    QCOMPARE(image.width(), static_cast<int>(400 * view.devicePixelRatioF()));

    const QColor centre = image.pixelColor(image.width() / 2, image.height() / 2);
    QVERIFY2(centre.red() > 200 && centre.green() < 60 && centre.blue() < 60,
             qPrintable(QString("centre pixel is %1, expected red").arg(centre.name())));
    const QColor corner = image.pixelColor(2, 2);
    QVERIFY2(corner.red() < 230 || corner.green() > 100, qPrintable("corner is " + corner.name()));
    int distinct = 0;
    QRgb last = 0;
    for (int y = 0; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7)
        if (image.pixel(x, y) != last) {
          ++distinct;
          last = image.pixel(x, y);
        }
    QVERIFY2(distinct > 20, "image looks blank");
    const QString out = QDir::temp().filePath("weldcell-viewport-render.png");
    image.save(out);
    qInfo() << "rendered image saved to" << out;
  }

  void gridAndAxesDrawOnEmptyScene() {
    Viewport view;
    view.resize(320, 240);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage withGrid = view.grabFramebuffer();
    view.setGridVisible(false);
    view.setAxesVisible(false);
    const QImage without = view.grabFramebuffer();
    QVERIFY(withGrid != without);
  }
};

WELDCELL_QTEST_MAIN(ViewportRenderTest)
#include "ViewportRenderTest.moc"
