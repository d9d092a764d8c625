#include "widgets/registration/CropBoxHandle.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCubeSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>

#include "widgets/scene/VtkConvert.hpp"
#include "widgets/viewport/ViewRay.hpp"

namespace weldcell::widgets {
namespace {

const Eigen::Vector3d kAxisColours[3] = {{0.90, 0.15, 0.15}, {0.15, 0.75, 0.20}, {0.20, 0.35, 0.95}};
const Eigen::Vector3d kCentreColour(0.95, 0.55, 0.05);  // the box's own orange
const Eigen::Vector3d kHotColour(1.0, 0.9, 0.2);
constexpr std::size_t kCentre = 6;

bool isFace(CropBoxHandle::Part p) { return p != CropBoxHandle::Part::None && p != CropBoxHandle::Part::Centre; }
int faceIndex(CropBoxHandle::Part p) { return static_cast<int>(p) - 1; }  // MinX 0, MaxX 1, MinY 2, …
int axisOf(CropBoxHandle::Part p) { return faceIndex(p) / 2; }
bool isMax(CropBoxHandle::Part p) { return faceIndex(p) % 2 == 1; }

/// The centre of a part in the work frame.
Eigen::Vector3d partInWork(const Eigen::AlignedBox3d& box, CropBoxHandle::Part p) {
  Eigen::Vector3d c = box.center();
  if (isFace(p)) c[axisOf(p)] = isMax(p) ? box.max()[axisOf(p)] : box.min()[axisOf(p)];
  return c;
}

vtkSmartPointer<vtkActor> handleActor(vtkPolyDataAlgorithm* source, const Eigen::Vector3d& colour) {
  source->Update();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(source->GetOutput());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.x(), colour.y(), colour.z());
  actor->GetProperty()->SetAmbient(0.3);
  actor->SetVisibility(false);
  actor->PickableOn();
  actor->UseBoundsOff();  // a tool, not part of the scene: fitting the view ignores it
  return actor;
}

}  // namespace

CropBoxHandle::CropBoxHandle(Viewport* viewport, EditFn onEdit) : viewport_(viewport), onEdit_(std::move(onEdit)) {
  for (std::size_t i = 0; i < 6; ++i) {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    actors_[i] = handleActor(sphere, kAxisColours[i / 2]);
  }
  auto cube = vtkSmartPointer<vtkCubeSource>::New();
  cube->SetXLength(1.6);
  cube->SetYLength(1.6);
  cube->SetZLength(1.6);
  actors_[kCentre] = handleActor(cube, kCentreColour);
  for (auto& a : actors_) viewport_->renderer()->AddActor(a);
  viewport_->addInteraction(this);
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetClientData(this);
  observer->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<CropBoxHandle*>(self)->place(); });
  renderObserver_ = viewport_->renderer()->AddObserver(vtkCommand::StartEvent, observer);
}

CropBoxHandle::~CropBoxHandle() {
  viewport_->renderer()->RemoveObserver(renderObserver_);
  viewport_->removeInteraction(this);
  for (auto& a : actors_) viewport_->renderer()->RemoveActor(a);
}

void CropBoxHandle::setBox(const perception::CropBox& crop) {
  crop_ = crop;
  place();
}

void CropBoxHandle::setVisible(bool visible) {
  visible_ = visible;
  if (!visible) dragging_ = Part::None;
  for (auto& a : actors_) a->SetVisibility(visible);
  place();
}

bool CropBoxHandle::isVisible() const { return visible_; }

Eigen::Vector3d CropBoxHandle::partPosition(Part part) const { return crop_.T_world_work * partInWork(crop_.box, part); }

