#include "geometry/Seam.hpp"

#include <cmath>
#include <string>

#include "common/Units.hpp"

namespace weldcell::geometry {
namespace {

Eigen::Vector2d yz(const Eigen::Vector3d& v) {
  return {v.y(), v.z()};
}

}  // namespace

double seamAxialCoordinate(const BraceAxis& brace, double radius, double chordRadius, double t) {
  const Eigen::Vector3d u = radius * (std::cos(t) * brace.e1 + std::sin(t) * brace.e2);
  // The brace origin lies on the chord axis, so the chord condition is |a d' + u' + O'|^2 = R^2
  // in the y-z plane; O' is kept for generality (zero for our joints).
  const Eigen::Vector2d d = yz(brace.d);
  const Eigen::Vector2d w = yz(u + brace.origin);
  const double A = d.squaredNorm();
  const double B = d.dot(w);
  const double C = w.squaredNorm() - chordRadius * chordRadius;
  const double disc = std::max(0.0, B * B - A * C);
  return (-B + std::sqrt(disc)) / A;
}

SeamPoint seamPoint(const BraceAxis& brace, double radius, double chordRadius, double t) {
  const double c = std::cos(t);
  const double s = std::sin(t);
  const Eigen::Vector3d radial = c * brace.e1 + s * brace.e2;
  const Eigen::Vector3d du = radius * (-s * brace.e1 + c * brace.e2);  // d(u)/dt
  const double a = seamAxialCoordinate(brace, radius, chordRadius, t);
  SeamPoint p;
  p.t = t;
  p.position = brace.origin + a * brace.d + radius * radial;
  // Differentiating |Q'(t)|^2 = R^2: Q'.(a' d' + du') = 0.
  const Eigen::Vector2d q = yz(p.position);
  const double da = -q.dot(yz(du)) / q.dot(yz(brace.d));
  p.tangent = (du + da * brace.d).normalized();
  p.chordNormal = Eigen::Vector3d(0.0, q.x(), q.y()).normalized();
  p.braceNormal = radial;
  return p;
}

Status checkBraceIndex(const JointGeometry& joint, int brace) {
  if (brace < 0 || brace >= static_cast<int>(joint.braces.size()))
    return Error::invalid("seam: brace " + std::to_string(brace) + " does not exist (the joint has " +
                          std::to_string(joint.braces.size()) + ")");
  return {};
}

SeamPoint toPartFrame(const JointGeometry& joint, const SeamPoint& p) {
  if (joint.chordFrameIsPartFrame()) return p;
  const Eigen::Matrix3d R = joint.T_part_chord.linear();
  SeamPoint q = p;
  q.position = joint.T_part_chord * p.position;
  q.tangent = R * p.tangent;
  q.chordNormal = R * p.chordNormal;
  q.braceNormal = R * p.braceNormal;
  return q;
}

Result<std::vector<SeamPoint>> sampleSeam(const TubularJointParameters& params, int brace, int count) {
  if (count < 3) return Error::invalid("seam: point count " + std::to_string(count) + " is below 3");
  auto joint = jointGeometry(params);
  if (!joint) return joint.error();
  return sampleSeam(*joint, brace, count);
}

Result<std::vector<SeamPoint>> sampleSeam(const JointGeometry& joint, int brace, int count) {
  if (count < 3) return Error::invalid("seam: point count " + std::to_string(count) + " is below 3");
  if (auto s = checkBraceIndex(joint, brace); !s) return s.error();
  const BraceAxis& axis = joint.braces[static_cast<std::size_t>(brace)];
  std::vector<SeamPoint> points;
  points.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
    points.push_back(
        toPartFrame(joint, seamPoint(axis, axis.outerRadius, joint.chordRadius, 2.0 * units::kPi * k / count)));
  return points;
}

}  // namespace weldcell::geometry
