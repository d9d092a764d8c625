#pragma once
/// @file
/// @brief The paper's state costs (eq. 3, 4) and their integral cost along a joint-space
/// path (eq. 2): IC = (L / n) sum c(pi(k)) -> integral of c ds, L the joint-space length.

#include <Eigen/Geometry>
#include <memory>
#include <utility>
#include <vector>

#include "common/Units.hpp"
#include "kinematics/RobotModel.hpp"
#include "planning/PlanningTypes.hpp"

namespace weldcell::planning {

/// @brief c_orient between unit quaternions: min(||a - b||, ||a + b||) (eq. 4), in [0, sqrt 2].
[[nodiscard]] double orientationCost(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// @brief TCP state costs of configurations against a target TCP pose (robot base frame).
class TcpCostModel {
 public:
  TcpCostModel(std::shared_ptr<const kinematics::RobotModel> robot, const geometry::Pose& T_flange_tcp,
               const geometry::Pose& T_base_target);
  /// @brief Target = the TCP pose at goal configuration q_goal.
  static TcpCostModel forGoal(std::shared_ptr<const kinematics::RobotModel> robot, const geometry::Pose& T_flange_tcp,
                              const JointVector& q_goal);

  [[nodiscard]] geometry::Pose tcpPose(const JointVector& q) const;  ///< T_base_tcp
  [[nodiscard]] double cPos(const JointVector& q) const;     ///< ||X_k - X_target|| [m] (eq. 3)
  [[nodiscard]] double cOrient(const JointVector& q) const;  ///< eq. 4
  /// @brief Both costs from one forward-kinematics evaluation: {c_pos, c_orient}.
  [[nodiscard]] std::pair<double, double> costs(const JointVector& q) const { return costsOfPose(tcpPose(q)); }
  /// @brief {c_pos, c_orient} of a TCP pose T_base_tcp.
  [[nodiscard]] std::pair<double, double> costsOfPose(const geometry::Pose& T) const;
  /// @brief The state cost of an objective (0 for Length; Weighted: w_pos c_pos + w_orient c_orient).
  [[nodiscard]] double stateCost(ObjectiveType objective, const JointVector& q, const CostWeights& weights = {}) const;
  [[nodiscard]] const kinematics::RobotModel& robot() const { return *robot_; }
  [[nodiscard]] const geometry::Pose& T_flange_tcp() const { return T_flange_tcp_; }

 private:
  std::shared_ptr<const kinematics::RobotModel> robot_;
  geometry::Pose T_flange_tcp_;
  Eigen::Vector3d targetPosition_;
  Eigen::Quaterniond targetOrientation_;
};

/// @brief Lengths and integral costs of a piecewise-linear joint path.
struct PathMetrics {
  double jointLength = 0.0;  ///< [rad], Euclidean in joint space (OMPL's distance)
  double tcpLength = 0.0;    ///< [m], TCP polyline at the resolution
  double icPos = 0.0;        ///< integral of c_pos ds [m rad]
  double icOrient = 0.0;     ///< integral of c_orient ds [rad]
};

/// @brief Trapezoid rule on each segment split into steps of at most `resolution` [rad].
[[nodiscard]] PathMetrics measurePath(const TcpCostModel& cost, const std::vector<JointVector>& path,
                                      double resolution = units::degToRad(0.5));

}  // namespace weldcell::planning
