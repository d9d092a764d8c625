#include "widgets/scene/CellScene.hpp"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

#include "common/Units.hpp"
#include "geometry/Seam.hpp"
#include "project/Workpiece.hpp"
#include "widgets/scene/RobotActors.hpp"
#include "widgets/scene/VtkConvert.hpp"

namespace weldcell::widgets {
namespace {

vtkSmartPointer<vtkActor> polyActor(vtkPolyData* poly, const Eigen::Vector3d& rgb, const geometry::Pose& T) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb.x(), rgb.y(), rgb.z());
  actor->SetUserMatrix(toVtkMatrix(T));
  return actor;
}

vtkSmartPointer<vtkPolyData> box(const Eigen::Vector3d& size) {
  auto c = vtkSmartPointer<vtkCubeSource>::New();
  c->SetXLength(size.x());
  c->SetYLength(size.y());
  c->SetZLength(size.z());
  c->Update();
  return c->GetOutput();
}

/// Polyline through world points.
vtkSmartPointer<vtkPolyData> lines(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segments) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& [a, b] : segments) {
    const vtkIdType ids[2] = {points->InsertNextPoint(a.data()), points->InsertNextPoint(b.data())};
    cells->InsertNextCell(2, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(cells);
  return poly;
}

}  // namespace

struct CellScene::Props {
  std::map<std::string, std::vector<vtkSmartPointer<vtkProp3D>>> byGroup;
};

CellScene::CellScene(vtkRenderer* renderer) : renderer_(renderer), props_(std::make_unique<Props>()) {}
CellScene::~CellScene() { clear(); }

void CellScene::clear() {
  for (auto& [group, props] : props_->byGroup)
    for (auto& p : props) renderer_->RemoveViewProp(p);
  props_->byGroup.clear();
  detail_.clear();
  tagged_.clear();
  flaggedGoals_.clear();
  if (robot_) robot_->removeFrom(renderer_);
  robot_.reset();
  model_.reset();
}

void CellScene::add(const std::string& group, vtkSmartPointer<vtkProp3D> prop, ObjectRef ref) {
  renderer_->AddViewProp(prop);
  detail_.track(vtkActor::SafeDownCast(prop));
  if (auto* actor = vtkActor::SafeDownCast(prop); actor && !ref.isNone()) {
    const double* c = actor->GetProperty()->GetColor();
    tagged_.push_back({actor, ref, Eigen::Vector3d(c[0], c[1], c[2])});
  }
  props_->byGroup[group].push_back(std::move(prop));
}

void CellScene::show(std::shared_ptr<const project::CellModel> model) {
  clear();
  model_ = std::move(model);
  if (!model_) return;
  const auto& m = *model_;
  robot_ = std::make_unique<RobotActors>(m.robot, m.tool, m.cell.robot.T_world_base);
  robot_->setConfiguration(m.home);
  robot_->addTo(renderer_);
  for (vtkActor* a : robot_->actors()) detail_.track(a);
  addPedestal(m);
  addWorkbench(m);
  addWorkpiece(m);
  addFixtures(m);
  addSensors(m);
  addGoals(m);
  addSeams(m);
  if (!highlighted_.validIn(m.cell)) highlighted_ = {};
  applyColours();
}

ObjectRef CellScene::objectOf(const void* prop) const {
  if (!prop) return {};
  if (robot_ && robot_->owns(prop)) return {ObjectRef::Kind::Robot, -1};
  for (const auto& t : tagged_)
    if (static_cast<const void*>(t.actor) == prop) return t.ref;
  return {};
}

ObjectRef CellScene::pick(int x, int y) const {
  // Only the cell's objects: the grid, the axes, clouds and handles are not selectable.
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.002);
  picker->PickFromListOn();
  for (const auto& t : tagged_) picker->AddPickList(t.actor);
  if (robot_)
    for (vtkActor* a : robot_->actors()) picker->AddPickList(a);
  if (picker->Pick(x, y, 0, renderer_) == 0) return {};
  return objectOf(picker->GetViewProp());
}

void CellScene::setHighlighted(const ObjectRef& ref) {
  highlighted_ = ref;
  applyColours();
}

