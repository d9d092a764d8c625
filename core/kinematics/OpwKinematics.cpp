#include "kinematics/OpwKinematics.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::kinematics {

namespace {

using units::kPi;

double wrap(double a) {
  // (-pi, pi]; the angles here are atan2 results plus offsets, within a turn or two, where a
  // comparison beats std::remainder (an eighth of the rotation map's time)
  if (a > -kPi && a <= kPi) return a;
  if (a > kPi && a <= 3.0 * kPi) return a - 2.0 * kPi;
  if (a <= -kPi && a > -3.0 * kPi) return a + 2.0 * kPi;
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

Eigen::Matrix3d rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

/// T_opw_flange of OPW angles theta.
Pose opwFlange(const OpwParameters& p, const OpwJoints& t) {
  const double k = std::hypot(p.a2, p.c3);
  const double psi3 = std::atan2(p.a2, p.c3);
  const double t23 = t[1] + t[2];
  const double x1 = p.a1 + p.c2 * std::sin(t[1]) + k * std::sin(t23 + psi3);
  const double z1 = p.c1 + p.c2 * std::cos(t[1]) + k * std::cos(t23 + psi3);
  const double c1 = std::cos(t[0]), s1 = std::sin(t[0]);
  const Eigen::Vector3d C(c1 * x1 - s1 * p.b, s1 * x1 + c1 * p.b, z1);
  const Eigen::Matrix3d R = rotZ(t[0]) * rotY(t23) * rotZ(t[3]) * rotY(t[4]) * rotZ(t[5]);
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = C + p.c4 * R.col(2);
  return T;
}

OpwJoints toTheta(const OpwParameters& p, const OpwJoints& q) {
  OpwJoints t{};
  for (std::size_t i = 0; i < 6; ++i) t[i] = p.signCorrections[i] * q[i] - p.offsets[i];
  return t;
}

double fromTheta(const OpwParameters& p, std::size_t i, double theta) {
  return wrap(p.signCorrections[i] * (theta + p.offsets[i]));
}

}  // namespace

Pose opwForward(const OpwParameters& p, const OpwJoints& q) {
  return p.T_base_opw * opwFlange(p, toTheta(p, q)) * p.T_flange_tip;
}

OpwSolutions opwInverse(const OpwParameters& p, const Pose& T_base_tip, const OpwJoints* near, double tol) {
  OpwSolutions out;
  const Pose T = p.T_base_opw.inverse() * T_base_tip * p.T_flange_tip.inverse();
  const Eigen::Matrix3d& R = T.linear();
  const Eigen::Vector3d C = T.translation() - p.c4 * R.col(2);
  const OpwJoints nearTheta = near ? toTheta(p, *near) : OpwJoints{};

  const double r2 = C.x() * C.x() + C.y() * C.y();
  const double nx2 = r2 - p.b * p.b;
  if (nx2 < -1e-14) {
    out.unreachable = true;
    return out;
  }
  const double nx = std::sqrt(std::max(0.0, nx2));
  double theta1[2];
  if (std::sqrt(r2) < tol && std::abs(p.b) < tol) {
    out.shoulderSingular = true;
    theta1[0] = near ? nearTheta[0] : 0.0;
    theta1[1] = theta1[0] + kPi;
  } else {
    const double alpha = std::atan2(C.y(), C.x());
    const double beta = std::atan2(p.b, nx);
    theta1[0] = alpha - beta;
    theta1[1] = alpha + beta - kPi;
  }
  const double k = std::hypot(p.a2, p.c3);
  const double psi3 = std::atan2(p.a2, p.c3);
  const double dz = C.z() - p.c1;
  for (int branch = 0; branch < 2; ++branch) {
    const double t1 = theta1[branch];
    const double dx = (branch == 0 ? nx : -nx) - p.a1;
    const double s2 = dx * dx + dz * dz;
    double D = (s2 - p.c2 * p.c2 - k * k) / (2.0 * p.c2 * k);
    if (std::abs(D) > 1.0 + 1e-12) continue;
    D = std::clamp(D, -1.0, 1.0);
    if (std::abs(D) > 1.0 - 1e-14) out.elbowSingular = true;
    const double g = std::acos(D);
    for (const double gamma : {g, -g}) {
      const double t3 = gamma - psi3;
      const double t2 = std::atan2(dx, dz) - std::atan2(k * std::sin(gamma), p.c2 + k * std::cos(gamma));
      const Eigen::Matrix3d M = (rotZ(t1) * rotY(t2 + t3)).transpose() * R;
      const double sin5 = std::hypot(M(0, 2), M(1, 2));
      auto push = [&](double t4, double t5, double t6) {
        const OpwJoints th{t1, t2, t3, t4, t5, t6};
        OpwJoints& q = out.q[static_cast<std::size_t>(out.count++)];
        for (std::size_t i = 0; i < 6; ++i) q[i] = fromTheta(p, i, th[i]);
      };
      if (sin5 < tol) {
        out.wristSingular = true;
        const double t4 = near ? nearTheta[3] : 0.0;
        if (M(2, 2) > 0) {
          push(t4, 0.0, std::atan2(M(1, 0), M(0, 0)) - t4);
        } else {
          push(t4, kPi, t4 - std::atan2(-M(1, 0), M(1, 1)));
        }
      } else {
        const double t5 = std::atan2(sin5, M(2, 2));
        const double t4 = std::atan2(M(1, 2), M(0, 2));
        // theta6 from Rz(t6) = (Rz(t4) Ry(t5))^T M, consistent with t4 even close to the
        // singularity (where t4 itself is ill-conditioned): the product stays exact
        const Eigen::Matrix3d N = (rotZ(t4) * rotY(t5)).transpose() * M;
        const double t6 = std::atan2(N(1, 0), N(0, 0));
        push(t4, t5, t6);
        push(t4 + kPi, -t5, t6 + kPi);
      }
      if (g == 0.0) break;  // both elbow branches coincide
    }
  }
  out.unreachable = out.count == 0;
  return out;
}

namespace {

/// Largest FK disagreement [m, rad] of an accepted OPW model; above 1e-12 the IK front polishes
/// each analytic solution on the chain (URDFs with rounded angles such as rpy="0 1.5708 0").
constexpr double kMaxModelResidual = 1e-3;

Error notOpw(const std::string& why) { return Error::unsupported("not an OPW arm: " + why); }

/// Closest points of two lines (p + s u, q + t v); returns their distance and the midpoint.
double lineLineClosest(const Eigen::Vector3d& p, const Eigen::Vector3d& u, const Eigen::Vector3d& q,
                       const Eigen::Vector3d& v, Eigen::Vector3d& mid) {
  const Eigen::Vector3d w = p - q;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  const double den = a * c - b * b;
  const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
  const Eigen::Vector3d P = p + s * u, Q = q + t * v;
  mid = 0.5 * (P + Q);
  return (P - Q).norm();
}

double pointLineDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d& u) {
  return (x - p).cross(u).norm();
}

/// Largest FK disagreement of OPW model and chain on seeded random configurations.
double opwResidual(const RobotModel& model, const OpwParameters& p) {
  std::mt19937_64 rng(42);
  double residual = 0.0;
  for (int trial = 0; trial < 64; ++trial) {
    OpwJoints q{};
    JointVector qv(6);
    for (int i = 0; i < 6; ++i) {
      const auto& l = model.limits(i);
      std::uniform_real_distribution<double> dist(std::max(l.lower, -kPi), std::min(l.upper, kPi));
      q[static_cast<std::size_t>(i)] = qv[i] = dist(rng);
    }
    const Pose A = opwForward(p, q), B = forwardKinematics(model, qv);
    residual = std::max({residual, (A.translation() - B.translation()).norm(),
                         Eigen::AngleAxisd(A.linear().transpose() * B.linear()).angle()});
  }
  return residual;
}

}  // namespace

