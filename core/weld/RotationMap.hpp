#pragma once
/// @file
/// @brief The optimisation map of a weld path (Robotmaster's map, the rungs of ROS-Industrial
/// Descartes' ladder graph): for each path point and each sampled rotation phi of the torch
/// about its own axis, every analytic IK solution of T_part_tcp * Rz(phi), each marked within
/// the limits, clear of the wrist singularity and collision-free, and the cell's state.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "common/Progress.hpp"
#include "common/Units.hpp"
#include "geometry/Pose.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/RobotModel.hpp"
#include "weld/WeldPath.hpp"

namespace weldcell::weld {

/// @brief What a map cell (path point x rotation) offers, best first: a cell is Reachable when
/// one of its solutions is usable; otherwise it takes the state of its best solution.
enum class CellState {
  Reachable,    ///< at least one usable solution (within limits, not singular, collision-free)
  Singular,     ///< solutions within the limits only with |q5| below the singularity bound
  Colliding,    ///< solutions within the limits, every one touches something
  OutOfLimits,  ///< IK solutions exist, none within the joint limits
  Unreachable,  ///< the pose is out of the arm's reach
};
[[nodiscard]] std::string_view toString(CellState state);  ///< "reachable", "singular", ...

/// @brief One usable IK solution of a cell.
struct MapSolution {
  kinematics::JointVector q;
  kinematics::ArmConfiguration configuration;
  bool collisionChecked = true;  ///< false while a deferred collision check is still to come
};

struct MapCell {
  CellState state = CellState::Unreachable;
  std::vector<MapSolution> solutions;  ///< the usable ones only (empty unless Reachable)
  bool singular = false;               ///< a solution within the limits lies at the wrist singularity
  std::string contact;                 ///< Colliding cells: what touches ("tool - workpiece"), when known
};

/// @brief Rotations sampled about the torch axis: from `from` to `to` inclusive in `step`.
struct RotationSampling {
  double from = -units::kPi;         ///< [rad]
  double to = units::kPi;            ///< [rad] (to = from + 2 pi repeats `from`: left out)
  double step = 0.0872664625997165;  ///< [rad] 5 deg, > 0
  [[nodiscard]] std::vector<double> values() const;
};

/// @brief Where the path is welded from: the robot, the part in the robot base frame, the tool.
struct ReachContext {
  const kinematics::RobotModel* robot = nullptr;
  geometry::Pose T_base_part = geometry::Pose::Identity();
  geometry::Pose T_flange_tcp = geometry::Pose::Identity();
  /// True when the robot with its torch at q touches nothing (empty: no collision check).
  std::function<bool(const kinematics::JointVector&)> collisionFree;
  /// What touches at q ("link_6 - workpiece"); asked once per cell found colliding (optional).
  std::function<std::string(const kinematics::JointVector&)> contactAt;
  double singularityBound = 0.0872664625997165;  ///< [rad] |q5| below this is singular (5 deg)
  /// Leave the collision check to optimiseRotationLazy (RotationOptimiser.hpp), which checks
  /// only where the optimal path goes: cells are then Reachable on IK and limits alone, their
  /// solutions marked unchecked. For a map to show, keep false: every solution checked.
  bool deferCollisions = false;
};

struct RotationMap {
  std::vector<double> rotations;  ///< [rad] the columns
  int pointCount = 0;             ///< the rows: the path's points
  std::vector<MapCell> cells;     ///< row-major: cells[point * rotations.size() + rotation]
  [[nodiscard]] const MapCell& at(int point, int rotation) const {
    return cells[static_cast<std::size_t>(point) * rotations.size() + static_cast<std::size_t>(rotation)];
  }
  [[nodiscard]] MapCell& at(int point, int rotation) {
    return cells[static_cast<std::size_t>(point) * rotations.size() + static_cast<std::size_t>(rotation)];
  }
  [[nodiscard]] int rotationCount() const { return static_cast<int>(rotations.size()); }
};

/// @brief The map of `path` (progress per point; cancelled: the rows done so far, the rest
/// Unreachable, and progress.cancelled() is true).
[[nodiscard]] RotationMap computeRotationMap(const WeldPath& path, const ReachContext& context,
                                             const RotationSampling& sampling = {},
                                             const Progress& progress = Progress::none());

}  // namespace weldcell::weld
