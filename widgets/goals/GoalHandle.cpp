#include "widgets/goals/GoalHandle.hpp"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCallbackCommand.h>
#include <vtkCellPicker.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>

#include <QObject>
#include <cmath>

#include "project/CellEdits.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/scene/VtkConvert.hpp"
#include "widgets/viewport/ViewRay.hpp"

namespace weldcell::widgets {
namespace {

constexpr double kArrowLength = 0.14;  // [m]
constexpr double kRingRadius = 0.10;   // [m]

const Eigen::Vector3d kColours[3] = {{0.90, 0.15, 0.15}, {0.15, 0.75, 0.20}, {0.20, 0.35, 0.95}};

/// An arrow along +x of the handle frame turned onto axis k.
vtkSmartPointer<vtkPolyData> arrow(int k) {
  auto source = vtkSmartPointer<vtkArrowSource>::New();
  source->SetShaftRadius(0.025);
  source->SetTipRadius(0.07);
  source->SetTipLength(0.25);
  source->SetShaftResolution(16);
  source->SetTipResolution(24);
  auto t = vtkSmartPointer<vtkTransform>::New();
  if (k == 1) t->RotateZ(90);
  if (k == 2) t->RotateY(-90);
  t->Scale(kArrowLength, kArrowLength, kArrowLength);
  auto f = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  f->SetInputConnection(source->GetOutputPort());
  f->SetTransform(t);
  f->Update();
  return f->GetOutput();
}

/// A ring around axis k: a tube along a circle in the x-y plane, turned onto the axis.
vtkSmartPointer<vtkPolyData> ring(int k) {
  auto circle = vtkSmartPointer<vtkRegularPolygonSource>::New();
  circle->SetNumberOfSides(96);
  circle->SetRadius(kRingRadius);
  circle->GeneratePolygonOff();
  circle->GeneratePolylineOn();
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputConnection(circle->GetOutputPort());
  tube->SetRadius(0.0035);
  tube->SetNumberOfSides(8);
  auto t = vtkSmartPointer<vtkTransform>::New();
  if (k == 0) t->RotateY(90);
  if (k == 1) t->RotateX(90);
  auto f = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  f->SetInputConnection(tube->GetOutputPort());
  f->SetTransform(t);
  f->Update();
  return f->GetOutput();
}

int axisIndex(GoalHandle::Part p) { return (static_cast<int>(p) - 1) % 3; }
bool isTurn(GoalHandle::Part p) { return static_cast<int>(p) >= static_cast<int>(GoalHandle::Part::TurnX); }

}  // namespace

GoalHandle::GoalHandle(CellDocument* doc, Viewport* viewport)
    : doc_(doc), viewport_(viewport), pickList_(vtkSmartPointer<vtkPropCollection>::New()) {
  for (int i = 0; i < 6; ++i) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(i < 3 ? arrow(i) : ring(i - 3));
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const Eigen::Vector3d& c = kColours[i % 3];
    actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
    actor->GetProperty()->SetAmbient(0.3);
    actor->SetVisibility(false);
    actor->PickableOn();
    actor->UseBoundsOff();  // a tool scaled to the view, not part of the scene: fit-to-view ignores it
    viewport_->overlayRenderer()->AddActor(actor);  // over the scene: never hidden inside the part
    pickList_->AddItem(actor);
    actors_[static_cast<std::size_t>(i)] = actor;
  }
  viewport_->addInteraction(this);
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetClientData(this);
  observer->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<GoalHandle*>(self)->updateScale(); });
  renderObserver_ = viewport_->renderer()->AddObserver(vtkCommand::StartEvent, observer);
  QObject::connect(doc_, &CellDocument::modelChanged, viewport_, [this] { follow(); });
  QObject::connect(doc_, &CellDocument::modelReset, viewport_, [this] { setGoal(-1); });
}

GoalHandle::~GoalHandle() {
  viewport_->renderer()->RemoveObserver(renderObserver_);
  viewport_->removeInteraction(this);
  for (auto& a : actors_) viewport_->overlayRenderer()->RemoveActor(a);
}

void GoalHandle::setGoal(int index) {
  goal_ = index;
  dragging_ = Part::None;
  follow();
}

void GoalHandle::follow() {
  const auto model = doc_->model();
  const bool visible = model && goal_ >= 0 && static_cast<std::size_t>(goal_) < model->cell.goals.size();
  if (visible) T_world_handle_ = model->cell.goals[static_cast<std::size_t>(goal_)].T_world_tcp;
  for (auto& a : actors_) a->SetVisibility(visible);
  updateScale();
  viewport_->requestRender();
}

