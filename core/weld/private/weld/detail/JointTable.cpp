#include "weld/detail/JointTable.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Units.hpp"

namespace weldcell::weld::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double wrapToPi(double a) {
  // the differences of two angles in (-pi, pi] (the DP's inner loop): one turn at most
  if (a > units::kPi && a <= 3.0 * units::kPi) return a - 2.0 * units::kPi;
  if (a <= -units::kPi && a > -3.0 * units::kPi) return a + 2.0 * units::kPi;
  if (a > -units::kPi && a <= units::kPi) return a;
  const double w = std::remainder(a, 2.0 * units::kPi);
  return w <= -units::kPi ? w + 2.0 * units::kPi : w;
}

JointTable::JointTable(const kinematics::RobotModel& robot, const OptimiserSettings& s) : dof(robot.dof()) {
  const int n = dof;
  lower = Eigen::VectorXd::Constant(n, -kInf);
  upper = Eigen::VectorXd::Constant(n, kInf);
  weights = Eigen::VectorXd::Ones(n);
  turns.assign(static_cast<std::size_t>(n), false);
  for (int k = 0; k < n; ++k) {
    if (k < static_cast<int>(s.jointWeights.size())) weights[k] = s.jointWeights[static_cast<std::size_t>(k)];
    lower[k] = robot.limits(k).lower;
    upper[k] = robot.limits(k).upper;
    turns[static_cast<std::size_t>(k)] = upper[k] - lower[k] > 2.0 * units::kPi + 1e-9;
  }
}

Eigen::VectorXd JointTable::step(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  Eigen::VectorXd d = q1 - q0;
  for (int k = 0; k < dof; ++k)
    if (turns[static_cast<std::size_t>(k)]) d[k] = wrapToPi(d[k]);
  return d;
}

double JointTable::stepCost(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double maxStep) const {
  double sum = 0.0;
  for (int k = 0; k < dof; ++k) {
    double d = q1[k] - q0[k];
    if (turns[static_cast<std::size_t>(k)]) d = wrapToPi(d);
    if (std::abs(d) > maxStep) return kInf;
    sum += weights[k] * d * d;
  }
  return std::sqrt(sum);
}

double JointTable::penalty(const Eigen::VectorXd& q, const OptimiserSettings& s) const {
  double p = 0.0;
  for (int k = 0; k < dof; ++k) {
    if (turns[static_cast<std::size_t>(k)] || !std::isfinite(lower[k])) continue;
    const double margin = std::min(q[k] - lower[k], upper[k] - q[k]);
    const double x = std::max(0.0, 1.0 - margin / s.limitMargin);
    p += s.limitWeight * x * x;
  }
  if (dof >= 5) {
    const double x = std::max(0.0, 1.0 - std::abs(q[4]) / s.singularityMargin);
    p += s.singularityWeight * x * x;
  }
  return p;
}

bool unwrapPiece(WeldPiece& piece, const JointTable& joints, const std::optional<kinematics::JointVector>& near) {
  for (int k = 0; k < joints.dof; ++k) {
    if (!joints.turns[static_cast<std::size_t>(k)]) continue;
    std::vector<double> u(piece.q.size());
    u[0] = piece.q[0][k];
    for (std::size_t p = 1; p < piece.q.size(); ++p) u[p] = u[p - 1] + wrapToPi(piece.q[p][k] - piece.q[p - 1][k]);
    const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
    const double tMin = std::ceil((joints.lower[k] - *lo) / (2.0 * units::kPi));
    const double tMax = std::floor((joints.upper[k] - *hi) / (2.0 * units::kPi));
    if (tMin > tMax) return false;
    double best = tMin, bestScore = -kInf;
    for (double t = tMin; t <= tMax; t += 1.0) {
      const double margin = std::min(*lo + 2.0 * units::kPi * t - joints.lower[k], joints.upper[k] - (*hi + 2.0 * units::kPi * t));
      const double nearness = near ? -std::abs(u[0] + 2.0 * units::kPi * t - (*near)[k]) : 0.0;
      const double score = std::min(margin, units::kPi) + 1e-3 * nearness;
      if (score > bestScore) {
        bestScore = score;
        best = t;
      }
    }
    for (std::size_t p = 0; p < piece.q.size(); ++p) piece.q[p][k] = u[p] + 2.0 * units::kPi * best;
  }
  return true;
}

double pieceCost(const WeldPiece& piece, const JointTable& joints, const OptimiserSettings& s) {
  double cost = 0.0;
  for (std::size_t k = 1; k < piece.q.size(); ++k)
    cost += std::sqrt((joints.weights.array() * joints.step(piece.q[k - 1], piece.q[k]).array().square()).sum());
  for (const auto& q : piece.q) cost += joints.penalty(q, s);
  return cost;
}

}  // namespace weldcell::weld::detail
