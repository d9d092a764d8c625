#include "geometry/TubularJoint.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/Diagnostics.hpp"
#include "common/Units.hpp"
#include "geometry/Seam.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;
constexpr double kMinAngle = units::degToRad(10.0);
constexpr double kMinClearance = 1e-3;  // [m] brace end past the heel, footprint to chord end

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string braceName(std::size_t i) {
  return "braces[" + std::to_string(i) + "]";
}

Status positiveLength(double v, const std::string& name) {
  if (!std::isfinite(v) || v <= 0.0) return Error::invalid(name + ": " + num(v) + " m must be a positive length");
  return {};
}

/// Axes without any check (K positions from the gap).
std::vector<BraceAxis> axesOf(const TubularJointParameters& p) {
  const double R = 0.5 * p.chordOuterDiameter;
  std::vector<BraceAxis> axes;
  for (std::size_t i = 0; i < p.braces.size(); ++i) {
    const BraceParameters& b = p.braces[i];
    double lean = b.lean == BraceLean::PlusX ? 1.0 : -1.0;
    double x = b.position;
    const double r = 0.5 * b.outerDiameter;
    const double sn = std::sin(b.angle);
    const double cs = std::cos(b.angle);
    if (p.type == TubularJointType::K) {
      // Crown toe at x = x_brace + lean (R cot(angle) - r / sin(angle)), placed at -/+ gap/2.
      lean = i == 0 ? -1.0 : 1.0;
      x = lean * 0.5 * p.gap - lean * (R * cs / sn - r / sn);
    }
    BraceAxis a;
    a.origin = Eigen::Vector3d(x, 0.0, 0.0);
    a.d = Eigen::Vector3d(lean * cs, 0.0, sn);
    a.e1 = Eigen::Vector3d(lean * sn, 0.0, -cs);
    a.e2 = a.d.cross(a.e1);
    a.outerRadius = r;
    a.innerRadius = r - b.wallThickness;
    a.length = b.length;
    a.angle = b.angle;
    axes.push_back(a);
  }
  return axes;
}

