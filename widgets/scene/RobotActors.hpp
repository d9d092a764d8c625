#pragma once
/// @file
/// @brief The robot (visual shapes of every link) and its tool in the 3D view, posed by joints.

#include <string>
#include <vector>

#include "kinematics/RobotModel.hpp"
#include "kinematics/Tool.hpp"

class vtkActor;
class vtkRenderer;

namespace weldcell::widgets {

class RobotActors {
 public:
  RobotActors(const kinematics::RobotModel& robot, const kinematics::Tool& tool, const geometry::Pose& T_world_base);
  ~RobotActors();
  RobotActors(const RobotActors&) = delete;
  RobotActors& operator=(const RobotActors&) = delete;
  void addTo(vtkRenderer* renderer) const;
  void removeFrom(vtkRenderer* renderer) const;
  /// @brief Poses every link and the tool at q (q.size() == robot.dof()).
  void setConfiguration(const kinematics::JointVector& q);
  /// @brief Colours links red (e.g. in collision) or back to their own colour.
  void setLinkHighlighted(int link, bool highlighted);
  /// @brief Colours red exactly the bodies named (link names, "tool"), the others normally.
  void setHighlightedBodies(const std::vector<std::string>& names);
  /// @brief Whether `prop` is one of the robot's or tool's actors.
  [[nodiscard]] bool owns(const void* prop) const;
  /// @brief Every actor of the robot and tool (for picking).
  [[nodiscard]] std::vector<vtkActor*> actors() const;
  void setVisible(bool visible);
  [[nodiscard]] std::size_t actorCount() const;

 private:
  struct Part;  ///< one visual shape's actor (VTK stays in the .cpp)
  const kinematics::RobotModel& robot_;
  geometry::Pose T_world_base_;
  geometry::Pose T_flange_tcp_;
  std::vector<Part> actors_;
};

}  // namespace weldcell::widgets
