#include "planning/TrajectoryCheck.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::planning {

const char* toString(CheckIssue::Kind k) {
  switch (k) {
    case CheckIssue::Kind::Format: return "format";
    case CheckIssue::Kind::Start: return "start";
    case CheckIssue::Kind::PositionLimit: return "position_limit";
    case CheckIssue::Kind::Velocity: return "velocity";
    case CheckIssue::Kind::Acceleration: return "acceleration";
    case CheckIssue::Kind::Collision: return "collision";
  }
  return "?";
}

std::string CheckReport::summary() const {
  std::ostringstream s;
  if (passed) {
    s << "passed (" << statesChecked << " states checked)";
    return s.str();
  }
  if (issues.empty()) return "failed";
  const CheckIssue* first = &issues.front();
  for (const auto& i : issues)
    if (i.t < first->t) first = &i;
  s << "t = " << first->t << " s: " << first->message;
  return s.str();
}

namespace {

class Checker {
 public:
  Checker(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp, const CheckSettings& s,
          CheckReport& report)
      : world_(world), tcp_(T_flange_tcp), s_(s), r_(report), model_(world.robot()) {}

  void issue(CheckIssue::Kind kind, double t, const std::string& msg) {
    for (const auto& i : r_.issues)
      if (i.kind == kind) return;  // keep the first of each kind
    r_.issues.push_back({kind, t, msg});
  }

  std::string jointName(Eigen::Index i) const { return names_[static_cast<std::size_t>(i)]; }

