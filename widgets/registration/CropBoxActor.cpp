#include "widgets/registration/CropBoxActor.hpp"

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "widgets/scene/VtkConvert.hpp"

namespace weldcell::widgets {

CropBoxActor::CropBoxActor(vtkRenderer* renderer)
    : renderer_(renderer), edges_(vtkSmartPointer<vtkActor>::New()), fill_(vtkSmartPointer<vtkActor>::New()) {
  for (auto* a : {edges_.Get(), fill_.Get()}) {
    a->SetMapper(vtkSmartPointer<vtkPolyDataMapper>::New());
    a->PickableOff();
    a->SetVisibility(false);
    renderer_->AddActor(a);
  }
  edges_->GetProperty()->SetColor(0.95, 0.55, 0.05);
  edges_->GetProperty()->SetLineWidth(2.0f);
  edges_->GetProperty()->LightingOff();
  fill_->GetProperty()->SetColor(0.95, 0.65, 0.20);
  fill_->GetProperty()->SetOpacity(0.08);
}

CropBoxActor::~CropBoxActor() {
  renderer_->RemoveActor(edges_);
  renderer_->RemoveActor(fill_);
}

void CropBoxActor::setBox(const perception::CropBox& crop) {
  const Eigen::Vector3d c = crop.box.center();
  const Eigen::Vector3d s = crop.box.sizes();
  auto cube = vtkSmartPointer<vtkCubeSource>::New();
  cube->SetCenter(c.x(), c.y(), c.z());
  cube->SetXLength(s.x());
  cube->SetYLength(s.y());
  cube->SetZLength(s.z());
  cube->Update();
  // the twelve edges between the corners that differ in one coordinate
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int i = 0; i < 8; ++i)
    points->InsertNextPoint((i & 1) ? crop.box.max().x() : crop.box.min().x(), (i & 2) ? crop.box.max().y() : crop.box.min().y(),
                            (i & 4) ? crop.box.max().z() : crop.box.min().z());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) {
        const vtkIdType ids[2] = {i, i | bit};
        lines->InsertNextCell(2, ids);
      }
  auto outline = vtkSmartPointer<vtkPolyData>::New();
  outline->SetPoints(points);
  outline->SetLines(lines);
  static_cast<vtkPolyDataMapper*>(edges_->GetMapper())->SetInputData(outline);
  static_cast<vtkPolyDataMapper*>(fill_->GetMapper())->SetInputData(cube->GetOutput());
  for (auto* a : {edges_.Get(), fill_.Get()}) a->SetUserMatrix(toVtkMatrix(crop.T_world_work));
}

void CropBoxActor::setVisible(bool visible) {
  edges_->SetVisibility(visible);
  fill_->SetVisibility(visible);
}

bool CropBoxActor::isVisible() const { return edges_->GetVisibility() != 0; }

}  // namespace weldcell::widgets
