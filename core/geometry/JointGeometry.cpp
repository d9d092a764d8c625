#include "geometry/JointGeometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/Units.hpp"

namespace weldcell::geometry {
namespace {

/// Below this angle to the chord axis [rad] a brace counts as parallel to it.
constexpr double kMinBraceAngle = units::degToRad(5.0);

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

Status checkTube(const FoundTube& t, const std::string& name) {
  if (!finite(t.axisPoint)) return Error::invalid(name + ".axis_point: not a finite point");
  if (!finite(t.axis) || t.axis.norm() < 1e-9) return Error::invalid(name + ".axis: not a direction");
  if (!std::isfinite(t.radius) || t.radius <= 0.0) return Error::invalid(name + ".radius: must be a positive length [m]");
  if (!std::isfinite(t.halfLength) || t.halfLength <= 0.0)
    return Error::invalid(name + ".half_length: must be a positive length [m]");
  if (!std::isfinite(t.wallThickness) || t.wallThickness < 0.0 || t.wallThickness >= t.radius)
    return Error::invalid(name + ".wall_thickness: must be in [0, radius) [m]");
  if (t.rectangular()) {
    if (!std::isfinite(t.halfWidth) || !(t.halfWidth > 0.0) || !std::isfinite(t.halfHeight) || !(t.halfHeight > 0.0))
      return Error::invalid(name + ".half_width, half_height: a rectangular section needs two positive half sides [m]");
    if (t.wallThickness >= std::min(t.halfWidth, t.halfHeight))
      return Error::invalid(name + ".wall_thickness: must be thinner than half the section's shorter side");
    const Eigen::Vector3d a = t.axis.normalized();
    if (!finite(t.widthDirection) || (t.widthDirection - t.widthDirection.dot(a) * a).norm() < 0.5)
      return Error::invalid(name + ".width_direction: must be a direction across the tube's axis");
  }
  return {};
}

/// Whether the brace can be narrower than the chord: a round brace must be narrower than a round
/// chord (it would not end on it otherwise); with a rectangular section the circle around it
/// says nothing (a brace's long side may stand across a squarer chord): JointFromTubes checks
/// that it lands whole on the face.
bool narrower(const FoundTube& brace, const FoundTube& chord) {
  if (brace.rectangular() || chord.rectangular()) return true;  // JointFromTubes checks the overhang
  return brace.radius < chord.radius;
}

/// A unit vector across `axis` from `v` (Gram-Schmidt).
Eigen::Vector3d across(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return (v - v.dot(axis) * axis).normalized();
}

/// A rectangular brace's half sides along e1 and e2, or an error when its faces are turned
/// against them.
Result<Eigen::Vector2d> halfSidesAlong(const FoundTube& t, const Eigen::Vector3d& d, const Eigen::Vector3d& e1,
                                       const std::string& name) {
  const Eigen::Vector3d w = across(t.widthDirection, d);
  const double c = std::abs(w.dot(e1));
  constexpr double kAligned = 0.99939;  // cos 2 deg
  if (c >= kAligned) return Eigen::Vector2d(t.halfWidth, t.halfHeight);
  if (c <= std::sqrt(1.0 - kAligned * kAligned)) return Eigen::Vector2d(t.halfHeight, t.halfWidth);
  const double turned = units::radToDeg(std::acos(std::min(1.0, c)));
  return Error::invalid(name + ".width_direction: the rectangular brace is turned " +
                        std::to_string(std::lround(std::min(turned, 90.0 - turned))) +
                        " deg about its axis against the chord's faces (its faces must be parallel or "
                        "perpendicular to the plane of its axis and the chord's)");
}

}  // namespace

Result<JointGeometry> jointGeometry(const TubularJointParameters& params) {
  auto axes = resolveBraces(params);
  if (!axes) return axes.error();
  JointGeometry g;
  g.chordRadius = 0.5 * params.chordOuterDiameter;
  g.chordInnerRadius = g.chordRadius - params.chordWallThickness;
  g.chordLength = params.chordLength;
  g.braces = std::move(*axes);
  for (const BraceParameters& b : params.braces) g.braceWalls.push_back(b.wallThickness);
  return g;
}

Result<JointGeometry> jointGeometry(const FoundJoint& joint) {
  if (auto s = checkTube(joint.chord, "chord"); !s) return s.error();
  if (joint.braces.empty()) return Error::invalid("braces: the joint has no brace");
  for (std::size_t i = 0; i < joint.braces.size(); ++i) {
    const std::string name = "braces[" + std::to_string(i) + "]";
    if (auto s = checkTube(joint.braces[i], name); !s) return s.error();
    if (!narrower(joint.braces[i], joint.chord))
      return Error::invalid(name + ".radius: " + std::to_string(units::mToMm(joint.braces[i].radius)) +
                            " mm is not narrower than the chord's " + std::to_string(units::mToMm(joint.chord.radius)) +
                            " mm");
  }
  // The chord frame: x along the chord axis, its largest part-frame component positive.
  Eigen::Vector3d x = joint.chord.axis.normalized();
  Eigen::Index largest = 0;
  x.cwiseAbs().maxCoeff(&largest);
  if (x[largest] < 0.0) x = -x;
  const Eigen::Vector3d d0 = joint.braces.front().axis.normalized();
  Eigen::Vector3d z = d0 - d0.dot(x) * x;
  if (z.norm() < std::sin(kMinBraceAngle)) return Error::invalid("braces[0].axis: parallel to the chord axis");
  z.normalize();
  JointGeometry g;
  if (joint.chord.rectangular()) {
    // z along the face normal brace 0 leans to most: the chord's faces are then +-y and +-z.
    const Eigen::Vector3d w = across(joint.chord.widthDirection, x);
    const Eigen::Vector3d h = x.cross(w);
    // weighed by the half sides as Seam.cpp's landingFaceAxis: the face brace 0's axis points through
    const std::array<Eigen::Vector3d, 4> normals{w, -w, h, -h};
    const std::array<double, 4> half{joint.chord.halfWidth, joint.chord.halfWidth, joint.chord.halfHeight,
                                     joint.chord.halfHeight};
    std::size_t best = 0;
    for (std::size_t k = 1; k < normals.size(); ++k)
      if (normals[k].dot(z) / half[k] > normals[best].dot(z) / half[best]) best = k;
    z = normals[best];
    const bool widthAlongZ = best < 2;
    g.chordHalfSides = widthAlongZ ? Eigen::Vector2d(joint.chord.halfHeight, joint.chord.halfWidth)
                                   : Eigen::Vector2d(joint.chord.halfWidth, joint.chord.halfHeight);
  }
  const Eigen::Vector3d y = z.cross(x);
  g.chordRadius = joint.chord.radius;
  g.chordInnerRadius = joint.chord.wallThickness > 0.0 ? joint.chord.radius - joint.chord.wallThickness : 0.0;
  g.chordLength = 2.0 * joint.chord.halfLength;
  g.T_part_chord.linear().col(0) = x;
  g.T_part_chord.linear().col(1) = y;
  g.T_part_chord.linear().col(2) = z;
  g.T_part_chord.translation() = joint.chord.axisPoint;
  const Pose T_chord_part = g.T_part_chord.inverse();
  for (std::size_t i = 0; i < joint.braces.size(); ++i) {
    const FoundTube& t = joint.braces[i];
    const Eigen::Vector3d p = T_chord_part * t.axisPoint;
    const Eigen::Vector3d d = (T_chord_part.linear() * t.axis).normalized();
    const Eigen::Vector2d dyz(d.y(), d.z());
    if (dyz.norm() < std::sin(kMinBraceAngle))
      return Error::invalid("braces[" + std::to_string(i) + "].axis: parallel to the chord axis");
    // The point of the brace axis closest to the chord axis: minimise |yz(p + s d)|.
    const double s = -Eigen::Vector2d(p.y(), p.z()).dot(dyz) / dyz.squaredNorm();
    BraceAxis a;
    a.origin = p + s * d;
    a.d = d;
    const double lean = d.x() < 0.0 ? -1.0 : 1.0;
    const Eigen::Vector3d heel = lean * Eigen::Vector3d::UnitX();
    a.e1 = (heel - heel.dot(d) * d).normalized();
    a.e2 = a.d.cross(a.e1);
    a.outerRadius = t.radius;
    a.innerRadius = t.wallThickness > 0.0 ? t.radius - t.wallThickness : 0.0;
    if (t.rectangular()) {
      auto sides = halfSidesAlong(t, t.axis.normalized(), g.T_part_chord.linear() * a.e1, "braces[" + std::to_string(i) + "]");
      if (!sides) return sides.error();
      a.halfSides = *sides;
    }
    a.length = t.halfLength - s;
    a.angle = std::acos(std::clamp(std::abs(d.x()), 0.0, 1.0));
    if (!(a.length > 0.0))
      return Error::invalid("braces[" + std::to_string(i) + "].half_length: the brace ends before the chord axis");
    g.braces.push_back(a);
    g.braceWalls.push_back(t.wallThickness);
  }
  return g;
}

}  // namespace weldcell::geometry