void CellScene::setGoalFlagged(int goal, bool flagged) {
  const auto it = std::find(flaggedGoals_.begin(), flaggedGoals_.end(), goal);
  if (flagged == (it != flaggedGoals_.end())) return;
  if (flagged)
    flaggedGoals_.push_back(goal);
  else
    flaggedGoals_.erase(it);
  applyColours();
}

void CellScene::applyColours() {
  const Eigen::Vector3d highlight(1.0, 0.85, 0.25);
  for (const auto& t : tagged_) {
    Eigen::Vector3d c = t.base;
    const bool flagged = t.ref.kind == ObjectRef::Kind::Goal &&
                         std::find(flaggedGoals_.begin(), flaggedGoals_.end(), t.ref.index) != flaggedGoals_.end();
    const bool selected = !highlighted_.isNone() && t.ref == highlighted_;
    if (flagged)
      c = selected ? Eigen::Vector3d(1.0, 0.35, 0.35) : Eigen::Vector3d(0.90, 0.10, 0.10);  // red stays red
    else if (selected)
      c = 0.45 * c + 0.55 * highlight;
    t.actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
  }
}

Eigen::Vector3d CellScene::colourOf(const ObjectRef& ref) const {
  for (const auto& t : tagged_)
    if (t.ref == ref) {
      const double* c = t.actor->GetProperty()->GetColor();
      return {c[0], c[1], c[2]};
    }
  return Eigen::Vector3d::Constant(-1);
}

void CellScene::setConfiguration(const kinematics::JointVector& q) {
  if (robot_ && model_ && q.size() == model_->robot.dof()) robot_->setConfiguration(q);
}

void CellScene::addPedestal(const project::CellModel& m) {
  if (!m.cell.robot.pedestal) return;
  auto a = polyActor(box(*m.cell.robot.pedestal), {0.42, 0.44, 0.47}, m.cell.robot.T_world_pedestal());
  add("robot", a, {ObjectRef::Kind::Robot, -1});
}

void CellScene::addWorkbench(const project::CellModel& m) {
  auto a = polyActor(box(m.cell.workbench.size), {0.55, 0.50, 0.44}, m.cell.workbench.T_world_bench);
  add("workbench", a, {ObjectRef::Kind::Workbench, -1});
}

void CellScene::addWorkpiece(const project::CellModel& m) {
  if (m.workpiece.empty()) return;
  auto a = polyActor(cachedPolyData(m.workpiece), {0.62, 0.66, 0.72}, m.cell.workpiece.T_world_part);
  a->GetProperty()->SetSpecular(0.4);
  a->GetProperty()->SetSpecularPower(30);
  add("workpiece", a, {ObjectRef::Kind::Workpiece, -1});
}

void CellScene::addFixtures(const project::CellModel& m) {
  for (std::size_t i = 0; i < m.cell.fixtures.size(); ++i) {
    const auto& f = m.cell.fixtures[i];
    const auto mesh = i < m.fixtureMeshes.size() ? m.fixtureMeshes[i] : nullptr;
    auto poly = mesh ? cachedPolyData(*mesh) : box(f.boxSize);
    add("fixtures", polyActor(poly, {0.85, 0.45, 0.12}, f.T_world_fixture), {ObjectRef::Kind::Fixture, static_cast<int>(i)});
  }
}

void CellScene::addSensors(const project::CellModel& m) {
  for (std::size_t si = 0; si < m.cell.sensors.size(); ++si) {
    const auto& s = m.cell.sensors[si];
    const ObjectRef ref{ObjectRef::Kind::Sensor, static_cast<int>(si)};
    const auto& in = s.intrinsics;
    const geometry::Pose& T = s.T_world_sensor;
    const double depth = 0.35;
    auto corner = [&](double u, double v) {
      return Eigen::Vector3d(T * Eigen::Vector3d((u - in.cx) / in.fx * depth, (v - in.cy) / in.fy * depth, depth));
    };
    const Eigen::Vector3d o = T.translation();
    const Eigen::Vector3d c[4] = {corner(0, 0), corner(in.width, 0), corner(in.width, in.height), corner(0, in.height)};
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> seg;
    for (int k = 0; k < 4; ++k) {
      seg.emplace_back(o, c[k]);
      seg.emplace_back(c[k], c[(k + 1) % 4]);
    }
    // tripod: three legs from just below the camera to the floor
    const Eigen::Vector3d head = o - Eigen::Vector3d(0, 0, 0.06);
    for (int k = 0; k < 3; ++k) {
      const double a = 2.0 * units::kPi * k / 3.0;
      seg.emplace_back(head, Eigen::Vector3d(o.x() + 0.35 * std::cos(a), o.y() + 0.35 * std::sin(a), 0.0));
    }
    auto frustum = polyActor(lines(seg), {0.10, 0.35, 0.75}, geometry::Pose::Identity());
    frustum->GetProperty()->SetLineWidth(2.0f);
    frustum->GetProperty()->LightingOff();
    add("sensors", frustum, ref);
    geometry::Pose body = T;
    body.translate(Eigen::Vector3d(0, 0, -0.03));
    add("sensors", polyActor(box({0.25, 0.07, 0.06}), {0.12, 0.12, 0.14}, body), ref);
  }
}