void CropBoxHandle::place() {
  if (!visible_) return;
  // a radius of 1/80 of the view's height at the box, but never more than a sixth of the box
  const double smallest = crop_.box.sizes().minCoeff();
  scale_ = std::clamp(halfViewHeightAt(viewport_->renderer(), partPosition(Part::Centre)) / 40.0, 1e-4,
                      std::max(1e-4, smallest / 6.0));
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    geometry::Pose T = crop_.T_world_work;
    T.translation() = partPosition(static_cast<Part>(i + 1));
    T.linear() *= scale_;  // a similarity: the work frame's rotation times a uniform scale
    actors_[i]->SetUserMatrix(toVtkMatrix(T));
  }
}

CropBoxHandle::Part CropBoxHandle::partAt(int x, int y) const {
  if (!visible_) return Part::None;
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.004);
  picker->PickFromListOn();
  for (auto& a : actors_) picker->AddPickList(a);
  if (picker->Pick(x, y, 0, viewport_->renderer()) == 0) return Part::None;
  for (std::size_t i = 0; i < actors_.size(); ++i)
    if (picker->GetActor() == actors_[i].Get()) return static_cast<Part>(i + 1);
  return Part::None;
}

std::array<int, 2> CropBoxHandle::grabPoint(Part part) const {
  const Eigen::Vector3d d = worldToDisplay(viewport_->renderer(), partPosition(part));
  return {static_cast<int>(std::lround(d.x())), static_cast<int>(std::lround(d.y()))};
}

Eigen::Vector3d CropBoxHandle::dragPoint(Part part, int x, int y) const {
  const ViewRay ray = viewRayAt(viewport_->renderer(), x, y);
  const Eigen::Vector3d o = start_.T_world_work * partInWork(start_.box, part);
  if (isFace(part)) {
    const Eigen::Vector3d axis = start_.T_world_work.linear().col(axisOf(part));
    return o + axis * lineParameterNearest(ray, o, axis, 0.0);
  }
  const double dn = ray.direction.dot(planeNormal_);
  if (std::abs(dn) < 1e-9) return startPoint_;
  return ray.origin + ray.direction * ((o - ray.origin).dot(planeNormal_) / dn);
}

bool CropBoxHandle::press(int x, int y) {
  const Part part = partAt(x, y);
  if (part == Part::None) return false;
  dragging_ = part;
  start_ = crop_;
  const double* dop = viewport_->renderer()->GetActiveCamera()->GetDirectionOfProjection();
  planeNormal_ = Eigen::Vector3d(dop[0], dop[1], dop[2]).normalized();
  startPoint_ = dragPoint(part, x, y);
  setHot(part);
  return true;
}

void CropBoxHandle::drag(int x, int y) {
  if (dragging_ == Part::None) return;
  // the motion in the work frame, where the box is axis-aligned
  const Eigen::Vector3d delta = start_.T_world_work.linear().transpose() * (dragPoint(dragging_, x, y) - startPoint_);
  Eigen::AlignedBox3d box = start_.box;
  if (dragging_ == Part::Centre) {
    box.translate(delta);
  } else {
    const int k = axisOf(dragging_);
    if (isMax(dragging_))
      box.max()[k] = std::max(start_.box.max()[k] + delta[k], box.min()[k] + kMinSize);
    else
      box.min()[k] = std::min(start_.box.min()[k] + delta[k], box.max()[k] - kMinSize);
  }
  if (onEdit_) onEdit_(box);
}

void CropBoxHandle::release(int x, int y) {
  drag(x, y);
  dragging_ = Part::None;
  setHot(Part::None);
}

void CropBoxHandle::hover(int x, int y) {
  if (dragging_ == Part::None) setHot(partAt(x, y));
}

void CropBoxHandle::setHot(Part part) {
  if (part == hot_) return;
  hot_ = part;
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    const bool hot = static_cast<std::size_t>(part) == i + 1;
    const Eigen::Vector3d c = hot ? kHotColour : i == kCentre ? kCentreColour : kAxisColours[i / 2];
    actors_[i]->GetProperty()->SetColor(c.x(), c.y(), c.z());
  }
  viewport_->requestRender();
}

}  // namespace weldcell::widgets
