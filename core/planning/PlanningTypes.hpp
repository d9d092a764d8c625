#pragma once
/// @file
/// @brief Requests and results of motion planning: planner and objective choices, settings
/// with units, PlanRequest and PlanResult (a value with a status enum).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "common/Units.hpp"
#include "planning/Trajectory.hpp"
#include "planning/TrajectoryCheck.hpp"

namespace weldcell::planning {

enum class PlannerType { BiTRRT, PRMstar, LBTRRT, RRTConnect, RRTstar };
/// @brief The cost planners optimise (and BiTRRT's transition test uses), paper eq. 2-4.
enum class ObjectiveType {
  CPos,     ///< IC of c_pos = ||X_k - X_target|| (TCP position) [m rad]
  COrient,  ///< IC of c_orient = min(||q_k - q_t||, ||q_k + q_t||) (TCP quaternions) [rad]
  Length,   ///< joint-space path length [rad]
  Weighted, ///< IC of w_pos c_pos + w_orient c_orient (the cell's weights, PlanRequest::weights)
};

/// @brief Weights of the combined state cost c = w_pos c_pos + w_orient c_orient (Weighted).
struct CostWeights {
  double position = 1.0;     ///< w_pos [1/m]
  double orientation = 1.0;  ///< w_orient [-]
};
enum class GoalMode {
  PlannerDefault,  ///< what the planner needs: plannerGoalMode(planner)
  Nearest,         ///< the valid goal configuration nearest to the start (no drastic changes)
  All,             ///< every valid goal configuration as one goal region
};

enum class PlanStatus {
  Success,
  InvalidInput,      ///< wrong sizes, no goals, non-finite values
  StartOutOfLimits,
  StartInCollision,
  GoalOutOfLimits,   ///< every goal configuration is outside the limits
  GoalInCollision,   ///< every goal configuration (within limits) collides
  NoSolution,        ///< the planner found no path within its time or iteration budget
  Cancelled,
  CheckFailed,       ///< a path was found but the timed trajectory failed the dense check
};

[[nodiscard]] const char* toString(PlannerType p);
[[nodiscard]] const char* toString(ObjectiveType o);
[[nodiscard]] const char* toString(PlanStatus s);
Result<PlannerType> parsePlanner(const std::string& name);      ///< "bitrrt", "RRTConnect", ... any case
Result<ObjectiveType> parseObjective(const std::string& name);  ///< "c_pos", "c_orient", "length", "weighted"
[[nodiscard]] const std::vector<PlannerType>& allPlanners();
/// @brief The goal GoalMode::PlannerDefault gives a planner: every valid goal configuration for
/// the unidirectional RRTstar and LBTRRT, whose one tree reaches a goal only by a goal-biased
/// extension that gets through (one goal state of the 6-D joint space is reached too rarely;
/// README, Planners), the nearest one for BiTRRT, RRTConnect and PRMstar, which also grow from
/// the goal.
[[nodiscard]] GoalMode plannerGoalMode(PlannerType p);

struct PlanSettings {
  double motionResolution = units::degToRad(0.5);  ///< [rad] max joint step of motion checks
  double sampleDt = 0.01;          ///< [s] trajectory sample period
  double velocityScale = 1.0;      ///< fraction of the joint velocity limits used (0, 1]
  double accelerationScale = 1.0;  ///< fraction of the joint acceleration limits used (0, 1]
  bool simplify = true;            ///< shortcut and reduce vertices (keeps validity)
  double range = 0.0;              ///< [rad] tree extension step of the RRT family; 0: OMPL's default
  CheckSettings check;             ///< the dense re-check of the timed trajectory
};

struct PlanRequest {
  JointVector start;               ///< [rad]
  std::vector<JointVector> goals;  ///< goal configurations (e.g. every IK solution of a pose) [rad]
  GoalMode goalMode = GoalMode::PlannerDefault;
  PlannerType planner = PlannerType::BiTRRT;
  ObjectiveType objective = ObjectiveType::CPos;
  CostWeights weights;               ///< of ObjectiveType::Weighted (ignored by the others)
  double timeLimit = 5.0;            ///< [s] wall-time budget of the planner (simplification excluded)
  std::uint64_t maxIterations = 0;   ///< planner iterations (0: no bound); deterministic tests use it
  bool stopAtFirstSolution = false;  ///< anytime planners (RRT*, PRM*, LBTRRT) return the first exact path
  /// The same seed reproduces the same path for every planner whenever the run ends by itself
  /// (first solution, stopAtFirstSolution, or maxIterations), not by timeLimit: an anytime
  /// planner stopped by the clock has done as many iterations as the machine allowed.
  std::uint32_t seed = 1;
  PlanSettings settings;
};

/// @brief A TCP cost sample along the timed path (paper Fig. 7's cost-vs-time curves).
struct CostSample {
  double t = 0.0;         ///< [s]
  double cPos = 0.0;      ///< [m]
  double cOrient = 0.0;   ///< [-]
};

struct PlanResult {
  PlanStatus status = PlanStatus::InvalidInput;
  std::string message;
  double planningTime = 0.0;     ///< the planner's solve() only [s] (all attempts)
  double planningCpuTime = 0.0;  ///< CPU time of the planning thread in solve() [s]: planningTime without the waits of a loaded machine
  double simplifyTime = 0.0;     ///< shortcutting and vertex reduction [s]
  double totalTime = 0.0;        ///< the whole plan() call: setup, solve, simplify, timing, dense check [s]
  double icPos = 0.0;            ///< integral of c_pos over the joint-space path [m rad]
  double icOrient = 0.0;         ///< integral of c_orient over the joint-space path [rad]
  double jointLength = 0.0;      ///< joint-space path length [rad]
  double tcpLength = 0.0;        ///< TCP path length [m]
  double duration = 0.0;         ///< of the timed trajectory [s]
  std::vector<JointVector> waypoints;  ///< simplified geometric path, start and goal included
  Trajectory trajectory;
  int goalIndex = -1;               ///< which of request.goals was reached
  CheckReport check;                ///< dense re-check of `trajectory`
  std::vector<CostSample> costCurve;
  [[nodiscard]] bool ok() const { return status == PlanStatus::Success; }
};

}  // namespace weldcell::planning
