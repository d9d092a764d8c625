#pragma once
/// @file
/// @brief The TCP trail in the 3D view: the planned TCP path as a polyline (red where the
/// dense check fails, orange where the arc is on), the part already travelled drawn thicker,
/// and a marker at the TCP that shows the arc (a bright blue-white glow) while welding.

#include <Eigen/Core>
#include <memory>
#include <vector>

class vtkRenderer;

namespace weldcell::widgets {

class TrailLayer {
 public:
  explicit TrailLayer(vtkRenderer* renderer);
  ~TrailLayer();
  TrailLayer(const TrailLayer&) = delete;
  TrailLayer& operator=(const TrailLayer&) = delete;

  /// @brief The path: TCP positions [m, world] at times `t` [s]; `failing[i]` marks points
  /// inside a failing span, `arcOn[i]` points welded with the arc on. Empty clears the trail.
  void setPath(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& t, const std::vector<bool>& failing,
               const std::vector<bool>& arcOn = {});
  /// @brief Moves the marker to time t and thickens the trail up to it.
  void setTime(double t);
  void setVisible(bool visible);
  [[nodiscard]] bool visible() const { return visible_; }
  [[nodiscard]] std::size_t pointCount() const { return points_.size(); }
  /// @brief The marker's position [m, world].
  [[nodiscard]] Eigen::Vector3d markerPosition() const { return marker_; }
  /// @brief Whether the marker shows the arc (the time set is inside a weld).
  [[nodiscard]] bool arcShown() const { return arc_; }

 private:
  vtkRenderer* renderer_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> t_;
  std::vector<bool> failing_;
  std::vector<bool> arcOn_;
  struct Vtk;  ///< the polylines, the marker and their actors (VTK stays in the .cpp)
  std::unique_ptr<Vtk> vtk_;
  Eigen::Vector3d marker_ = Eigen::Vector3d::Zero();
  bool visible_ = true;
  bool arc_ = false;
};

}  // namespace weldcell::widgets
