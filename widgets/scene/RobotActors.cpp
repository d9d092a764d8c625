#include "widgets/scene/RobotActors.hpp"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

#include "kinematics/ForwardKinematics.hpp"
#include "widgets/scene/VtkConvert.hpp"

namespace weldcell::widgets {
namespace {

vtkSmartPointer<vtkActor> shapeActor(const kinematics::Shape& shape, const Eigen::Vector4d& rgba) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(toPolyData(shape));
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgba[0], rgba[1], rgba[2]);
  actor->GetProperty()->SetOpacity(rgba[3]);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(20);
  return actor;
}

}  // namespace

struct RobotActors::Part {
  vtkSmartPointer<vtkActor> actor;
  int link = -1;  ///< -1: the tool (on the tip link)
  geometry::Pose T_link_shape;
  Eigen::Vector4d rgba;
};

RobotActors::RobotActors(const kinematics::RobotModel& robot, const kinematics::Tool& tool,
                         const geometry::Pose& T_world_base)
    : robot_(robot), T_world_base_(T_world_base), T_flange_tcp_(tool.T_flange_tcp) {
  for (std::size_t l = 0; l < robot.links.size(); ++l)
    for (const auto& s : robot.links[l].visuals)
      actors_.push_back({shapeActor(s, s.rgba), static_cast<int>(l), s.T_link_shape, s.rgba});
  const Eigen::Vector4d torchColour(0.78, 0.55, 0.20, 1.0);
  for (const auto& s : tool.visuals) actors_.push_back({shapeActor(s, torchColour), -1, s.T_link_shape, torchColour});
  setConfiguration(kinematics::JointVector::Zero(robot.dof()));
}

RobotActors::~RobotActors() = default;

std::size_t RobotActors::actorCount() const { return actors_.size(); }

void RobotActors::addTo(vtkRenderer* renderer) const {
  for (const auto& p : actors_) renderer->AddActor(p.actor);
}

void RobotActors::removeFrom(vtkRenderer* renderer) const {
  for (const auto& p : actors_) renderer->RemoveActor(p.actor);
}

void RobotActors::setConfiguration(const kinematics::JointVector& q) {
  if (q.size() != robot_.dof()) return;
  std::vector<geometry::Pose> T_base_links;
  kinematics::forwardKinematicsAll(robot_, q, T_base_links);
  for (auto& p : actors_) {
    const int link = p.link < 0 ? robot_.tipLink : p.link;
    const geometry::Pose T = T_world_base_ * T_base_links[static_cast<std::size_t>(link)] * p.T_link_shape;
    p.actor->SetUserMatrix(toVtkMatrix(T));
  }
}

void RobotActors::setLinkHighlighted(int link, bool highlighted) {
  for (auto& p : actors_) {
    if (p.link != link) continue;
    if (highlighted)
      p.actor->GetProperty()->SetColor(0.90, 0.10, 0.10);
    else
      p.actor->GetProperty()->SetColor(p.rgba[0], p.rgba[1], p.rgba[2]);
  }
}

void RobotActors::setHighlightedBodies(const std::vector<std::string>& names) {
  for (auto& p : actors_) {
    const std::string& name = p.link < 0 ? std::string("tool") : robot_.links[static_cast<std::size_t>(p.link)].name;
    const bool red = std::find(names.begin(), names.end(), name) != names.end();
    if (red)
      p.actor->GetProperty()->SetColor(0.90, 0.10, 0.10);
    else
      p.actor->GetProperty()->SetColor(p.rgba[0], p.rgba[1], p.rgba[2]);
  }
}

bool RobotActors::owns(const void* prop) const {
  for (const auto& p : actors_)
    if (static_cast<const void*>(p.actor.Get()) == prop) return true;
  return false;
}

std::vector<vtkActor*> RobotActors::actors() const {
  std::vector<vtkActor*> out;
  for (const auto& p : actors_) out.push_back(p.actor);
  return out;
}

void RobotActors::setVisible(bool visible) {
  for (auto& p : actors_) p.actor->SetVisibility(visible);
}

}  // namespace weldcell::widgets
