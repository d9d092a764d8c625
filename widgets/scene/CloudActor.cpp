#include "widgets/scene/CloudActor.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstring>

#include "widgets/scene/CloudDetail.hpp"
#include "widgets/scene/VtkConvert.hpp"

namespace weldcell::widgets {

struct CloudActor::Vtk {
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkPolyDataMapper> full = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkPolyDataMapper> low;  ///< every k-th point; null for a small cloud
};

CloudActor::CloudActor(vtkRenderer* renderer, const Eigen::Vector3d& rgb, double pointSize)
    : renderer_(renderer), vtk_(std::make_unique<Vtk>()) {
  vtk_->full->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  vtk_->actor->SetMapper(vtk_->full);
  vtk_->actor->PickableOff();
  vtk_->actor->GetProperty()->SetPointSize(static_cast<float>(pointSize));
  vtk_->actor->GetProperty()->LightingOff();
  setColour(rgb);
  renderer_->AddActor(vtk_->actor);
}

CloudActor::~CloudActor() { renderer_->RemoveActor(vtk_->actor); }

namespace {

/// The cloud's points as one poly-vertex cell: connectivity 0..n-1, offsets {0, n}.
vtkSmartPointer<vtkPolyData> polyVertex(const perception::PointCloud& cloud) {
  const auto n = static_cast<vtkIdType>(cloud.size());
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(n);
  if (n > 0) std::memcpy(coords->GetPointer(0), cloud.points.data(), sizeof(float) * 3 * static_cast<std::size_t>(n));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(2);
  offsets->SetValue(0, 0);
  offsets->SetValue(1, n);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  if (n > 0) verts->SetData(offsets, connectivity);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  return poly;
}

}  // namespace

void CloudActor::setCloud(const perception::PointCloud& cloud) {
  vtk_->full->SetInputData(polyVertex(cloud));
  if (cloud.size() > kLowDetailPoints) {
    if (!vtk_->low) vtk_->low = vtkSmartPointer<vtkPolyDataMapper>::New();
    vtk_->low->SetInputData(polyVertex(everyKthPoint(cloud)));
  } else {
    vtk_->low = nullptr;
  }
  points_ = cloud.size();
  setLowDetail(lowDetail_);
}

void CloudActor::setLowDetail(bool low) {
  lowDetail_ = low;
  vtk_->actor->SetMapper(low && vtk_->low ? vtk_->low.Get() : vtk_->full.Get());
}

std::size_t CloudActor::drawnPointCount() const {
  auto* input = vtk_->actor->GetMapper()->GetInput();
  return input != nullptr ? static_cast<std::size_t>(input->GetNumberOfPoints()) : 0;
}

void CloudActor::setPose(const geometry::Pose& T_world_cloud) { vtk_->actor->SetUserMatrix(toVtkMatrix(T_world_cloud)); }

vtkActor* CloudActor::actor() const { return vtk_->actor; }

void CloudActor::setVisible(bool visible) { vtk_->actor->SetVisibility(visible); }

void CloudActor::setColour(const Eigen::Vector3d& rgb) { vtk_->actor->GetProperty()->SetColor(rgb.x(), rgb.y(), rgb.z()); }

}  // namespace weldcell::widgets