  void limits(double t, const JointVector& q, const JointVector& qd) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const auto& l = model_.limits(static_cast<int>(i));
      if (!std::isfinite(q[i]) || q[i] < l.lower - s_.limitTolerance || q[i] > l.upper + s_.limitTolerance) {
        std::ostringstream m;
        m << "joint '" << jointName(i) << "' = " << units::radToDeg(q[i]) << " deg outside ["
          << units::radToDeg(l.lower) << ", " << units::radToDeg(l.upper) << "] deg";
        issue(CheckIssue::Kind::PositionLimit, t, m.str());
      }
      if (qd.size() == q.size() && std::abs(qd[i]) > l.velocity * (1 + s_.rateTolerance) + 1e-12) {
        std::ostringstream m;
        m << "joint '" << jointName(i) << "' velocity " << units::radToDeg(std::abs(qd[i])) << " deg/s exceeds "
          << units::radToDeg(l.velocity) << " deg/s";
        issue(CheckIssue::Kind::Velocity, t, m.str());
      }
    }
  }

  void rates(double t, double dt, const TrajectoryPoint& a, const TrajectoryPoint& b) {
    for (Eigen::Index i = 0; i < a.q.size(); ++i) {
      const auto& l = model_.limits(static_cast<int>(i));
      const double vAvg = std::abs(b.q[i] - a.q[i]) / dt;
      if (vAvg > l.velocity * (1 + s_.rateTolerance) + 1e-9) {
        std::ostringstream m;
        m << "joint '" << jointName(i) << "' moves " << units::radToDeg(vAvg) << " deg/s between samples, limit "
          << units::radToDeg(l.velocity) << " deg/s";
        issue(CheckIssue::Kind::Velocity, t, m.str());
      }
      if (a.qd.size() == a.q.size() && b.qd.size() == a.q.size()) {
        const double acc = std::abs(b.qd[i] - a.qd[i]) / dt;
        if (acc > l.acceleration * (1 + s_.rateTolerance) + 1e-9) {
          std::ostringstream m;
          m << "joint '" << jointName(i) << "' acceleration " << units::radToDeg(acc) << " deg/s^2 exceeds "
            << units::radToDeg(l.acceleration) << " deg/s^2";
          issue(CheckIssue::Kind::Acceleration, t, m.str());
        }
      }
    }
  }

  bool collisionFree(double t, const JointVector& q) {
    ++r_.statesChecked;
    if (const auto hit = world_.firstCollision(q)) {
      issue(CheckIssue::Kind::Collision, t, "collision " + hit->first + "-" + hit->second);
      return false;
    }
    return true;
  }

  Eigen::Vector3d tcp(const JointVector& q) const { return (kinematics::forwardKinematics(model_, q) * tcp_).translation(); }

  /// Interpolated states between a and b, each step within both bounds.
  void sweep(const TrajectoryPoint& a, const TrajectoryPoint& b) {
    const JointVector d = b.q - a.q;
    const double steps = std::ceil(d.cwiseAbs().maxCoeff() / s_.maxJointStep);
    if (!(steps <= s_.maxStatesPerInterval)) {  // also NaN
      issue(CheckIssue::Kind::Format, b.t, "the joints jump too far between samples to check densely");
      return;
    }
    int n = std::max(1, static_cast<int>(steps));
    for (int attempt = 0; attempt < 12; ++attempt) {
      Eigen::Vector3d prev = tcp(a.q);
      double worst = 0.0;
      std::vector<JointVector> qs;
      qs.reserve(static_cast<std::size_t>(n));
      for (int k = 1; k <= n; ++k) {
        qs.push_back(a.q + (static_cast<double>(k) / n) * d);
        const Eigen::Vector3d p = tcp(qs.back());
        worst = std::max(worst, (p - prev).norm());
        prev = p;
      }
      if (worst > s_.maxTcpStep && attempt + 1 < 12) {
        const double more = std::ceil(n * worst / s_.maxTcpStep * 1.05);
        if (!(more <= s_.maxStatesPerInterval)) {
          issue(CheckIssue::Kind::Format, b.t, "the TCP moves too far between samples to check densely");
          return;
        }
        n = static_cast<int>(more);
        continue;
      }
      if (worst > s_.maxTcpStep) {
        std::ostringstream m;
        m << "TCP step " << worst * 1e3 << " mm exceeds " << s_.maxTcpStep * 1e3 << " mm after refinement";
        issue(CheckIssue::Kind::Format, b.t, m.str());
      }
      r_.maxTcpStep = std::max(r_.maxTcpStep, worst);
      r_.maxJointStep = std::max(r_.maxJointStep, d.cwiseAbs().maxCoeff() / n);
      for (int k = 0; k < n; ++k) {
        const double t = a.t + (b.t - a.t) * (k + 1) / n;
        if (!collisionFree(t, qs[static_cast<std::size_t>(k)])) return;
      }
      return;
    }
  }

  void run(const Trajectory& traj) {
    names_ = model_.activeJointNames();
    const auto dof = static_cast<Eigen::Index>(model_.dof());
    if (traj.points.empty()) {
      issue(CheckIssue::Kind::Format, 0.0, "the trajectory has no points");
      return;
    }
    for (std::size_t k = 0; k < traj.points.size(); ++k) {
      const auto& p = traj.points[k];
      if (p.q.size() != dof || (p.qd.size() != 0 && p.qd.size() != dof)) {
        issue(CheckIssue::Kind::Format, p.t, "point " + std::to_string(k) + " has " + std::to_string(p.q.size()) +
                                                  " joint values, the robot has " + std::to_string(dof));
        return;
      }
      if (!p.q.allFinite() || (p.qd.size() != 0 && !p.qd.allFinite()) || !std::isfinite(p.t)) {
        issue(CheckIssue::Kind::Format, 0.0, "point " + std::to_string(k) + " has a value that is not finite");
        return;
      }
      if (k > 0 && !(p.t > traj.points[k - 1].t)) {
        issue(CheckIssue::Kind::Format, p.t, "time does not increase at point " + std::to_string(k));
        return;
      }
    }
    if (s_.expectedStart) {
      const JointVector& want = *s_.expectedStart;
      const JointVector& q0 = traj.points.front().q;
      if (want.size() != q0.size()) {
        issue(CheckIssue::Kind::Start, q0.size() ? traj.points.front().t : 0.0,
              "the previous segment ends with " + std::to_string(want.size()) + " joint values, this one starts with " +
                  std::to_string(q0.size()));
      } else if (Eigen::Index i = 0; (q0 - want).cwiseAbs().maxCoeff(&i) > s_.startTolerance) {
        std::ostringstream m;
        m << "the start differs from the previous segment's end: joint '" << jointName(i) << "' "
          << units::radToDeg(q0[i]) << " deg, previous end " << units::radToDeg(want[i]) << " deg";
        issue(CheckIssue::Kind::Start, traj.points.front().t, m.str());
      }
    }
    limits(traj.points.front().t, traj.points.front().q, traj.points.front().qd);
    bool colliding = !collisionFree(traj.points.front().t, traj.points.front().q);
    for (std::size_t k = 1; k < traj.points.size(); ++k) {
      const auto& a = traj.points[k - 1];
      const auto& b = traj.points[k];
      limits(b.t, b.q, b.qd);
      rates(b.t, b.t - a.t, a, b);
      if (!colliding) {
        const auto before = r_.issues.size();
        sweep(a, b);
        colliding = r_.issues.size() != before && r_.issues.back().kind == CheckIssue::Kind::Collision;
      }
    }
  }

 private:
  const collision::CollisionWorld& world_;
  geometry::Pose tcp_;
  CheckSettings s_;
  CheckReport& r_;
  const kinematics::RobotModel& model_;
  std::vector<std::string> names_;
};

}  // namespace

CheckReport checkTrajectory(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                            const Trajectory& trajectory, const CheckSettings& settings) {
  CheckReport report;
  collision::CollisionWorld local = world;  // queries move cached objects: keep the caller's world untouched
  Checker(local, T_flange_tcp, settings, report).run(trajectory);
  std::sort(report.issues.begin(), report.issues.end(), [](const CheckIssue& a, const CheckIssue& b) { return a.t < b.t; });
  report.passed = report.issues.empty();
  return report;
}

}  // namespace weldcell::planning
