#pragma once
/// @file
/// @brief A check of a URDF's joint graph before urdfdom builds its tree: urdfdom 3 links the
/// tree with shared pointers before it looks for the root, so a loop of joints leaks the whole
/// model (and a link with two parents gives a misleading message).

#include <string>

#include "common/Result.hpp"

namespace weldcell::kinematics::detail {

/// @brief Fails (naming a link of the loop, or the link with two parents) when the joints of
/// the URDF text do not form a forest. Text that is not XML passes: urdfdom reports it.
Status checkUrdfJointGraph(const std::string& text, const std::string& source);

}  // namespace weldcell::kinematics::detail
