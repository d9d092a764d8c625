#include "geometry/JointGeometry.hpp"

#include <algorithm>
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
  return {};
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
    if (joint.braces[i].radius >= joint.chord.radius)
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
  const Eigen::Vector3d y = z.cross(x);
  JointGeometry g;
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
