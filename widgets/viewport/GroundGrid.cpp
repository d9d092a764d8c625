#include "widgets/viewport/GroundGrid.hpp"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>

namespace weldcell::widgets {
namespace {

vtkSmartPointer<vtkActor> makeLines(double half, double step, int every, bool major) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const int n = static_cast<int>(std::lround(half / step));
  for (int i = -n; i <= n; ++i) {
    const bool isMajor = (i % every) == 0;
    if (isMajor != major) continue;
    const double c = i * step;
    const vtkIdType a = points->InsertNextPoint(c, -half, 0);
    const vtkIdType b = points->InsertNextPoint(c, half, 0);
    const vtkIdType p = points->InsertNextPoint(-half, c, 0);
    const vtkIdType q = points->InsertNextPoint(half, c, 0);
    const vtkIdType l1[2] = {a, b};
    const vtkIdType l2[2] = {p, q};
    lines->InsertNextCell(2, l1);
    lines->InsertNextCell(2, l2);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // opaque, in the colours the lines had at 90 % / 50 % opacity over the lower background: a
  // translucent grid sends every frame through VTK's translucent pass (costly under llvmpipe)
  actor->GetProperty()->SetColor(major ? 0.34 : 0.58, major ? 0.36 : 0.61, major ? 0.40 : 0.66);
  actor->GetProperty()->SetLineWidth(major ? 1.5f : 1.0f);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  actor->UseBoundsOff();  // fit-to-view frames the cell, not the grid
  return actor;
}

}  // namespace

GroundGrid::GroundGrid(double halfExtent, double minorStep, int majorEvery)
    : minor_(makeLines(halfExtent, minorStep, majorEvery, false)),
      major_(makeLines(halfExtent, minorStep, majorEvery, true)),
      axes_(vtkSmartPointer<vtkAxesActor>::New()) {
  axes_->SetTotalLength(0.3, 0.3, 0.3);
  axes_->SetShaftTypeToCylinder();
  axes_->SetCylinderRadius(0.02);
  axes_->SetConeRadius(0.08);
  axes_->AxisLabelsOff();
  axes_->PickableOff();
  axes_->UseBoundsOff();
}

void GroundGrid::addTo(vtkRenderer* renderer) {
  renderer->AddActor(minor_);
  renderer->AddActor(major_);
  renderer->AddActor(axes_);
}

void GroundGrid::setGridVisible(bool visible) {
  minor_->SetVisibility(visible);
  major_->SetVisibility(visible);
}

void GroundGrid::setAxesVisible(bool visible) { axes_->SetVisibility(visible); }

}  // namespace weldcell::widgets
