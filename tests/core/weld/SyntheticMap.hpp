#pragma once
/// @file
/// @brief Hand-built paths and maps for the optimiser's and the curve follower's tests: poses do
/// not matter to them, only arc lengths and the cells' states and solutions.

#include "common/Units.hpp"
#include "weld/RotationMap.hpp"

namespace weldcell::test {

/// n points 2 mm apart.
inline weld::WeldPath straightPath(int n) {
  weld::WeldPath p;
  p.section = "test";
  for (int i = 0; i < n; ++i) {
    weld::WeldPathPoint pt;
    pt.station.arcLength = 0.002 * i;
    p.points.push_back(pt);
  }
  return p;
}

/// `rotations` columns from -180 deg in equal steps, every cell Unreachable.
inline weld::RotationMap emptyMap(int points, int rotations) {
  weld::RotationMap m;
  m.pointCount = points;
  for (int j = 0; j < rotations; ++j) m.rotations.push_back(units::degToRad(-180.0 + 360.0 * j / rotations));
  m.cells.assign(static_cast<std::size_t>(points * rotations), weld::MapCell{});
  return m;
}

}  // namespace weldcell::test
