#pragma once
/// @file
/// @brief A joint path time-parameterised at the test robot's limits (10 ms samples).

#include <vector>

#include "TestCell.hpp"
#include "planning/TimeParameterization.hpp"

namespace weldcell::test {

inline planning::Trajectory timed(const collision::CollisionWorld& w, const std::vector<JointVector>& path) {
  const auto& r = w.robot();
  return planning::timeParameterize(path, r.velocityLimits(), r.accelerationLimits(), 0.01, r.activeJointNames())
      .value();
}

}  // namespace weldcell::test