void GoalHandle::updateScale() {
  if (!actors_[0]->GetVisibility()) return;
  const double halfHeight = halfViewHeightAt(viewport_->renderer(), T_world_handle_.translation());
  scale_ = std::max(1e-3, 0.2 * halfHeight / kArrowLength);  // the arrows: a tenth of the view's height
  geometry::Pose T = T_world_handle_;
  T.linear() *= scale_;  // a similarity: rotation times a uniform scale
  for (auto& a : actors_) a->SetUserMatrix(toVtkMatrix(T));
}

Eigen::Vector3d GoalHandle::axisOf(Part part) const { return startPose_.linear().col(axisIndex(part)); }

double GoalHandle::parameterAt(Part part, int x, int y) const {
  const ViewRay ray = viewRayAt(viewport_->renderer(), x, y);
  const Eigen::Vector3d o = startPose_.translation();
  const Eigen::Vector3d axis = axisOf(part);
  if (!isTurn(part)) return lineParameterNearest(ray, o, axis, startParameter_);
  // Angle of the ray's hit on the ring's plane, about the axis.
  const double dn = ray.direction.dot(axis);
  if (std::abs(dn) < 1e-9) return startParameter_;
  const Eigen::Vector3d hit = ray.origin + ray.direction * ((o - ray.origin).dot(axis) / dn);
  const Eigen::Vector3d u = startPose_.linear().col((axisIndex(part) + 1) % 3);
  const Eigen::Vector3d v = axis.cross(u);
  const Eigen::Vector3d r = hit - o;
  return std::atan2(r.dot(v), r.dot(u));
}

GoalHandle::Part GoalHandle::partAt(int x, int y) const {
  if (goal_ < 0 || !actors_[0]->GetVisibility()) return Part::None;
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.004);
  picker->PickFromListOn();
  for (auto& a : actors_) picker->AddPickList(a);
  if (picker->Pick(x, y, 0, viewport_->overlayRenderer()) == 0) return Part::None;
  for (int i = 0; i < 6; ++i)
    if (picker->GetActor() == actors_[static_cast<std::size_t>(i)].Get()) return static_cast<Part>(i + 1);
  return Part::None;
}

std::array<int, 2> GoalHandle::grabPoint(Part part) const {
  const int k = axisIndex(part);
  const Eigen::Vector3d local = isTurn(part) ? Eigen::Vector3d(T_world_handle_.linear().col((k + 1) % 3) * kRingRadius * scale_)
                                             : Eigen::Vector3d(T_world_handle_.linear().col(k) * kArrowLength * 0.6 * scale_);
  const Eigen::Vector3d d = worldToDisplay(viewport_->renderer(), T_world_handle_.translation() + local);
  return {static_cast<int>(std::lround(d.x())), static_cast<int>(std::lround(d.y()))};
}

bool GoalHandle::press(int x, int y) {
  const Part part = partAt(x, y);
  if (part == Part::None) return false;
  dragging_ = part;
  startPose_ = T_world_handle_;
  startParameter_ = parameterAt(part, x, y);
  mergeId_ = doc_->newMergeId();
  setHot(part);
  return true;
}

void GoalHandle::drag(int x, int y) {
  const auto model = doc_->model();
  if (dragging_ == Part::None || !model || goal_ < 0) return;
  const double delta = parameterAt(dragging_, x, y) - startParameter_;
  geometry::Pose T = startPose_;
  if (isTurn(dragging_)) {
    T.linear() = Eigen::AngleAxisd(delta, axisOf(dragging_)).toRotationMatrix() * startPose_.linear();
  } else {
    T.translation() += axisOf(dragging_) * delta;
  }
  auto edited = project::setGoalPose(model->cell, goal_, T);
  if (!edited) return;
  const QString name = QString::fromStdString(model->cell.goals[static_cast<std::size_t>(goal_)].name);
  doc_->applyCellEdit(isTurn(dragging_) ? QObject::tr("Turn goal %1").arg(name) : QObject::tr("Move goal %1").arg(name),
                      std::move(edited).value(), mergeId_);
}

void GoalHandle::release(int x, int y) {
  drag(x, y);
  dragging_ = Part::None;
  mergeId_ = -1;
  setHot(Part::None);
}

void GoalHandle::hover(int x, int y) {
  if (dragging_ == Part::None) setHot(partAt(x, y));
}

void GoalHandle::setHot(Part part) {
  if (part == hot_) return;
  hot_ = part;
  for (int i = 0; i < 6; ++i) {
    const bool hot = static_cast<int>(part) == i + 1;
    const Eigen::Vector3d c = hot ? Eigen::Vector3d(1.0, 0.9, 0.2) : kColours[i % 3];
    actors_[static_cast<std::size_t>(i)]->GetProperty()->SetColor(c.x(), c.y(), c.z());
  }
  viewport_->requestRender();
}

}  // namespace weldcell::widgets
