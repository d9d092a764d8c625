#include "planning/CheckSpans.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::planning {
namespace {

using Kind = CheckIssue::Kind;

class SpanCollector {
 public:
  void mark(Kind kind, double t0, double t1, const std::string& message) {
    for (auto& s : spans_)
      if (s.kind == kind && t0 <= s.t1 + 1e-12) {
        if (t1 > s.t1) s.t1 = t1;
        if (t0 < s.t0) s.t0 = t0;
        return;
      }
    spans_.push_back({kind, t0, t1, message});
  }
  std::vector<CheckSpan> take() {
    std::sort(spans_.begin(), spans_.end(), [](const CheckSpan& a, const CheckSpan& b) {
      return a.t0 < b.t0 || (a.t0 == b.t0 && a.kind < b.kind);
    });
    return std::move(spans_);
  }

 private:
  std::vector<CheckSpan> spans_;  // spans are appended in time order per kind: merging looks at the last ones
};

struct SweepFailure {
  Kind kind;
  std::string message;
};

/// The first collision among states interpolated from a to b (a excluded) within both step
/// bounds (a Format failure when that would take more than maxStatesPerInterval states), or nothing.
std::optional<SweepFailure> sweepCollision(const collision::CollisionWorld& world, const kinematics::RobotModel& robot,
                           const geometry::Pose& T_flange_tcp, const JointVector& a, const JointVector& b,
                           const CheckSettings& s) {
  const JointVector d = b - a;
  // Eigen::Vector3d, not auto: translation() of the temporary pose would dangle
  auto tcp = [&](const JointVector& q) -> Eigen::Vector3d {
    return (kinematics::forwardKinematics(robot, q) * T_flange_tcp).translation();
  };
  const double steps = std::ceil(d.cwiseAbs().maxCoeff() / s.maxJointStep);
  if (!(steps <= s.maxStatesPerInterval)) return SweepFailure{Kind::Format, "the joints jump too far between samples to check densely"};
  int n = std::max(1, static_cast<int>(steps));
  std::vector<JointVector> qs;
  for (int attempt = 0; attempt < 12; ++attempt) {
    qs.clear();
    Eigen::Vector3d prev = tcp(a);
    double worst = 0.0;
    for (int k = 1; k <= n; ++k) {
      qs.push_back(a + (static_cast<double>(k) / n) * d);
      const Eigen::Vector3d p = tcp(qs.back());
      worst = std::max(worst, (p - prev).norm());
      prev = p;
    }
    if (worst <= s.maxTcpStep) break;
    const double more = std::ceil(n * worst / s.maxTcpStep * 1.05);
    if (!(more <= s.maxStatesPerInterval)) return SweepFailure{Kind::Format, "the TCP moves too far between samples to check densely"};
    n = static_cast<int>(more);
  }
  for (const auto& q : qs)
    if (const auto hit = world.firstCollision(q))
      return SweepFailure{Kind::Collision, "collision " + hit->first + "-" + hit->second};
  return std::nullopt;
}

}  // namespace

std::vector<CheckSpan> failingSpans(const collision::CollisionWorld& worldIn, const geometry::Pose& T_flange_tcp,
                                    const Trajectory& traj, const CheckSettings& s) {
  collision::CollisionWorld world = worldIn;  // queries move cached objects
  const auto& robot = world.robot();
  const auto dof = static_cast<Eigen::Index>(robot.dof());
  const auto names = robot.activeJointNames();
  SpanCollector out;
  if (traj.points.empty()) return {};
  for (std::size_t k = 0; k < traj.points.size(); ++k) {
    const auto& p = traj.points[k];
    const bool badSize = p.q.size() != dof || (p.qd.size() != 0 && p.qd.size() != dof);
    if (badSize || (k > 0 && !(p.t > traj.points[k - 1].t))) {
      out.mark(Kind::Format, traj.points.front().t, traj.points.back().t,
               "point " + std::to_string(k) + (badSize ? ": wrong number of joint values" : ": time does not increase"));
      return out.take();
    }
  }
  auto limitMessage = [&](Eigen::Index i, const char* what, double value, double limit, const char* unit) {
    std::ostringstream m;
    m << "joint '" << names[static_cast<std::size_t>(i)] << "' " << what << ' ' << value << ' ' << unit << ", limit "
      << limit << ' ' << unit;
    return m.str();
  };
  auto checkSample = [&](double t0, double t1, const TrajectoryPoint& p) {
    for (Eigen::Index i = 0; i < dof; ++i) {
      const auto& l = robot.limits(static_cast<int>(i));
      if (!std::isfinite(p.q[i]) || p.q[i] < l.lower - s.limitTolerance || p.q[i] > l.upper + s.limitTolerance)
        out.mark(Kind::PositionLimit, t0, t1,
                 limitMessage(i, "at", units::radToDeg(p.q[i]), units::radToDeg(p.q[i] < l.lower ? l.lower : l.upper), "deg"));
      if (p.qd.size() == dof && std::abs(p.qd[i]) > l.velocity * (1 + s.rateTolerance) + 1e-12)
        out.mark(Kind::Velocity, t0, t1,
                 limitMessage(i, "velocity", units::radToDeg(std::abs(p.qd[i])), units::radToDeg(l.velocity), "deg/s"));
    }
  };
  const auto& first = traj.points.front();
  checkSample(first.t, first.t, first);
  bool colliding = false;
  if (const auto hit = world.firstCollision(first.q)) {
    out.mark(Kind::Collision, first.t, first.t, "collision " + hit->first + "-" + hit->second);
    colliding = true;
  }
  for (std::size_t k = 1; k < traj.points.size(); ++k) {
    const auto& a = traj.points[k - 1];
    const auto& b = traj.points[k];
    const double dt = b.t - a.t;
    checkSample(a.t, b.t, b);
    for (Eigen::Index i = 0; i < dof; ++i) {
      const auto& l = robot.limits(static_cast<int>(i));
      const double vAvg = std::abs(b.q[i] - a.q[i]) / dt;
      if (vAvg > l.velocity * (1 + s.rateTolerance) + 1e-9)
        out.mark(Kind::Velocity, a.t, b.t, limitMessage(i, "moves", units::radToDeg(vAvg), units::radToDeg(l.velocity), "deg/s"));
      if (a.qd.size() == dof && b.qd.size() == dof) {
        const double acc = std::abs(b.qd[i] - a.qd[i]) / dt;
        if (acc > l.acceleration * (1 + s.rateTolerance) + 1e-9)
          out.mark(Kind::Acceleration, a.t, b.t,
                   limitMessage(i, "acceleration", units::radToDeg(acc), units::radToDeg(l.acceleration), "deg/s^2"));
      }
    }
    // Free so far: sweep densely to find where a collision starts. Inside a collision only the
    // samples are queried to find where it ends (queries in deep contact are the slow ones).
    if (!colliding) {
      if (auto failure = sweepCollision(world, robot, T_flange_tcp, a.q, b.q, s)) {
        out.mark(failure->kind, a.t, b.t, failure->message);
        colliding = failure->kind == Kind::Collision;
      }
    } else if (const auto hit = world.firstCollision(b.q)) {
      out.mark(Kind::Collision, a.t, b.t, "collision " + hit->first + "-" + hit->second);
    } else {
      colliding = false;
    }
  }
  return out.take();
}

}  // namespace weldcell::planning
