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
          const std::vector<bool>& arcOn, const unsigned char ok[3], const unsigned char arc[3]) {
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
      const bool welding = i < arcOn.size() && arcOn[i];
      colours->InsertNextTypedTuple(i < failing.size() && failing[i] ? red : welding ? arc : ok);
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
  vtkSmartPointer<vtkSphereSource> glow = vtkSmartPointer<vtkSphereSource>::New();
  vtkSmartPointer<vtkActor> glowActor;
};

namespace {
const unsigned char kPale[3] = {40, 200, 230};
const unsigned char kBright[3] = {20, 120, 255};
const unsigned char kArcPale[3] = {255, 165, 60};
const unsigned char kArcBright[3] = {255, 110, 0};
}  // namespace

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
  vtk_->glow->SetRadius(0.02);
  vtk_->glow->SetThetaResolution(20);
  vtk_->glow->SetPhiResolution(14);
  auto glowMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  glowMapper->SetInputConnection(vtk_->glow->GetOutputPort());
  vtk_->glowActor = vtkSmartPointer<vtkActor>::New();
  vtk_->glowActor->SetMapper(glowMapper);
  vtk_->glowActor->GetProperty()->SetColor(0.75, 0.9, 1.0);
  vtk_->glowActor->GetProperty()->SetOpacity(0.45);
  vtk_->glowActor->GetProperty()->LightingOff();
  vtk_->glowActor->PickableOff();
  for (vtkActor* a : {vtk_->fullActor.Get(), vtk_->travelledActor.Get(), vtk_->markerActor.Get(), vtk_->glowActor.Get()}) {
    a->SetVisibility(false);
    renderer_->AddActor(a);
  }
}

TrailLayer::~TrailLayer() {
  for (vtkActor* a : {vtk_->fullActor.Get(), vtk_->travelledActor.Get(), vtk_->markerActor.Get(), vtk_->glowActor.Get()})
    renderer_->RemoveActor(a);
}

void TrailLayer::setPath(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& t,
                         const std::vector<bool>& failing, const std::vector<bool>& arcOn) {
  points_ = points;
  t_ = t;
  failing_ = failing;
  arcOn_ = arcOn;
  arc_ = false;
  fill(vtk_->full, points_, points_.size(), failing_, arcOn_, kPale, kArcPale);
  fill(vtk_->travelled, points_, 0, failing_, arcOn_, kPale, kArcPale);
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
  fill(vtk_->travelled, done, done.size(), failing_, arcOn_, kBright, kArcBright);
  vtk_->sphere->SetCenter(marker_.data());
  // the arc is on between two welded samples
  arc_ = k > 0 && k < arcOn_.size() && arcOn_[k - 1] && arcOn_[k];
  vtk_->glow->SetCenter(marker_.data());
  vtk_->markerActor->GetProperty()->SetColor(arc_ ? 0.85 : 1.0, arc_ ? 0.95 : 0.85, arc_ ? 1.0 : 0.1);
  vtk_->glowActor->SetVisibility(visible_ && arc_);
}

void TrailLayer::setVisible(bool visible) {
  visible_ = visible;
  const bool has = !points_.empty();
  vtk_->fullActor->SetVisibility(visible && has);
  vtk_->travelledActor->SetVisibility(visible && has);
  vtk_->markerActor->SetVisibility(visible && has);
  vtk_->glowActor->SetVisibility(visible && has && arc_);
}

}  // namespace weldcell::widgets
