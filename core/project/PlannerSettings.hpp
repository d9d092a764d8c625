#pragma once
/// @file
/// @brief PlannerSettings: how motions between goals are planned (DESIGN.md, Planning).

#include <cstdint>
#include <string>

namespace weldcell::project {

/// @brief Planner choice and parameters, kept with the cell so that a plan is reproducible.
struct PlannerSettings {
  std::string planner = "BiTRRT";           ///< BiTRRT, PRMstar, LBTRRT, RRTConnect, RRTstar
  std::string objective = "integral_cost";  ///< "integral_cost" (paper eq. 2-4) or "path_length"
  double timeLimit = 5.0;                   ///< per query [s]
  std::uint64_t seed = 1;                   ///< RNG seed, for reproducible plans
  double weightPosition = 1.0;              ///< weight of c_pos in the state cost [1/m]
  double weightOrientation = 1.0;           ///< weight of c_orient in the state cost [-]
  double range = 0.0;                       ///< tree extension step [rad]; 0: OMPL's default
  double collisionResolution = 0.01;        ///< the planner's motion-check step [rad] (the dense check stays <= 0.5 deg)
  bool simplify = true;                     ///< shortcut and smooth the solution
  double velocityScale = 1.0;               ///< fraction of the joint velocity limits, (0, 1]
  double accelerationScale = 1.0;           ///< fraction of the joint acceleration limits, (0, 1]

  /// @brief Planner names the settings accept.
  static constexpr const char* kPlanners[] = {"BiTRRT", "PRMstar", "LBTRRT", "RRTConnect", "RRTstar"};
  static constexpr const char* kObjectives[] = {"integral_cost", "path_length"};
};

}  // namespace weldcell::project
