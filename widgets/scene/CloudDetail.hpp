#pragma once
/// @file
/// @brief Level of detail for point clouds in the view: while the camera moves, a big cloud is
/// drawn as every k-th point, k the smallest stride that keeps at most kLowDetailPoints.
/// Deterministic (no random sample): the same cloud thins out the same way every time.

#include <cstddef>

#include "perception/PointCloud.hpp"

namespace weldcell::widgets {

/// @brief At most this many points of one cloud are drawn while the camera moves.
inline constexpr std::size_t kLowDetailPoints = 20'000;

/// @brief Every k-th point of `cloud` (positions only), at most `budget` of them.
[[nodiscard]] perception::PointCloud everyKthPoint(const perception::PointCloud& cloud, std::size_t budget = kLowDetailPoints);

}  // namespace weldcell::widgets
