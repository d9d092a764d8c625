#pragma once
/// @file
/// @brief The cell in the 3D view: robot and torch posed by joints, workbench, workpiece,
/// fixtures, sensors as camera frusta on tripods, goals as torch markers with axes, the seams.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "project/CellModel.hpp"
#include "widgets/document/ObjectRef.hpp"
#include "widgets/scene/MeshDetail.hpp"

class vtkActor;
class vtkProp3D;
class vtkRenderer;
template <class T>
class vtkSmartPointer;

namespace weldcell::widgets {

class RobotActors;

class CellScene {
 public:
  explicit CellScene(vtkRenderer* renderer);
  ~CellScene();
  CellScene(const CellScene&) = delete;
  CellScene& operator=(const CellScene&) = delete;

  /// @brief Shows `model` (kept alive by the scene), replacing what was shown.
  void show(std::shared_ptr<const project::CellModel> model);
  void clear();

  [[nodiscard]] RobotActors* robot() const { return robot_.get(); }
  /// @brief Poses the robot at q (ignored when its size is not the robot's joint count).
  void setConfiguration(const kinematics::JointVector& q);
  /// @brief Groups of actors by object kind: "robot", "workbench", "workpiece", "fixtures",
  /// "sensors", "goals", "seams".
  void setGroupVisible(const std::string& group, bool visible);
  [[nodiscard]] std::vector<std::string> groups() const;
  [[nodiscard]] std::size_t propCount(const std::string& group) const;

  /// @brief The object a prop of the scene shows (None for the grid, seams and others).
  [[nodiscard]] ObjectRef objectOf(const void* prop) const;
  /// @brief The object under display position (x, y) [device pixels, origin bottom left].
  [[nodiscard]] ObjectRef pick(int x, int y) const;
  /// @brief Tints the object's actors (None: nothing highlighted).
  void setHighlighted(const ObjectRef& ref);
  /// @brief Colours goal markers red (unreachable or in collision) or green.
  void setGoalFlagged(int goal, bool flagged);
  /// @brief Draws big meshes (workpiece, fixtures, robot links) decimated while true (the
  /// camera moving: MeshDetail.hpp), in full otherwise.
  void setLowDetail(bool low);
  /// @brief Triangles the group's actors draw now (level of detail included).
  [[nodiscard]] std::size_t drawnTriangleCount(const std::string& group) const;
  /// @brief The colour an actor is drawn with now (tests).
  [[nodiscard]] Eigen::Vector3d colourOf(const ObjectRef& ref) const;

 private:
  void add(const std::string& group, vtkSmartPointer<vtkProp3D> prop, ObjectRef ref = {});
  void applyColours();
  void addPedestal(const project::CellModel& m);
  void addWorkbench(const project::CellModel& m);
  void addWorkpiece(const project::CellModel& m);
  void addFixtures(const project::CellModel& m);
  void addSensors(const project::CellModel& m);
  void addGoals(const project::CellModel& m);
  void addSeams(const project::CellModel& m);

  vtkRenderer* renderer_;
  std::shared_ptr<const project::CellModel> model_;
  std::unique_ptr<RobotActors> robot_;
  struct Props;  ///< the props by group (VTK stays in the .cpp)
  std::unique_ptr<Props> props_;
  struct Tagged {
    vtkActor* actor;  ///< owned through props_
    ObjectRef ref;
    Eigen::Vector3d base;
  };
  std::vector<Tagged> tagged_;
  ObjectRef highlighted_;
  std::vector<int> flaggedGoals_;
  MeshDetailSwitch detail_;
};

}  // namespace weldcell::widgets
