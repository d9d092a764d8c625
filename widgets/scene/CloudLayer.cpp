#include "widgets/scene/CloudLayer.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <limits>

#include "widgets/scene/CloudDetail.hpp"

namespace weldcell::widgets {
namespace {

const Eigen::Vector3d kSourceColours[] = {{0.10, 0.75, 0.95}, {0.95, 0.35, 0.75}, {0.55, 0.90, 0.25},
                                          {1.00, 0.70, 0.10}, {0.60, 0.50, 1.00}, {0.95, 0.95, 0.95}};

vtkSmartPointer<vtkPolyData> toPoints(const perception::PointCloud& c, float& zmin, float& zmax) {
  const auto n = static_cast<vtkIdType>(c.points.size());
  auto xyz = vtkSmartPointer<vtkFloatArray>::New();
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  auto height = vtkSmartPointer<vtkFloatArray>::New();
  height->SetName("height");
  height->SetNumberOfTuples(n);
  float* dst = xyz->GetPointer(0);
  float* h = height->GetPointer(0);
  zmin = std::numeric_limits<float>::max();
  zmax = std::numeric_limits<float>::lowest();
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& p = c.points[static_cast<std::size_t>(i)];
    dst[3 * i] = p.x();
    dst[3 * i + 1] = p.y();
    dst[3 * i + 2] = p.z();
    h[i] = p.z();
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(n + 1);
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  conn->SetNumberOfTuples(n);
  vtkIdType* o = offsets->GetPointer(0);
  vtkIdType* k = conn->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    o[i] = i;
    k[i] = i;
  }
  o[n] = n;
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, conn);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(height);
  return poly;
}

vtkSmartPointer<vtkPolyDataMapper> pointMapper(vtkPolyData* poly, vtkLookupTable* lut) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetLookupTable(lut);
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarModeToUsePointData();
  mapper->StaticOn();  // the data never changes: no pipeline checks per frame
  return mapper;
}

}  // namespace

struct CloudLayer::Entry {
  std::string name;
  std::size_t points = 0;
  vtkSmartPointer<vtkPolyData> poly;
  vtkSmartPointer<vtkPolyDataMapper> full;
  vtkSmartPointer<vtkPolyDataMapper> low;  ///< every k-th point; null for small clouds
  vtkSmartPointer<vtkActor> actor;
  Eigen::Vector3d colour;
  float zmin = 0, zmax = 0;
};

struct CloudLayer::Vtk {
  vtkSmartPointer<vtkLookupTable> lut = vtkSmartPointer<vtkLookupTable>::New();
};

CloudLayer::CloudLayer(vtkRenderer* renderer) : renderer_(renderer), vtk_(std::make_unique<Vtk>()) {
  vtk_->lut->SetHueRange(0.667, 0.0);
  vtk_->lut->SetSaturationRange(0.9, 0.9);
  vtk_->lut->SetValueRange(0.95, 0.95);
  vtk_->lut->SetNumberOfTableValues(256);
  vtk_->lut->Build();
}

CloudLayer::~CloudLayer() { clear(); }

int CloudLayer::add(const std::string& name, const perception::PointCloud& cloud) {
  Entry e;
  e.name = name;
  e.points = cloud.size();
  e.poly = toPoints(cloud, e.zmin, e.zmax);
  e.colour = kSourceColours[static_cast<std::size_t>(added_++) % (sizeof(kSourceColours) / sizeof(kSourceColours[0]))];
  e.full = pointMapper(e.poly, vtk_->lut);
  if (e.points > kLowDetailPoints) {
    float zmin = 0, zmax = 0;
    e.low = pointMapper(toPoints(everyKthPoint(cloud, kLowDetailPoints), zmin, zmax), vtk_->lut);
  }
  e.actor = vtkSmartPointer<vtkActor>::New();
  e.actor->SetMapper(lowDetail_ && e.low ? e.low : e.full);
  e.actor->GetProperty()->LightingOff();
  e.actor->PickableOff();
  renderer_->AddActor(e.actor);
  clouds_.push_back(std::move(e));
  updateRange();
  return count() - 1;
}

void CloudLayer::remove(int index) {
  if (index < 0 || index >= count()) return;
  renderer_->RemoveActor(clouds_[static_cast<std::size_t>(index)].actor);
  clouds_.erase(clouds_.begin() + index);
  updateRange();
}

void CloudLayer::clear() {
  for (auto& e : clouds_) renderer_->RemoveActor(e.actor);
  clouds_.clear();
}

void CloudLayer::setVisible(int index, bool visible) {
  if (index >= 0 && index < count()) clouds_[static_cast<std::size_t>(index)].actor->SetVisibility(visible);
}

bool CloudLayer::isVisible(int index) const {
  return index >= 0 && index < count() && clouds_[static_cast<std::size_t>(index)].actor->GetVisibility() != 0;
}

void CloudLayer::setColourMode(ColourMode mode) {
  mode_ = mode;
  for (auto& e : clouds_) apply(e);
}

void CloudLayer::setPointSize(double pixels) {
  pointSize_ = std::clamp(pixels, 1.0, 20.0);
  for (auto& e : clouds_) apply(e);
}

int CloudLayer::count() const { return static_cast<int>(clouds_.size()); }

const std::string& CloudLayer::name(int index) const { return clouds_.at(static_cast<std::size_t>(index)).name; }
std::size_t CloudLayer::pointCount(int index) const { return clouds_.at(static_cast<std::size_t>(index)).points; }

std::size_t CloudLayer::totalPoints() const {
  std::size_t n = 0;
  for (const auto& e : clouds_) n += e.points;
  return n;
}

Eigen::Vector3d CloudLayer::sourceColour(int index) const { return clouds_.at(static_cast<std::size_t>(index)).colour; }

void CloudLayer::setLowDetail(bool low) {
  lowDetail_ = low;
  for (auto& e : clouds_) e.actor->SetMapper(low && e.low ? e.low : e.full);
}

std::size_t CloudLayer::drawnPointCount(int index) const {
  auto* input = clouds_.at(static_cast<std::size_t>(index)).actor->GetMapper()->GetInput();
  return input != nullptr ? static_cast<std::size_t>(input->GetNumberOfPoints()) : 0;
}

void CloudLayer::apply(Entry& e) const {
  for (vtkPolyDataMapper* mapper : {e.full.Get(), e.low.Get()}) {
    if (mapper == nullptr) continue;
    mapper->SetScalarVisibility(mode_ == ColourMode::ByHeight);
    mapper->SetScalarRange(range_.x(), range_.y());
  }
  e.actor->GetProperty()->SetColor(e.colour.x(), e.colour.y(), e.colour.z());
  e.actor->GetProperty()->SetPointSize(static_cast<float>(pointSize_));
}

void CloudLayer::updateRange() {
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  for (const auto& e : clouds_)
    if (e.points > 0) {
      lo = std::min(lo, static_cast<double>(e.zmin));
      hi = std::max(hi, static_cast<double>(e.zmax));
    }
  range_ = lo <= hi ? Eigen::Vector2d(lo, std::max(hi, lo + 1e-6)) : Eigen::Vector2d(0.0, 1.0);
  for (auto& e : clouds_) apply(e);
}

}  // namespace weldcell::widgets
