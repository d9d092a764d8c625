#include "planning/TcpCost.hpp"

#include <cmath>

#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::planning {

double orientationCost(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

TcpCostModel::TcpCostModel(std::shared_ptr<const kinematics::RobotModel> robot, const geometry::Pose& T_flange_tcp,
                           const geometry::Pose& T_base_target)
    : robot_(std::move(robot)), T_flange_tcp_(T_flange_tcp), targetPosition_(T_base_target.translation()),
      targetOrientation_(Eigen::Quaterniond(T_base_target.linear()).normalized()) {}

TcpCostModel TcpCostModel::forGoal(std::shared_ptr<const kinematics::RobotModel> robot,
                                   const geometry::Pose& T_flange_tcp, const JointVector& q_goal) {
  const geometry::Pose T = kinematics::forwardKinematics(*robot, q_goal) * T_flange_tcp;
  return {std::move(robot), T_flange_tcp, T};
}

geometry::Pose TcpCostModel::tcpPose(const JointVector& q) const {
  return kinematics::forwardKinematics(*robot_, q) * T_flange_tcp_;
}

double TcpCostModel::cPos(const JointVector& q) const { return (tcpPose(q).translation() - targetPosition_).norm(); }

double TcpCostModel::cOrient(const JointVector& q) const {
  return orientationCost(Eigen::Quaterniond(tcpPose(q).linear()).normalized(), targetOrientation_);
}

std::pair<double, double> TcpCostModel::costsOfPose(const geometry::Pose& T) const {
  return {(T.translation() - targetPosition_).norm(),
          orientationCost(Eigen::Quaterniond(T.linear()).normalized(), targetOrientation_)};
}

double TcpCostModel::stateCost(ObjectiveType objective, const JointVector& q, const CostWeights& w) const {
  switch (objective) {
    case ObjectiveType::CPos: return cPos(q);
    case ObjectiveType::COrient: return cOrient(q);
    case ObjectiveType::Length: return 0.0;
    case ObjectiveType::Weighted: {
      const auto [p, o] = costs(q);
      return w.position * p + w.orientation * o;
    }
  }
  return 0.0;
}

PathMetrics measurePath(const TcpCostModel& cost, const std::vector<JointVector>& path, double resolution) {
  PathMetrics m;
  if (path.size() < 2) return m;
  geometry::Pose prev = cost.tcpPose(path.front());
  auto [prevPos, prevOri] = cost.costs(path.front());
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector d = path[s + 1] - path[s];
    const double len = d.norm();
    m.jointLength += len;
    const int n = std::max(1, static_cast<int>(std::ceil(len / resolution)));
    for (int k = 1; k <= n; ++k) {
      const JointVector q = path[s] + (static_cast<double>(k) / n) * d;
      const geometry::Pose T = cost.tcpPose(q);
      const auto [cp, co] = cost.costsOfPose(T);
      const double ds = len / n;
      m.icPos += 0.5 * (prevPos + cp) * ds;
      m.icOrient += 0.5 * (prevOri + co) * ds;
      m.tcpLength += (T.translation() - prev.translation()).norm();
      prev = T;
      prevPos = cp;
      prevOri = co;
    }
  }
  return m;
}

}  // namespace weldcell::planning
