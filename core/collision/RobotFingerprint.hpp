#pragma once
/// @file
/// @brief robotCollisionFingerprint: a hash of what a robot's allowed-collision matrix depends
/// on, so that a stored matrix is used only for the robot it was computed for.

#include <string>

#include "kinematics/RobotModel.hpp"

namespace weldcell::collision {

/// @brief 16 hex digits (FNV-1a, 64 bit) over the link names and their collision shapes (type,
/// origin, sizes, mesh vertices and triangles) and the joints (names, links, origins, axes,
/// position limits), numbers rounded to 1e-9. Visuals, speeds and accelerations do not count.
[[nodiscard]] std::string robotCollisionFingerprint(const kinematics::RobotModel& robot);

}  // namespace weldcell::collision
