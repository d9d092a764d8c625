#pragma once
/// @file
/// @brief The 3D handle on the selected goal: three arrows to translate along and three rings
/// to rotate about the goal's own axes (red x, green y, blue z), built from VTK primitives and
/// picked in the Qt viewport. A drag edits the goal live (IK follows in the goals panel) and
/// is one undo step.

#include <vtkSmartPointer.h>

#include <array>

#include "geometry/Pose.hpp"
#include "widgets/viewport/Viewport.hpp"

class vtkActor;
class vtkPropCollection;

namespace weldcell::widgets {

class CellDocument;

class GoalHandle : public ViewportInteraction {
 public:
  GoalHandle(CellDocument* doc, Viewport* viewport);
  ~GoalHandle() override;

  /// @brief Shows the handle on goal `index` (-1: hides it).
  void setGoal(int index);
  [[nodiscard]] int goal() const { return goal_; }
  /// @brief Re-poses the handle on the goal (after an edit or undo).
  void follow();

  enum class Part { None, MoveX, MoveY, MoveZ, TurnX, TurnY, TurnZ };
  /// @brief The part under display position (x, y), or None.
  [[nodiscard]] Part partAt(int x, int y) const;
  /// @brief Where a part can be grabbed: a display position on it (tests drive drags with it).
  [[nodiscard]] std::array<int, 2> grabPoint(Part part) const;

  bool press(int x, int y) override;
  void drag(int x, int y) override;
  void release(int x, int y) override;
  void hover(int x, int y) override;

 private:
  /// Translation: parameter along the axis nearest the ray; rotation: angle in the ring's plane.
  [[nodiscard]] double parameterAt(Part part, int x, int y) const;
  [[nodiscard]] Eigen::Vector3d axisOf(Part part) const;
  void setHot(Part part);
  /// Scales the handle to a constant size on screen (a fifth of the view's height).
  void updateScale();

  CellDocument* doc_;
  Viewport* viewport_;
  int goal_ = -1;
  std::array<vtkSmartPointer<vtkActor>, 6> actors_;
  vtkSmartPointer<vtkPropCollection> pickList_;
  geometry::Pose T_world_handle_ = geometry::Pose::Identity();
  Part dragging_ = Part::None;
  Part hot_ = Part::None;
  geometry::Pose startPose_ = geometry::Pose::Identity();
  double startParameter_ = 0.0;
  int mergeId_ = -1;
  double scale_ = 1.0;  ///< handle size factor, from the camera distance
  unsigned long renderObserver_ = 0;
};

}  // namespace weldcell::widgets
