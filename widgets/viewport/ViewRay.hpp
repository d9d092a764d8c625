#pragma once
/// @file
/// @brief Between the view's display positions and the world, for 3D handles: the ray under a
/// display position, the display position of a world point, and the on-screen scale at a point.

#include <Eigen/Core>

class vtkRenderer;

namespace weldcell::widgets {

struct ViewRay {
  Eigen::Vector3d origin;     ///< on the near plane [m, world]
  Eigen::Vector3d direction;  ///< unit, away from the eye
};

/// @brief The ray through VTK display position (x, y) (device pixels, origin bottom left).
[[nodiscard]] ViewRay viewRayAt(vtkRenderer* renderer, int x, int y);
/// @brief VTK display coordinates of world point `p` (x, y in device pixels; z the depth).
[[nodiscard]] Eigen::Vector3d worldToDisplay(vtkRenderer* renderer, const Eigen::Vector3d& p);
/// @brief Half the view's height at the depth of `p` [m] (the parallel scale in a parallel view):
/// multiply to keep a handle's size constant on screen.
[[nodiscard]] double halfViewHeightAt(vtkRenderer* renderer, const Eigen::Vector3d& p);
/// @brief The parameter t of the point on the line `o + t axis` (`axis` unit) nearest the ray;
/// `fallback` when the ray runs along the line.
[[nodiscard]] double lineParameterNearest(const ViewRay& ray, const Eigen::Vector3d& o, const Eigen::Vector3d& axis,
                                          double fallback);

}  // namespace weldcell::widgets
