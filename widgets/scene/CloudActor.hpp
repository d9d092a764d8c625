#pragma once
/// @file
/// @brief One point cloud as a VTK point actor: a single colour, a point size, a pose. Flat
/// float arrays and one poly-vertex cell, so a million points is one upload. Level of detail
/// as the cloud layer's (CloudDetail.hpp): a big cloud also keeps every k-th point on a second
/// mapper, drawn while setLowDetail(true).


#include <Eigen/Core>
#include <memory>

#include "geometry/Pose.hpp"
#include "perception/PointCloud.hpp"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace weldcell::widgets {

class CloudActor {
 public:
  CloudActor(vtkRenderer* renderer, const Eigen::Vector3d& rgb, double pointSize = 2.0);
  ~CloudActor();
  CloudActor(const CloudActor&) = delete;
  CloudActor& operator=(const CloudActor&) = delete;

  /// @brief Shows `cloud` (points in its own frame), replacing what was shown.
  void setCloud(const perception::PointCloud& cloud);
  /// @brief Where the cloud's frame is in the world (identity for world-frame clouds).
  void setPose(const geometry::Pose& T_world_cloud);
  void setVisible(bool visible);
  void setColour(const Eigen::Vector3d& rgb);
  /// @brief Draws the subsample of a big cloud (true) or every point (false).
  void setLowDetail(bool low);
  [[nodiscard]] std::size_t pointCount() const { return points_; }
  /// @brief The points the actor draws now (its mapper's input).
  [[nodiscard]] std::size_t drawnPointCount() const;
  [[nodiscard]] vtkActor* actor() const;

 private:
  vtkRenderer* renderer_;
  struct Vtk;  ///< the actor and its mappers (VTK stays in the .cpp)
  std::unique_ptr<Vtk> vtk_;
  bool lowDetail_ = false;
  std::size_t points_ = 0;
};

}  // namespace weldcell::widgets
