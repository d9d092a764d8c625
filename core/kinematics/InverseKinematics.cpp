#include "kinematics/InverseKinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "kinematics/Jacobian.hpp"
#include "kinematics/OpwKinematics.hpp"

namespace weldcell::kinematics {

namespace {
constexpr double kTwoPi = 2.0 * units::kPi;
/// At most this many turns per joint (the ones nearest the reference when limits allow more).
constexpr double kMaxTurns = 3.0;

IkResult fail(IkStatus s, std::string message) {
  IkResult r;
  r.status = s;
  r.message = std::move(message);
  return r;
}

/// Appends q with every +-2pi turn of revolute joints that fits in the limits (at most
/// kMaxTurns per joint; continuous joints: the turn nearest `near`), values clamped into the limits.
void expandTurns(const RobotModel& m, const JointVector& q, const JointVector* near, const IkOptions& o,
                 std::vector<JointVector>& out) {
  const int n = m.dof();
  struct Choices {
    std::array<double, 3> v{};
    std::size_t n = 0;
    void push_back(double x) { v[n++] = x; }
    [[nodiscard]] bool empty() const { return n == 0; }
    [[nodiscard]] std::size_t size() const { return n; }
    double operator[](std::size_t i) const { return v[i]; }
  };
  static_assert(kMaxTurns <= 3.0);
  std::vector<Choices> choices(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto& l = m.limits(i);
    const Joint& j = m.joints[static_cast<std::size_t>(m.activeJoints[static_cast<std::size_t>(i)])];
    auto& c = choices[static_cast<std::size_t>(i)];
    if (j.type == Joint::Type::Continuous) {
      const double ref = near ? (*near)[i] : 0.0;
      c.push_back(q[i] + kTwoPi * std::round((ref - q[i]) / kTwoPi));
      continue;
    }
    if (j.type == Joint::Type::Revolute && o.includeTurns) {
      const double lo = l.lower - o.limitTolerance, hi = l.upper + o.limitTolerance;
      double k0 = std::ceil((lo - q[i]) / kTwoPi), k1 = std::floor((hi - q[i]) / kTwoPi);
      if (k1 - k0 >= kMaxTurns) {  // very wide limits: the kMaxTurns turns nearest the reference
        const double ref = near ? (*near)[i] : 0.0;
        const double kc = std::clamp(std::round((ref - q[i]) / kTwoPi), k0, k1);
        k0 = std::clamp(kc - 1.0, k0, k1 - (kMaxTurns - 1));
        k1 = k0 + (kMaxTurns - 1);
      }
      for (double k = k0; k <= k1; k += 1.0) c.push_back(std::clamp(q[i] + kTwoPi * k, l.lower, l.upper));
    } else if (q[i] >= l.lower - o.limitTolerance && q[i] <= l.upper + o.limitTolerance) {
      c.push_back(std::clamp(q[i], l.lower, l.upper));
    }
    if (c.empty()) return;
  }
  std::vector<std::size_t> idx(static_cast<std::size_t>(n), 0);
  std::size_t total = 1;
  for (const auto& c : choices) total *= c.size();
  out.reserve(out.size() + total);
  JointVector v(n);
  for (;;) {
    for (int i = 0; i < n; ++i) v[i] = choices[static_cast<std::size_t>(i)][idx[static_cast<std::size_t>(i)]];
    out.push_back(v);
    int i = n - 1;
    for (; i >= 0; --i) {
      auto& k = idx[static_cast<std::size_t>(i)];
      if (++k < choices[static_cast<std::size_t>(i)].size()) break;
      k = 0;
    }
    if (i < 0) break;
  }
}

void finish(const RobotModel& m, std::vector<JointVector>& raw, const JointVector* near, const IkOptions& o,
            IkResult& r) {
  std::vector<JointVector> all;
  all.reserve(raw.size() * 4);
  for (const auto& q : raw) expandTurns(m, q, near, o, all);
  JointVector ref = near ? *near : JointVector(0.5 * (m.lowerLimits() + m.upperLimits()));
  for (int i = 0; i < ref.size(); ++i)
    if (!std::isfinite(ref[i]) || std::abs(ref[i]) > 1e6) ref[i] = 0.0;
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) order.emplace_back(jointDistance(all[i], ref, o.weights), i);
  std::sort(order.begin(), order.end());
  r.solutions.reserve(order.size());
  for (const auto& [d, i] : order) {
    bool dup = false;
    for (const auto& s : r.solutions)
      if ((s - all[i]).cwiseAbs().maxCoeff() < o.duplicateTolerance) {
        dup = true;
        break;
      }
    if (!dup) r.solutions.push_back(std::move(all[i]));
  }
}

IkResult solveOpw(const RobotModel& m, const Pose& T, const JointVector* near, const IkOptions& o) {
  const OpwParameters& p = *m.opw;
  OpwJoints nearArr{};
  if (near)
    for (std::size_t i = 0; i < 6; ++i) nearArr[i] = (*near)[static_cast<Eigen::Index>(i)];
  const OpwSolutions s = opwInverse(p, T, near ? &nearArr : nullptr);
  if (s.count == 0) return fail(IkStatus::Unreachable, "the pose is out of reach");
  std::vector<JointVector> raw;
  raw.reserve(static_cast<std::size_t>(s.count));
  for (int i = 0; i < s.count; ++i) {
    JointVector q = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(s.q[static_cast<std::size_t>(i)].data());
    if (p.modelResidual > 1e-12) {  // the chain is OPW only approximately: polish on the chain
      DlsOptions d = o.dls;
      d.maxIterations = 10;
      d.clampToLimits = false;
      const DlsResult polished = solveDls(m, T, q, d);
      if (!polished.converged) continue;
      q = polished.q;
    }
    raw.push_back(std::move(q));
  }
  IkResult r;
  finish(m, raw, near, o, r);
  const bool singular = s.wristSingular || s.shoulderSingular;
  if (r.solutions.empty()) {
    r.status = IkStatus::OutOfLimits;
    r.message = std::to_string(s.count) + " solution(s) exist, none within the joint limits";
  } else if (singular) {
    r.status = IkStatus::Singular;
    r.message = s.wristSingular ? "wrist singularity (axis 5 at 0): axes 4 and 6 share one rotation; a representative is returned"
                                : "shoulder singularity (wrist centre on axis 1): axis 1 is free; a representative is returned";
  } else {
    r.status = IkStatus::Ok;
  }
  return r;
}

IkResult solveNumerical(const RobotModel& m, const Pose& T, const JointVector* near, const IkOptions& o, int link) {
  std::vector<JointVector> seeds;
  const JointVector lo = m.lowerLimits(), hi = m.upperLimits();
  if (near) seeds.push_back(*near);
  JointVector mid = 0.5 * (lo + hi);
  for (int i = 0; i < mid.size(); ++i)
    if (!std::isfinite(mid[i]) || hi[i] - lo[i] > 1e6) mid[i] = 0.0;
  seeds.push_back(mid);
  std::mt19937_64 rng(o.dlsSeed);
  for (int k = 0; k < o.dlsRestarts; ++k) {
    JointVector s(m.dof());
    for (int i = 0; i < m.dof(); ++i) {
      std::uniform_real_distribution<double> d(std::max(lo[i], -units::kPi), std::min(hi[i], units::kPi));
      s[i] = d(rng);
    }
    seeds.push_back(s);
  }
  std::vector<JointVector> raw;
  double bestPos = 1e300;
  for (const auto& s : seeds) {
    const DlsResult d = solveDls(m, T, s, o.dls, link);
    if (d.converged) raw.push_back(d.q);
    bestPos = std::min(bestPos, d.positionError);
  }
  if (raw.empty())
    return fail(IkStatus::NotConverged, "the numerical solver found no solution from " + std::to_string(seeds.size()) +
                                            " seeds (closest: " + std::to_string(bestPos) + " m); the pose may be out of reach");
  IkOptions oo = o;
  oo.duplicateTolerance = std::max(o.duplicateTolerance, 1e-6);
  IkResult r;
  finish(m, raw, near, oo, r);
  r.status = IkStatus::Ok;
  if (!r.solutions.empty() && inverseConditionNumber(geometricJacobian(m, r.solutions.front(), link)) < 1e-6) {
    r.status = IkStatus::Singular;
    r.message = "the pose is at a singularity of the chain";
  }
  if (r.solutions.empty()) return fail(IkStatus::OutOfLimits, "no solution within the joint limits");
  return r;
}

}  // namespace

