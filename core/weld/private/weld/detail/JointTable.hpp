#pragma once
/// @file
/// @brief Internal (not a public header): the robot's joints as the rotation optimiser and the
/// rotation-curve follower see them — limits, motion weights, which joints turn (range > 2 pi),
/// the weighted joint step with the per-mm bound, the limit and singularity penalties, and the
/// choice of the turning joints' whole turns along a piece. One definition, so that a followed
/// curve and the optimiser weigh a joint path alike.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kinematics/RobotModel.hpp"
#include "weld/RotationOptimiser.hpp"

namespace weldcell::weld::detail {

/// @brief An angle difference wrapped into (-pi, pi].
[[nodiscard]] double wrapToPi(double a);

struct JointTable {
  int dof = 0;
  Eigen::VectorXd lower, upper, weights;
  std::vector<bool> turns;

  JointTable(const kinematics::RobotModel& robot, const OptimiserSettings& s);

  /// @brief q1 - q0, turning joints by their shortest way (the turn is chosen when unwrapping).
  [[nodiscard]] Eigen::VectorXd step(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
  /// @brief The weighted motion from q0 to q1 when no joint steps more than `maxStep` [rad],
  /// else infinity (no allocation: the DP's inner loop).
  [[nodiscard]] double stepCost(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double maxStep) const;
  /// @brief The limit-margin and wrist-singularity penalties at q [rad].
  [[nodiscard]] double penalty(const Eigen::VectorXd& q, const OptimiserSettings& s) const;
};

/// @brief Picks the whole turns of the turning joints so that the piece stays within the limits
/// with the largest margin (ties: nearest `near`). False when no choice fits.
[[nodiscard]] bool unwrapPiece(WeldPiece& piece, const JointTable& joints, const std::optional<kinematics::JointVector>& near);

/// @brief A piece's cost as the optimiser reports it: the weighted motion plus the penalties.
[[nodiscard]] double pieceCost(const WeldPiece& piece, const JointTable& joints, const OptimiserSettings& s);

}  // namespace weldcell::weld::detail
