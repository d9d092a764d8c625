#pragma once
/// @file
/// @brief Text in the hand-written SVG plots (sweep, planner comparison): '<', '>' and '&'
/// escaped.

#include <string>

namespace weldcell {

/// @brief s with '<', '>' and '&' written as entities, for SVG text content.
[[nodiscard]] inline std::string svgEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

}  // namespace weldcell