std::string_view toString(IkStatus s) {
  switch (s) {
    case IkStatus::Ok: return "ok";
    case IkStatus::Singular: return "singular";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::OutOfLimits: return "out of limits";
    case IkStatus::NotConverged: return "not converged";
    case IkStatus::InvalidInput: return "invalid input";
  }
  return "unknown";
}

double jointDistance(const JointVector& a, const JointVector& b, const Eigen::VectorXd& w) {
  if (w.size() == a.size()) return std::sqrt((w.array() * (a - b).array().square()).sum());
  return (a - b).norm();
}

IkResult solveIk(const RobotModel& m, const Pose& T_base_link, const JointVector* near, const IkOptions& o) {
  if (m.dof() == 0) return fail(IkStatus::InvalidInput, "robot '" + m.name + "' has no movable joint");
  if (!T_base_link.matrix().allFinite()) return fail(IkStatus::InvalidInput, "the target pose is not finite");
  if (near && (near->size() != m.dof() || !near->allFinite()))
    return fail(IkStatus::InvalidInput, "the reference configuration needs " + std::to_string(m.dof()) + " finite values");
  if (o.weights.size() != 0 && o.weights.size() != m.dof())
    return fail(IkStatus::InvalidInput, "the joint weights need " + std::to_string(m.dof()) + " values");
  const int link = o.link < 0 ? m.tipLink : o.link;
  if (link >= static_cast<int>(m.links.size())) return fail(IkStatus::InvalidInput, "link index out of range");
  // links rigidly behind the last movable joint map to the tip by a constant transform
  const int lastMoving = m.joints[static_cast<std::size_t>(m.activeJoints.back())].childLink;
  const bool behindLast = m.chainAncestor(link) >= lastMoving;
  const bool useOpw = o.solver == IkSolverKind::Opw || (o.solver == IkSolverKind::Auto && m.opw.has_value());
  if (useOpw) {
    if (!m.opw) return fail(IkStatus::InvalidInput, "robot '" + m.name + "' is not an OPW arm: use the numerical solver");
    if (!behindLast)
      return fail(IkStatus::InvalidInput, "link '" + m.links[static_cast<std::size_t>(link)].name +
                                              "' is not behind the last joint: the analytic solver needs the full chain");
    Pose T_base_tip = T_base_link;
    if (link != m.tipLink) {
      const JointVector z = JointVector::Zero(m.dof());
      T_base_tip = T_base_link * (forwardKinematics(m, z, m.tipLink).inverse() * forwardKinematics(m, z, link)).inverse();
    }
    return solveOpw(m, T_base_tip, near, o);
  }
  return solveNumerical(m, T_base_link, near, o, link);
}

}  // namespace weldcell::kinematics
