#pragma once
/// @file
/// @brief The deferred collision check of one map cell (a lazy map's, RotationMap.hpp), shared
/// by the lazy optimiser and the curve follower.

#include "weld/RotationMap.hpp"

namespace weldcell::weld::detail {

/// @brief Checks every unchecked solution of `cell` with context.collisionFree; those that
/// collide leave it, and a cell left without one becomes Singular or Colliding (naming the
/// contact when context.contactAt is set). True when one collided.
bool checkCell(MapCell& cell, const ReachContext& context);

}  // namespace weldcell::weld::detail