Result<OpwParameters> fitOpwFrames(const RobotModel& model, OpwParameters p) {
  if (model.dof() != 6) return notOpw("the chain has " + std::to_string(model.dof()) + " movable joints, not 6");
  p.T_base_opw = Pose::Identity();
  p.T_flange_tip = Pose::Identity();
  p.T_flange_tip = opwForward(p, OpwJoints{}).inverse() * forwardKinematics(model, JointVector::Zero(6));
  p.modelResidual = opwResidual(model, p);
  if (p.modelResidual > kMaxModelResidual) {
    std::ostringstream s;
    s << "the given OPW parameters and the chain's forward kinematics disagree by " << p.modelResidual;
    return notOpw(s.str());
  }
  return p;
}

Result<OpwParameters> detectOpwParameters(const RobotModel& model, double tol) {
  if (model.dof() != 6) return notOpw("the chain has " + std::to_string(model.dof()) + " movable joints, not 6");
  // joint axes (unit) and points at q = 0, in the base frame
  std::array<Eigen::Vector3d, 6> u, P;
  {
    Pose T = Pose::Identity();
    std::size_t a = 0;
    for (int k = 0; k < model.tipLink; ++k) {
      const Joint& j = model.joints[static_cast<std::size_t>(k)];
      T = T * j.T_parent_joint;
      if (!j.movable()) continue;
      if (j.type == Joint::Type::Prismatic) return notOpw("joint '" + j.name + "' is prismatic");
      u[a] = (T.linear() * j.axis).normalized();
      P[a] = T.translation();
      ++a;
    }
  }
  const auto names = model.activeJointNames();
  auto parallel = [&](int i, int j) { return u[i].cross(u[j]).norm() < tol; };
  auto perpendicular = [&](int i, int j) { return std::abs(u[i].dot(u[j])) < tol; };
  auto axisName = [&](int i) { return "axis " + std::to_string(i + 1) + " ('" + names[static_cast<std::size_t>(i)] + "')"; };
  if (!perpendicular(0, 1)) return notOpw(axisName(1) + " is not perpendicular to " + axisName(0));
  if (!parallel(1, 2)) return notOpw(axisName(2) + " is not parallel to " + axisName(1));
  if (!perpendicular(2, 3)) return notOpw(axisName(3) + " is not perpendicular to " + axisName(2));
  if (!perpendicular(3, 4)) return notOpw(axisName(4) + " is not perpendicular to " + axisName(3));
  if (!perpendicular(4, 5)) return notOpw(axisName(5) + " is not perpendicular to " + axisName(4));
  Eigen::Vector3d Cw;
  if (lineLineClosest(P[3], u[3], P[4], u[4], Cw) > tol || pointLineDistance(Cw, P[5], u[5]) > tol)
    return notOpw("axes 4, 5 and 6 do not meet in one point (no spherical wrist)");

  const Pose T_tip0 = forwardKinematics(model, JointVector::Zero(6));
  OpwParameters p;
  // OPW base frame: z along axis 1 (pointing up in the base frame when possible)
  const Eigen::Vector3d z = u[0].z() < -tol ? Eigen::Vector3d(-u[0]) : u[0];
  const Eigen::Vector3d O = P[0] - P[0].dot(u[0]) * u[0];
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;
  if (x.norm() < 0.1) x = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(z) * z;
  x.normalize();
  p.T_base_opw.linear().col(0) = x;
  p.T_base_opw.linear().col(1) = z.cross(x);
  p.T_base_opw.linear().col(2) = z;
  p.T_base_opw.translation() = O;
  const Eigen::Matrix3d Rt = p.T_base_opw.linear().transpose();
  std::array<Eigen::Vector3d, 6> w, Q;
  for (std::size_t i = 0; i < 6; ++i) {
    w[i] = Rt * u[i];
    Q[i] = Rt * (P[i] - O);
  }
  const Eigen::Vector3d C = Rt * (Cw - O);
  const Eigen::Vector3d Ptip = Rt * (T_tip0.translation() - O);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();

  // arm plane: y1 along axis 2, x1 towards the wrist centre
  Eigen::Vector3d y1 = Eigen::Vector3d(w[1].x(), w[1].y(), 0).normalized();
  Eigen::Vector3d x1 = y1.cross(ez);
  if (C.dot(x1) < -tol || (std::abs(C.dot(x1)) <= tol && Q[1].dot(x1) < 0)) {
    y1 = -y1;
    x1 = -x1;
  }
  OpwJoints t0{};
  t0[0] = std::atan2(x1.y(), x1.x());
  p.a1 = Q[1].dot(x1);
  p.c1 = Q[1].z();
  const double x3 = Q[2].dot(x1), z3 = Q[2].z();
  p.c2 = std::hypot(x3 - p.a1, z3 - p.c1);
  if (p.c2 < tol) return notOpw("axes 2 and 3 coincide (c2 = 0)");
  t0[1] = std::atan2(x3 - p.a1, z3 - p.c1);
  p.b = C.dot(y1);
  Eigen::Vector2d u4(w[3].dot(x1), w[3].z());
  const Eigen::Vector2d d(C.dot(x1) - x3, C.z() - z3);
  int s4 = 1;
  if (d.dot(u4) < 0) {
    u4 = -u4;
    s4 = -1;
  }
  const double phi = std::atan2(u4.x(), u4.y());
  p.c3 = d.dot(Eigen::Vector2d(std::sin(phi), std::cos(phi)));
  p.a2 = d.dot(Eigen::Vector2d(std::cos(phi), -std::sin(phi)));
  if (std::hypot(p.a2, p.c3) < tol) return notOpw("the wrist centre lies on axis 3");
  t0[2] = phi - t0[1];
  const Eigen::Matrix3d R0c = rotZ(t0[0]) * rotY(phi);
  const Eigen::Vector3d v5 = R0c.transpose() * w[4];
  t0[3] = std::atan2(-v5.x(), v5.y());
  const Eigen::Matrix3d R04 = R0c * rotZ(t0[3]);
  double c4 = (Ptip - C).dot(w[5]);
  int s6 = 1;
  if (c4 < -tol) {
    s6 = -1;
    c4 = -c4;
  }
  p.c4 = std::max(0.0, c4);
  const Eigen::Vector3d v6 = R04.transpose() * (s6 * w[5]);
  t0[4] = std::atan2(v6.x(), v6.z());
  t0[5] = 0.0;
  // w[0] is +-z in OPW coordinates; axes 2, 3 against y1; axis 5 defines theta4 (sign +1)
  p.signCorrections = {w[0].z() > 0 ? 1 : -1, w[1].dot(y1) > 0 ? 1 : -1, w[2].dot(y1) > 0 ? 1 : -1, s4, 1, s6};
  for (std::size_t i = 0; i < 6; ++i) p.offsets[i] = -t0[i];
  p.T_flange_tip = opwFlange(p, t0).inverse() * p.T_base_opw.inverse() * T_tip0;

  const double residual = opwResidual(model, p);
  p.modelResidual = residual;
  if (residual > kMaxModelResidual) {
    std::ostringstream s;
    s << "the OPW model and the chain's forward kinematics disagree by " << residual;
    return notOpw(s.str());
  }
  return p;
}

}  // namespace weldcell::kinematics
