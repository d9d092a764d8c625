#pragma once
/// @file
/// @brief Private to core/geometry: a length [m] as millimetres with 4 significant digits, for
/// the messages of the tube fit and the joint finder.

#include <sstream>
#include <string>

#include "common/Units.hpp"

namespace weldcell::geometry::detail {

inline std::string mmText(double m) {
  std::ostringstream s;
  s.precision(4);
  s << units::mToMm(m);
  return s.str();
}

}  // namespace weldcell::geometry::detail
