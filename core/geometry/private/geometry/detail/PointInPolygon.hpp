#pragma once
/// @file
/// @brief Private to core/geometry: whether a point lies inside a closed polygon (even-odd rule),
/// for JointFromTubes' footprint overlap and RectangularTubeFit's material outlines.

#include <Eigen/Core>
#include <vector>

namespace weldcell::geometry::detail {

inline bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x())
      in = !in;
  return in;
}

}  // namespace weldcell::geometry::detail
