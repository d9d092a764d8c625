#include "geometry/Seam.hpp"

#include <algorithm>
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

namespace {

/// The boundary point of a brace's section in the direction (cos t, sin t) of (e1, e2).
Eigen::Vector2d sectionPoint(const BraceAxis& brace, double t) {
  const Eigen::Vector2d dir(std::cos(t), std::sin(t));
  if (!brace.rectangular()) return brace.outerRadius * dir;
  const double a = brace.halfSides.x(), b = brace.halfSides.y();
  // the ray's first side: the smaller of a / |cos t| and b / |sin t|
  const double k = std::abs(dir.x()) * b >= std::abs(dir.y()) * a ? a / std::abs(dir.x()) : b / std::abs(dir.y());
  return k * dir;
}

/// The outward normal (in (e1, e2)) of the section at its boundary point q: the face's, the mean
/// of two at a corner.
Eigen::Vector2d sectionNormal(const BraceAxis& brace, const Eigen::Vector2d& q) {
  if (!brace.rectangular()) return q.normalized();
  const double tol = 1e-9 * brace.halfSides.maxCoeff();
  Eigen::Vector2d n = Eigen::Vector2d::Zero();
  if (std::abs(q.x()) >= brace.halfSides.x() - tol) n.x() = q.x() > 0.0 ? 1.0 : -1.0;
  if (std::abs(q.y()) >= brace.halfSides.y() - tol) n.y() = q.y() > 0.0 ? 1.0 : -1.0;
  return n.normalized();
}

/// A rectangular chord's face a brace lands on, in the chord frame: its outward normal and the
/// face plane's distance from the chord axis.
struct ChordFace {
  Eigen::Vector3d normal;
  double offset;
  int across;  ///< the other in-section axis (1 y, 2 z) and its half side
  double acrossHalf;
};

ChordFace landingFace(const JointGeometry& joint, const BraceAxis& brace) {
  const double hy = joint.chordHalfSides.x(), hz = joint.chordHalfSides.y();
  if (landingFaceAxis(joint, brace) == 1) return {Eigen::Vector3d(0.0, brace.d.y() > 0.0 ? 1.0 : -1.0, 0.0), hy, 2, hz};
  return {Eigen::Vector3d(0.0, 0.0, brace.d.z() > 0.0 ? 1.0 : -1.0), hz, 1, hy};
}

}  // namespace

int landingFaceAxis(const JointGeometry& joint, const BraceAxis& brace) {
  // weighed by the sides, so that a brace pointing at a corner picks the face its axis crosses
  return std::abs(brace.d.y() / joint.chordHalfSides.x()) > std::abs(brace.d.z() / joint.chordHalfSides.y()) ? 1 : 2;
}

Eigen::Vector3d outerSeamPosition(const JointGeometry& joint, const BraceAxis& brace, double t) {
  const Eigen::Vector2d q = sectionPoint(brace, t);
  const Eigen::Vector3d g = brace.origin + q.x() * brace.e1 + q.y() * brace.e2;
  if (!joint.chordRectangular()) {
    // |yz(g + s d)|^2 = R^2, the larger root (the brace side of the chord)
    const Eigen::Vector2d d = yz(brace.d), w = yz(g);
    const double A = d.squaredNorm(), B = d.dot(w), C = w.squaredNorm() - joint.chordRadius * joint.chordRadius;
    return g + (-B + std::sqrt(std::max(0.0, B * B - A * C))) / A * brace.d;
  }
  const ChordFace f = landingFace(joint, brace);
  return g + (f.offset - g.dot(f.normal)) / brace.d.dot(f.normal) * brace.d;
}

SeamPoint outerSeamPoint(const JointGeometry& joint, const BraceAxis& brace, double t) {
  if (roundOnRound(joint, brace)) return seamPoint(brace, brace.outerRadius, joint.chordRadius, t);
  SeamPoint p;
  p.t = t;
  p.position = outerSeamPosition(joint, brace, t);
  const Eigen::Vector2d q = sectionPoint(brace, t);
  const Eigen::Vector2d n = sectionNormal(brace, q);
  p.braceNormal = n.x() * brace.e1 + n.y() * brace.e2;
  if (!joint.chordRectangular()) {
    p.chordNormal = Eigen::Vector3d(0.0, p.position.y(), p.position.z()).normalized();
  } else {
    const ChordFace f = landingFace(joint, brace);
    p.chordNormal = f.normal;
    // Along the face's edge, where a brace as wide as the face has its side flush with the
    // chord's side face: the mean of the two faces' normals (the flare-bevel groove). A brace
    // face crossing the edge keeps the landing face's normal to its end.
    constexpr double kEdge = 5e-4;  // [m] as the rectangular fit's tolerance
    const double other = p.position[f.across];
    Eigen::Vector3d side = Eigen::Vector3d::Zero();
    side[f.across] = other > 0.0 ? 1.0 : -1.0;
    if (std::abs(other) >= f.acrossHalf - kEdge && p.braceNormal.dot(side) > 0.9)
      p.chordNormal = (f.normal + side).normalized();
  }
  // The seam lies on both surfaces: its tangent is across both normals (at a corner, across
  // their means: the mean of the two sides' directions), in the direction of increasing t.
  constexpr double h = 1e-7;  // [rad]
  const Eigen::Vector3d forward = outerSeamPosition(joint, brace, t + h) - p.position;
  const Eigen::Vector3d backward = p.position - outerSeamPosition(joint, brace, t - h);
  const Eigen::Vector3d along = forward.normalized() + backward.normalized();
  const Eigen::Vector3d across = p.chordNormal.cross(p.braceNormal);
  p.tangent = across.norm() > 1e-6 ? Eigen::Vector3d((across.dot(along) < 0.0 ? -across : across).normalized())
                                   : along.normalized();
  return p;
}

SeamPoint outerSeamPointWithin(const JointGeometry& joint, const BraceAxis& brace, double t, double from, double to) {
  SeamPoint p = outerSeamPoint(joint, brace, t);
  if (roundOnRound(joint, brace)) return p;
  const double inset = std::min(1e-6, 0.25 * (to - from));  // [rad] off a corner, on the range's side
  const SeamPoint q = outerSeamPoint(joint, brace, std::clamp(t, from + inset, to - inset));
  p.tangent = q.tangent;
  p.chordNormal = q.chordNormal;
  p.braceNormal = q.braceNormal;
  return p;
}

std::vector<double> seamCorners(const BraceAxis& brace) {
  if (!brace.rectangular()) return {};
  const double c = std::atan2(brace.halfSides.y(), brace.halfSides.x());
  return {c, units::kPi - c, units::kPi + c, 2.0 * units::kPi - c};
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
    points.push_back(toPartFrame(joint, outerSeamPoint(joint, axis, 2.0 * units::kPi * k / count)));
  return points;
}

}  // namespace weldcell::geometry
