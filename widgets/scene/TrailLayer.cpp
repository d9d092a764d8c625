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

TrailLayer::TrailLayer(vtkRenderer* renderer)
    : renderer_(renderer),
      full_(vtkSmartPointer<vtkPolyData>::New()),
      travelled_(vtkSmartPointer<vtkPolyData>::New()),
      sphere_(vtkSmartPointer<vtkSphereSource>::New()) {
  fullActor_ = lineActor(full_, 2.0f);
  fullActor_->GetProperty()->SetOpacity(0.55);
  travelledActor_ = lineActor(travelled_, 4.0f);
  sphere_->SetRadius(0.012);
  sphere_->SetThetaResolution(20);
  sphere_->SetPhiResolution(14);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(sphere_->GetOutputPort());
  markerActor_ = vtkSmartPointer<vtkActor>::New();
  markerActor_->SetMapper(mapper);
  markerActor_->GetProperty()->SetColor(1.0, 0.85, 0.1);
  markerActor_->PickableOff();
  for (vtkActor* a : {fullActor_.Get(), travelledActor_.Get(), markerActor_.Get()}) {
    a->SetVisibility(false);
    renderer_->AddActor(a);
  }
}

TrailLayer::~TrailLayer() {
  for (vtkActor* a : {fullActor_.Get(), travelledActor_.Get(), markerActor_.Get()}) renderer_->RemoveActor(a);
}

void TrailLayer::setPath(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& t,
                         const std::vector<bool>& failing) {
  points_ = points;
  t_ = t;
  failing_ = failing;
  static const unsigned char pale[3] = {40, 200, 230};
  fill(full_, points_, points_.size(), failing, pale);
  fill(travelled_, points_, 0, failing, pale);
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
  fill(travelled_, done, done.size(), failing_, bright);
  sphere_->SetCenter(marker_.data());
}

void TrailLayer::setVisible(bool visible) {
  visible_ = visible;
  const bool has = !points_.empty();
  fullActor_->SetVisibility(visible && has);
  travelledActor_->SetVisibility(visible && has);
  markerActor_->SetVisibility(visible && has);
}

}  // namespace weldcell::widgets
