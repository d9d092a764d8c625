#pragma once
/// @file
/// @brief Level of detail for big meshes in the view: while the camera moves, a mesh of more
/// than kLowDetailTriangles is drawn from a decimated copy (quadric error decimation, made once
/// per mesh and kept while the mesh is). Under Mesa's llvmpipe every triangle costs setup time
/// whatever its size on screen, so a big mesh slows every frame of a camera move.

#include <cstddef>
#include <vector>

class vtkActor;
class vtkPolyData;
template <class T>
class vtkSmartPointer;

namespace weldcell::widgets {

/// @brief Meshes of more triangles than this get a low-detail copy.
inline constexpr std::size_t kLowDetailTriangles = 20'000;

/// @brief The decimated copy of `full` (about kLowDetailTriangles / 2 triangles), null when
/// `full` is small enough to draw as it is. Cached by the identity of `full`.
[[nodiscard]] vtkSmartPointer<vtkPolyData> lowDetailMesh(vtkPolyData* full);

/// @brief Swaps the big meshes of a set of actors to their low-detail copies and back.
class MeshDetailSwitch {
 public:
  MeshDetailSwitch();
  ~MeshDetailSwitch();
  MeshDetailSwitch(const MeshDetailSwitch&) = delete;
  MeshDetailSwitch& operator=(const MeshDetailSwitch&) = delete;

  /// @brief Takes `actor` in when its mesh is big (its low-detail copy made now); true if so.
  bool track(vtkActor* actor);
  /// @brief Draws the tracked actors from their low-detail copies (true) or in full (false).
  void setLowDetail(bool low);
  [[nodiscard]] bool lowDetail() const { return low_; }
  [[nodiscard]] std::size_t trackedCount() const;
  void clear();

 private:
  struct Entry;  ///< an actor with its full and low-detail mappers (VTK stays in the .cpp)
  std::vector<Entry> entries_;
  bool low_ = false;
};

}  // namespace weldcell::widgets