void CellScene::addGoals(const project::CellModel& m) {
  for (std::size_t gi = 0; gi < m.cell.goals.size(); ++gi) {
    const auto& g = m.cell.goals[gi];
    auto axes = vtkSmartPointer<vtkAxesActor>::New();
    axes->SetTotalLength(0.06, 0.06, 0.06);
    axes->AxisLabelsOff();
    axes->SetShaftTypeToCylinder();
    axes->SetCylinderRadius(0.03);
    axes->SetUserMatrix(toVtkMatrix(g.T_world_tcp));
    add("goals", axes);
    // torch marker: a cone along the torch axis, its tip at the TCP, pointing along +z
    auto cone = vtkSmartPointer<vtkConeSource>::New();
    cone->SetRadius(0.012);
    cone->SetHeight(0.05);
    cone->SetResolution(24);
    cone->SetDirection(0, 0, 1);
    cone->SetCenter(0, 0, -0.025);
    cone->Update();
    add("goals", polyActor(cone->GetOutput(), {0.15, 0.75, 0.30}, g.T_world_tcp), {ObjectRef::Kind::Goal, static_cast<int>(gi)});
  }
}

void CellScene::addSeams(const project::CellModel& m) {
  if (!m.cell.workpiece.hasSeams()) return;
  auto joint = project::workpieceJoint(m.cell.workpiece);  // parametric, or the tubes found in a mesh or STEP part
  if (!joint) return;
  for (int b = 0; b < static_cast<int>(joint->braces.size()); ++b) {
    auto seam = geometry::sampleSeam(*joint, b, 180);
    if (!seam.ok()) continue;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> seg;
    const auto& pts = *seam;
    for (std::size_t i = 0; i < pts.size(); ++i)
      seg.emplace_back(pts[i].position, pts[(i + 1) % pts.size()].position);
    auto a = polyActor(lines(seg), {0.95, 0.80, 0.10}, m.cell.workpiece.T_world_part);
    a->GetProperty()->SetLineWidth(3.0f);
    a->GetProperty()->LightingOff();
    add("seams", a);
  }
}

void CellScene::setLowDetail(bool low) {
  detail_.setLowDetail(low);
}

std::size_t CellScene::drawnTriangleCount(const std::string& group) const {
  std::size_t n = 0;
  const auto it = props_->byGroup.find(group);
  if (it == props_->byGroup.end()) return 0;
  for (const auto& prop : it->second) {
    auto* actor = vtkActor::SafeDownCast(prop);
    auto* poly = actor != nullptr && actor->GetMapper() != nullptr
                     ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())
                     : nullptr;
    if (poly != nullptr) n += static_cast<std::size_t>(poly->GetNumberOfPolys());
  }
  return n;
}

void CellScene::setGroupVisible(const std::string& group, bool visible) {
  if (group == "robot" && robot_) robot_->setVisible(visible);
  auto it = props_->byGroup.find(group);
  if (it == props_->byGroup.end()) return;
  for (auto& p : it->second) p->SetVisibility(visible);
}

std::vector<std::string> CellScene::groups() const {
  return {"robot", "workbench", "workpiece", "fixtures", "sensors", "goals", "seams"};
}

std::size_t CellScene::propCount(const std::string& group) const {
  if (group == "robot")
    return (robot_ ? robot_->actorCount() : 0) + (props_->byGroup.count("robot") ? props_->byGroup.at("robot").size() : 0);
  auto it = props_->byGroup.find(group);
  return it == props_->byGroup.end() ? 0 : it->second.size();
}

}  // namespace weldcell::widgets
