// Level of detail of big meshes: the decimated copy drawn while the camera moves keeps the
// shape (bounds) with at most kLowDetailTriangles triangles, is made once per mesh, and
// MeshDetailSwitch swaps only the actors of big meshes.
#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkSphereSource.h>

#include "QtTestMain.hpp"
#include "widgets/scene/MeshDetail.hpp"

using namespace weldcell::widgets;

namespace {

vtkSmartPointer<vtkPolyData> sphere(int resolution) {
  auto s = vtkSmartPointer<vtkSphereSource>::New();
  s->SetRadius(0.5);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->Update();
  return s->GetOutput();
}

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* poly) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkIdType drawnTriangles(vtkActor* a) {
  return vtkPolyData::SafeDownCast(a->GetMapper()->GetInput())->GetNumberOfPolys();
}

}  // namespace

class MeshDetailTest : public QObject {
  Q_OBJECT

 private slots:
  void bigMeshDecimatesKeepingItsShape() {
    auto full = sphere(220);  // 220 x 218 x 2 = 95,920 triangles
    QVERIFY(full->GetNumberOfPolys() > 90'000);
    auto low = lowDetailMesh(full);
    QVERIFY(low);
    QVERIFY(low->GetNumberOfPolys() <= static_cast<vtkIdType>(kLowDetailTriangles));
    QVERIFY(low->GetNumberOfPolys() >= static_cast<vtkIdType>(kLowDetailTriangles / 4));
    double a[6], b[6];
    full->GetBounds(a);
    low->GetBounds(b);
    for (int i = 0; i < 6; ++i)
      QVERIFY2(std::abs(a[i] - b[i]) < 0.01, qPrintable(QString("bound %1: %2 vs %3").arg(i).arg(a[i]).arg(b[i])));
    QVERIFY(low->GetPointData()->GetNormals() != nullptr);  // shaded smooth like the full mesh
    QCOMPARE(lowDetailMesh(full).Get(), low.Get());         // made once
    full->Modified();                                       // an edited mesh gets a new copy
    QVERIFY(lowDetailMesh(full).Get() != low.Get());
  }

  void smallMeshHasNoCopy() {
    QVERIFY(!lowDetailMesh(sphere(40)));
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->Update();
    QVERIFY(!lowDetailMesh(cube->GetOutput()));
    QVERIFY(!lowDetailMesh(nullptr));
  }

  void switchSwapsOnlyBigMeshes() {
    auto big = actorOf(sphere(220));
    auto small = actorOf(sphere(30));
    const vtkIdType bigFull = drawnTriangles(big), smallFull = drawnTriangles(small);
    MeshDetailSwitch sw;
    QVERIFY(sw.track(big));
    QVERIFY(!sw.track(small));
    QCOMPARE(sw.trackedCount(), std::size_t{1});
    sw.setLowDetail(true);
    QVERIFY(drawnTriangles(big) <= static_cast<vtkIdType>(kLowDetailTriangles));
    QCOMPARE(drawnTriangles(small), smallFull);
    auto later = actorOf(sphere(221));  // taken in while low: drawn low at once
    QVERIFY(sw.track(later));
    QVERIFY(drawnTriangles(later) <= static_cast<vtkIdType>(kLowDetailTriangles));
    sw.setLowDetail(false);
    QCOMPARE(drawnTriangles(big), bigFull);
    sw.setLowDetail(true);
    sw.clear();  // untracked actors go back to their full meshes
    QCOMPARE(drawnTriangles(big), bigFull);
    QCOMPARE(sw.trackedCount(), std::size_t{0});
  }
};

WELDCELL_QTEST_MAIN(MeshDetailTest)
#include "MeshDetailTest.moc"