/// x-range of the outer seam (sampled finely; the extremes are at the crowns, t = 0 and pi).
std::pair<double, double> footprintX(const BraceAxis& a, double R) {
  double lo = 1e300;
  double hi = -1e300;
  for (int k = 0; k < 720; ++k) {
    const double x = seamPoint(a, a.outerRadius, R, 2.0 * kPi * k / 720.0).position.x();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

Status validateSizes(const TubularJointParameters& p) {
  if (auto s = positiveLength(p.chordOuterDiameter, "chordOuterDiameter"); !s) return s;
  if (auto s = positiveLength(p.chordWallThickness, "chordWallThickness"); !s) return s;
  if (p.chordWallThickness >= 0.5 * p.chordOuterDiameter)
    return Error::invalid("chordWallThickness: " + num(p.chordWallThickness) +
                          " m leaves no bore in a chord of outer diameter " + num(p.chordOuterDiameter) + " m");
  if (auto s = positiveLength(p.chordLength, "chordLength"); !s) return s;
  const std::size_t want = p.type == TubularJointType::K ? 2 : 1;
  if (p.braces.size() != want)
    return Error::invalid("braces: a " + std::string(toString(p.type)) + " joint has " + std::to_string(want) +
                          " brace" + (want == 1 ? "" : "s") + ", got " + std::to_string(p.braces.size()));
  for (std::size_t i = 0; i < p.braces.size(); ++i) {
    const BraceParameters& b = p.braces[i];
    const std::string n = braceName(i);
    if (auto s = positiveLength(b.outerDiameter, n + ".outerDiameter"); !s) return s;
    if (b.outerDiameter >= p.chordOuterDiameter)
      return Error::invalid(n + ".outerDiameter: " + num(b.outerDiameter) +
                            " m is not narrower than the chord (outer diameter " + num(p.chordOuterDiameter) + " m)");
    if (auto s = positiveLength(b.wallThickness, n + ".wallThickness"); !s) return s;
    if (b.wallThickness >= 0.5 * b.outerDiameter)
      return Error::invalid(n + ".wallThickness: " + num(b.wallThickness) +
                            " m leaves no bore in a brace of outer diameter " + num(b.outerDiameter) + " m");
    if (auto s = positiveLength(b.length, n + ".length"); !s) return s;
    if (!std::isfinite(b.angle) || b.angle < kMinAngle - 1e-12 || b.angle > 0.5 * kPi + 1e-12)
      return Error::invalid(n + ".angle: " + num(units::radToDeg(b.angle)) + " deg is outside [10, 90] deg");
    if (p.type == TubularJointType::T && std::abs(b.angle - 0.5 * kPi) > 1e-9)
      return Error::invalid(n + ".angle: a T joint's brace stands at 90 deg, got " + num(units::radToDeg(b.angle)) +
                            " deg (use a Y joint)");
    if (p.type != TubularJointType::K && !std::isfinite(b.position))
      return Error::invalid(n + ".position: not a finite number");
  }
  if (p.type == TubularJointType::K && (!std::isfinite(p.gap) || p.gap <= 0.0))
    return Error::invalid("gap: " + num(p.gap) + " m would make the K joint's braces overlap (the gap between " +
                          "the toes must be positive)");
  if (p.type == TubularJointType::K && p.gap < kMinClearance)
    return Error::invalid("gap: " + num(p.gap) + " m is below the 1 mm this model resolves between the toes");
  return {};
}

}  // namespace

std::string_view toString(TubularJointType type) {
  switch (type) {
    case TubularJointType::T:
      return "T";
    case TubularJointType::Y:
      return "Y";
    case TubularJointType::K:
      return "K";
  }
  return "?";
}

Result<TubularJointType> parseTubularJointType(std::string_view text) {
  if (text == "T" || text == "t") return TubularJointType::T;
  if (text == "Y" || text == "y") return TubularJointType::Y;
  if (text == "K" || text == "k") return TubularJointType::K;
  return Error::invalid("joint type '" + std::string(text) + "' is not T, Y or K");
}

TubularJointParameters TubularJointParameters::defaults(TubularJointType type) {
  TubularJointParameters p;
  p.type = type;
  BraceParameters b;
  if (type == TubularJointType::T) {
    b.angle = 0.5 * kPi;
    b.length = 0.8;
    p.braces = {b};
  } else if (type == TubularJointType::Y) {
    b.angle = units::degToRad(45.0);
    b.length = 0.9;
    p.braces = {b};
  } else {
    BraceParameters b0 = b;
    b0.angle = units::degToRad(45.0);
    b0.length = 0.9;
    BraceParameters b1 = b;
    b1.angle = units::degToRad(60.0);
    b1.length = 0.8;
    p.braces = {b0, b1};
    p.gap = 0.06;
  }
  return p;
}

static Status check(const TubularJointParameters& p, bool warn) {
  if (auto s = validateSizes(p); !s) return s;
  const double R = 0.5 * p.chordOuterDiameter;
  const auto axes = axesOf(p);
  std::vector<std::pair<double, double>> spans;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const BraceAxis& a = axes[i];
    const std::string n = braceName(i);
    const double heel = seamAxialCoordinate(a, a.outerRadius, R, 0.0);
    if (a.length < heel + kMinClearance)
      return Error::invalid(n + ".length: " + num(a.length) + " m does not clear the chord: the brace's heel is " +
                            num(heel) + " m from the chord axis along the brace");
    const auto span = footprintX(a, R);
    if (span.first < -0.5 * p.chordLength + kMinClearance || span.second > 0.5 * p.chordLength - kMinClearance)
      return Error::invalid("chordLength: " + num(p.chordLength) + " m is too short for " + n +
                            ", whose footprint on the chord spans x = " + num(span.first) + " .. " + num(span.second) +
                            " m" + (p.type == TubularJointType::K ? "" : " (or move it with " + n + ".position)"));
    spans.push_back(span);
  }
  for (std::size_t i = 0; i < spans.size(); ++i)
    for (std::size_t j = i + 1; j < spans.size(); ++j)
      if (spans[i].first < spans[j].second && spans[j].first < spans[i].second)
        return Error::invalid(std::string(p.type == TubularJointType::K ? "gap" : braceName(j) + ".position") +
                              ": the footprints of " + braceName(i) + " and " + braceName(j) + " on the chord overlap");
  if (warn && p.type == TubularJointType::K) {
    const double walls = p.braces[0].wallThickness + p.braces[1].wallThickness;
    if (p.gap < walls)
      diagnostics::warning("geometry", "gap: " + num(p.gap) + " m is less than the sum of the brace walls (" +
                                           num(walls) + " m): the toe welds will overlap");
  }
  return {};
}

Status validate(const TubularJointParameters& params) {
  return check(params, true);
}

Result<std::vector<BraceAxis>> resolveBraces(const TubularJointParameters& params) {
  if (auto s = check(params, false); !s) return s.error();
  return axesOf(params);
}

}  // namespace weldcell::geometry
