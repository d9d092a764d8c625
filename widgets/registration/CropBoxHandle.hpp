#pragma once
/// @file
/// @brief The crop box's 3D handle: a sphere on each of the six faces (red x, green y, blue z)
/// that moves that face along its axis, resizing the box, and a cube at the centre that moves
/// the whole box in the view plane. The box stays axis-aligned in the work frame, where it is
/// defined (the handle follows T_world_work). Like the goal's handle it is picked in the Qt
/// viewport and keeps its size on screen; a drag reports the edited box on every step.

#include <vtkSmartPointer.h>

#include <array>
#include <functional>

#include "perception/Preprocess.hpp"
#include "widgets/viewport/Viewport.hpp"

class vtkActor;

namespace weldcell::widgets {

class CropBoxHandle : public ViewportInteraction {
 public:
  /// @brief Called with the edited box (work frame [m]) on every step of a drag.
  using EditFn = std::function<void(const Eigen::AlignedBox3d& box)>;

  CropBoxHandle(Viewport* viewport, EditFn onEdit);
  ~CropBoxHandle() override;
  CropBoxHandle(const CropBoxHandle&) = delete;
  CropBoxHandle& operator=(const CropBoxHandle&) = delete;

  /// @brief Puts the handles on `crop`'s faces (after an edit from anywhere).
  void setBox(const perception::CropBox& crop);
  void setVisible(bool visible);
  [[nodiscard]] bool isVisible() const;

  enum class Part { None, MinX, MaxX, MinY, MaxY, MinZ, MaxZ, Centre };
  /// @brief The part under display position (x, y), or None.
  [[nodiscard]] Part partAt(int x, int y) const;
  /// @brief The display position of a part's centre (tests drive drags with it).
  [[nodiscard]] std::array<int, 2> grabPoint(Part part) const;
  /// @brief Where a part is in the world [m].
  [[nodiscard]] Eigen::Vector3d partPosition(Part part) const;

  /// @brief The thinnest a drag makes the box along an axis [m].
  static constexpr double kMinSize = 0.01;

  bool press(int x, int y) override;
  void drag(int x, int y) override;
  void release(int x, int y) override;
  void hover(int x, int y) override;

 private:
  /// Face parts: the parameter along the face's axis nearest the ray; the centre: where the
  /// ray meets the view plane through the box's centre at the press.
  [[nodiscard]] Eigen::Vector3d dragPoint(Part part, int x, int y) const;
  void place();
  void setHot(Part part);

  Viewport* viewport_;
  EditFn onEdit_;
  std::array<vtkSmartPointer<vtkActor>, 7> actors_;  ///< the six faces in Part order, then the centre
  perception::CropBox crop_;
  bool visible_ = false;
  Part dragging_ = Part::None;
  Part hot_ = Part::None;
  perception::CropBox start_;
  Eigen::Vector3d startPoint_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d planeNormal_ = Eigen::Vector3d::UnitZ();
  double scale_ = 0.01;  ///< handle radius [m], from the camera distance
  unsigned long renderObserver_ = 0;
};

}  // namespace weldcell::widgets
