#include "widgets/scene/TrailLayer.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace weldcell::widgets {
namespace {

vtkSmartPointer<vtkActor> lineActor(vtkPolyData* poly, float width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetScalarModeToUsePointData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

/// Polyline through points[0..n) with per-point colours.
void fill(vtkPolyData* poly, const std::vector<Eigen::Vector3d>& pts, std::size_t n, const std::vector<bool>& failing,
          const unsigned char ok[3]) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  n = std::min(n, pts.size());
  if (n >= 2) {
    cells->InsertNextCell(static_cast<int>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const vtkIdType id = points->InsertNextPoint(pts[i].data());
      cells->InsertCellPoint(id);
      static const unsigned char red[3] = {225, 30, 30};
      colours->InsertNextTypedTuple(i < failing.size() && failing[i] ? red : ok);
    }
  }
  poly->SetPoints(points);
  poly->SetLines(cells);
  poly->GetPointData()->SetScalars(colours);
  poly->Modified();
}

}  // namespace

struct TrailLayer::Vtk {
  vtkSmartPointer<vtkPolyData> full = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkPolyData> travelled = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> fullActor;
  vtkSmartPointer<vtkActor> travelledActor;
  vtkSmartPointer<vtkSphereSource> sphere = vtkSmartPointer<vtkSphereSource>::New();
  vtkSmartPointer<vtkActor> markerActor;
};

TrailLayer::TrailLayer(vtkRenderer* renderer) : renderer_(renderer), vtk_(std::make_unique<Vtk>()) {
  vtk_->fullActor = lineActor(vtk_->full, 2.0f);
  vtk_->fullActor->GetProperty()->SetOpacity(0.55);
  vtk_->travelledActor = lineActor(vtk_->travelled, 4.0f);
  vtk_->sphere->SetRadius(0.012);
  vtk_->sphere->SetThetaResolution(20);
  vtk_->sphere->SetPhiResolution(14);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(vtk_->sphere->GetOutputPort());
  vtk_->markerActor = vtkSmartPointer<vtkActor>::New();
  vtk_->markerActor->SetMapper(mapper);
  vtk_->markerActor->GetProperty()->SetColor(1.0, 0.85, 0.1);
  vtk_->markerActor->PickableOff();
  for (vtkActor* a : {vtk_->fullActor.Get(), vtk_->travelledActor.Get(), vtk_->markerActor.Get()}) {
    a->SetVisibility(false);
    renderer_->AddActor(a);
  }
}

TrailLayer::~TrailLayer() {
  for (vtkActor* a : {vtk_->fullActor.Get(), vtk_->travelledActor.Get(), vtk_->markerActor.Get()}) renderer_->RemoveActor(a);
}

void TrailLayer::setPath(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& t,
                         const std::vector<bool>& failing) {
  points_ = points;
  t_ = t;
  failing_ = failing;
  static const unsigned char pale[3] = {40, 200, 230};
  fill(vtk_->full, points_, points_.size(), failing, pale);
  fill(vtk_->travelled, points_, 0, failing, pale);
  if (!points_.empty()) marker_ = points_.front();
  setVisible(visible_);
  setTime(0.0);
}

void TrailLayer::setTime(double t) {
  if (points_.empty() || t_.size() != points_.size()) return;
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const auto k = static_cast<std::size_t>(std::distance(t_.begin(), it));
  if (k == 0) {
    marker_ = points_.front();
  } else if (k >= points_.size()) {
    marker_ = points_.back();
  } else {
    const double a = (t - t_[k - 1]) / std::max(1e-12, t_[k] - t_[k - 1]);
    marker_ = points_[k - 1] + a * (points_[k] - points_[k - 1]);
  }
  std::vector<Eigen::Vector3d> done(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(std::min(k, points_.size())));
  done.push_back(marker_);
  static const unsigned char bright[3] = {20, 120, 255};
  fill(vtk_->travelled, done, done.size(), failing_, bright);
  vtk_->sphere->SetCenter(marker_.data());
}

void TrailLayer::setVisible(bool visible) {
  visible_ = visible;
  const bool has = !points_.empty();
  vtk_->fullActor->SetVisibility(visible && has);
  vtk_->travelledActor->SetVisibility(visible && has);
  vtk_->markerActor->SetVisibility(visible && has);
}

}  // namespace weldcell::widgets
