#include "geometry/JointFromTubes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "common/Diagnostics.hpp"
#include "common/Units.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Seam.hpp"
#include "geometry/detail/MmText.hpp"
#include "geometry/detail/PointInPolygon.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;

using detail::mmText;

std::string tubeName(std::size_t i, const FoundTube& t) {
  if (t.rectangular())
    return "tube " + std::to_string(i) + " (rectangular, " + mmText(2.0 * t.halfWidth) + " x " +
           mmText(2.0 * t.halfHeight) + " mm)";
  return "tube " + std::to_string(i) + " (radius " + mmText(t.radius) + " mm)";
}

/// The chord's direction as jointGeometry takes it (largest component positive).
Eigen::Vector3d chordDirection(const FoundTube& chord) {
  Eigen::Vector3d x = chord.axis.normalized();
  Eigen::Index largest = 0;
  x.cwiseAbs().maxCoeff(&largest);
  return x[largest] < 0.0 ? Eigen::Vector3d(-x) : x;
}

/// The joint of the chord and the brace alone (the brace's axis in the chord frame, the chord's
/// section), or why the two make none.
Result<JointGeometry> onChord(const FoundTube& chord, const FoundTube& brace) {
  return jointGeometry(FoundJoint{chord, {brace}, TubeSource::Mesh});
}

constexpr int kFootprintPoints = 96;

/// The azimuth about the chord axis of the middle of a brace's footprint [rad].
double footprintAzimuth(const JointGeometry& g, const BraceAxis& a) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int k = 0; k < kFootprintPoints; ++k) {
    const Eigen::Vector3d p = outerSeamPoint(g, a, 2.0 * kPi * k / kFootprintPoints).position;
    sum += Eigen::Vector2d(p.y(), p.z());
  }
  return std::atan2(sum.x(), sum.y());
}

/// A brace's footprint outline on the chord, unrolled: (x, R * angle from `reference`), the
/// angle measured from the footprint's own middle so that the outline stays in one piece (a
/// footprint spans less than pi around the chord) and shifted by that middle's azimuth from
/// `reference` in (-pi, pi]. (On a rectangular chord's face the angle grows with the distance
/// across the face: the outline keeps its shape's topology, which is all the overlap test needs.)
std::vector<Eigen::Vector2d> footprint(const JointGeometry& g, const BraceAxis& a, double reference) {
  const double R = g.chordRadius;
  const double middle = footprintAzimuth(g, a);
  const double shift = std::remainder(middle - reference, 2.0 * kPi);
  std::vector<Eigen::Vector2d> outline;
  for (int k = 0; k < kFootprintPoints; ++k) {
    const Eigen::Vector3d p = outerSeamPoint(g, a, 2.0 * kPi * k / kFootprintPoints).position;
    const double angle = shift + std::remainder(std::atan2(p.y(), p.z()) - middle, 2.0 * kPi);
    outline.emplace_back(p.x(), R * angle);
  }
  return outline;
}


double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segmentsCross(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r, const Eigen::Vector2d& s) {
  const double d1 = cross2(q - p, r - p), d2 = cross2(q - p, s - p);
  const double d3 = cross2(s - r, p - r), d4 = cross2(s - r, q - r);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool overlap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (detail::insidePolygon(a, b.front()) || detail::insidePolygon(b, a.front())) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segmentsCross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return false;
}

/// The joint with tubes[chordIndex] as its chord.
Result<FoundJoint> jointWithChord(const std::vector<FoundTube>& tubes, std::size_t chordIndex, TubeSource source,
                                  const JointFromTubesSettings& settings) {
  FoundJoint joint;
  joint.source = source;
  joint.chord = tubes[chordIndex];
  joint.chord.axis = chordDirection(joint.chord);
  const FoundTube& chord = joint.chord;
  const double R = chord.radius;
  const Eigen::Vector3d x = chord.axis;

  struct Candidate {
    FoundTube tube;
    std::size_t index;
    double along;    ///< origin's x in the chord frame
    double azimuth;  ///< around the chord axis from a fixed reference
  };
  std::vector<Candidate> braces;
  std::vector<std::string> reasons;
  // A fixed reference around the chord axis for the order: the part's z (or y) across it.
  Eigen::Vector3d ref = Eigen::Vector3d::UnitZ() - x.z() * x;
  if (ref.norm() < 0.1) ref = Eigen::Vector3d::UnitY() - x.y() * x;
  ref.normalize();
  const Eigen::Vector3d ref2 = x.cross(ref);
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    if (i == chordIndex) continue;
    FoundTube t = tubes[i];
    const std::string name = tubeName(i, t);
    Eigen::Vector3d d = t.axis.normalized();
    const double cosAngle = std::abs(d.dot(x));
    if (cosAngle > std::cos(settings.minBraceAngle)) {
      reasons.push_back(name + " is parallel to the chord");
      continue;
    }
    const bool round = !t.rectangular() && !chord.rectangular();
    if (round && t.radius >= R)
      return Error::invalid("joint: " + name + " is as wide as the chord (radius " + mmText(R) +
                            " mm): which one is the chord is ambiguous");
    // Closest approach of the two axes: the chord's at lambda, the tube's at mu from axisPoint.
    const Eigen::Vector3d w = t.axisPoint - chord.axisPoint;
    const double b = d.dot(x);
    const double denom = 1.0 - b * b;
    const double mu = (b * w.dot(x) - w.dot(d)) / denom;
    const double lambda = (w.dot(x) - b * w.dot(d)) / denom;
    const double offset = ((t.axisPoint + mu * d) - (chord.axisPoint + lambda * x)).norm();
    if (mu > 0.0) d = -d;  // the chord behind the brace: its axis points away from the chord
    t.axis = d;
    if (offset > R + t.radius) {
      reasons.push_back(name + " does not touch the chord: its axis passes " + mmText(offset) + " mm from the chord axis");
      continue;
    }
    if (round && offset + t.radius > R + settings.endTolerance)
      return Error::invalid("joint: " + name + " is eccentric by " + mmText(offset) +
                            " mm and overhangs the chord: a brace must land whole on the chord (offset + radius <= " +
                            mmText(R) + " mm, the chord radius)");
    auto pair = onChord(chord, t);
    if (!pair) return pair.error().withContext("joint: " + name);
    const BraceAxis& a = pair->braces.front();
    if (!round) {
      if (const double over = braceOverhang(*pair, a); over > settings.endTolerance)
        return Error::invalid("joint: " + name + " overhangs the chord" +
                              (chord.rectangular() ? std::string("'s face") : std::string()) + " by " + mmText(over) +
                              " mm: a brace must land whole on " +
                              (chord.rectangular() ? "one face of the chord" : "the chord"));
    }
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < 72; ++k) {
      const double tk = 2.0 * kPi * k / 72.0;
      const double s = round ? seamAxialCoordinate(a, a.outerRadius, R, tk)
                             : (outerSeamPoint(*pair, a, tk).position - a.origin).dot(a.d);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    const double nearEnd = a.length - 2.0 * t.halfLength;
    const double size = t.rectangular() ? std::min(t.halfWidth, t.halfHeight) : t.radius;
    const double tol = settings.endTolerance + settings.endToleranceFraction * size;
    if (nearEnd < lo - tol) {
      reasons.push_back(name + " reaches " + mmText(lo - nearEnd) + " mm into the chord (a through-tube, not a brace ending on it)");
      continue;
    }
    if (nearEnd > hi + tol) {
      reasons.push_back(name + " ends " + mmText(nearEnd - hi) + " mm short of the chord surface");
      continue;
    }
    if (std::abs(a.origin.x()) > chord.halfLength + tol) {
      reasons.push_back(name + " meets the chord's axis beyond the chord's end");
      continue;
    }
    const Eigen::Vector3d o = a.origin;  // chord frame; its x does not depend on the frame's z
    const Eigen::Vector3d across = d - d.dot(x) * x;
    double azimuth = std::atan2(across.dot(ref2), across.dot(ref));
    if (azimuth < 0.0) azimuth += 2.0 * kPi;
    braces.push_back({t, i, o.x(), azimuth});
  }
  if (braces.empty()) {
    std::string why;
    for (const auto& r : reasons) why += (why.empty() ? "" : "; ") + r;
    return Error::failed("joint: no tube ends on the chord (" + tubeName(chordIndex, chord) + "): " + why);
  }
  std::stable_sort(braces.begin(), braces.end(), [](const Candidate& p, const Candidate& q) {
    const double px = std::round(p.along * 1e3), qx = std::round(q.along * 1e3);
    return px != qx ? px < qx : p.azimuth < q.azimuth;
  });
  for (const auto& c : braces) joint.braces.push_back(c.tube);

  // Brace on brace: their footprints on the chord must not intersect.
  auto geometry = jointGeometry(joint);
  if (!geometry) return geometry.error().withContext("joint");
  for (std::size_t i = 0; i < geometry->braces.size(); ++i)
    for (std::size_t j = i + 1; j < geometry->braces.size(); ++j) {
      const BraceAxis& a = geometry->braces[i];
      const double reference = footprintAzimuth(*geometry, a);
      if (overlap(footprint(*geometry, a, reference), footprint(*geometry, geometry->braces[j], reference)))
        return Error::invalid("joint: the footprints on the chord of brace " + std::to_string(i) + " (" +
                              tubeName(braces[i].index, braces[i].tube) + ") and brace " + std::to_string(j) + " (" +
                              tubeName(braces[j].index, braces[j].tube) +
                              ") overlap: a brace landing on another brace is not supported");
    }
  for (const auto& r : reasons) diagnostics::warning("geometry", "joint: left out: " + r);
  return joint;
}

}  // namespace

double braceOverhang(const JointGeometry& g, const BraceAxis& a) {
  double worst = -1e300;
  for (int k = 0; k < kFootprintPoints; ++k) {
    const double t = 2.0 * kPi * k / kFootprintPoints;
    if (!g.chordRectangular()) {
      const Eigen::Vector3d q = outerSeamPoint(g, a, t).position;  // on the generator
      const Eigen::Vector2d d = Eigen::Vector2d(a.d.y(), a.d.z()).normalized();
      const double distance = std::abs(d.x() * q.z() - d.y() * q.y());
      worst = std::max(worst, distance - g.chordRadius);
    } else {
      // the in-section axis along the landing face (the face's normal is the other one)
      const int across = 3 - landingFaceAxis(g, a);
      worst = std::max(worst, std::abs(outerSeamPoint(g, a, t).position[across]) - g.chordHalfSides[across - 1]);
    }
  }
  return worst;
}

Result<FoundJoint> jointFromTubes(const std::vector<FoundTube>& tubes, TubeSource source,
                                  const JointFromTubesSettings& settings) {
  if (tubes.empty()) return Error::failed("joint: no tube found");
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    const FoundTube& t = tubes[i];
    if (!t.axisPoint.allFinite() || !t.axis.allFinite() || t.axis.norm() < 1e-9 || !(t.radius > 0.0) ||
        !std::isfinite(t.radius) || !(t.halfLength > 0.0) || !std::isfinite(t.halfLength))
      return Error::invalid("joint: tube " + std::to_string(i) + " is not a finite cylinder with a positive radius and length");
  }
  if (tubes.size() == 1)
    return Error::failed("joint: only one tube found (" + tubeName(0, tubes[0]) +
                         "): a joint needs a chord and at least one brace");
  std::size_t chordIndex = 0;
  for (std::size_t i = 1; i < tubes.size(); ++i) {
    const FoundTube& a = tubes[i];
    const FoundTube& b = tubes[chordIndex];
    // Rectangular tubes as wide as each other (a matched connection, fitted sides equal within
    // 0.1 %): the longer is the chord.
    const bool matched = a.rectangular() && b.rectangular() && std::abs(a.radius - b.radius) <= 1e-3 * b.radius;
    if (matched ? a.halfLength > b.halfLength
                : a.radius > b.radius || (a.radius == b.radius && a.halfLength > b.halfLength))
      chordIndex = i;
  }
  auto joint = jointWithChord(tubes, chordIndex, source, settings);
  if (joint || !tubes[chordIndex].rectangular()) return joint;
  // A rectangular tube, the widest around, may not be the chord (its long side may stand across
  // a squarer chord or a pipe): the others, widest first, whose braces land on them.
  std::vector<std::size_t> others;
  for (std::size_t i = 0; i < tubes.size(); ++i)
    if (i != chordIndex) others.push_back(i);
  std::stable_sort(others.begin(), others.end(), [&](std::size_t p, std::size_t q) { return tubes[p].radius > tubes[q].radius; });
  for (std::size_t i : others)
    if (auto other = jointWithChord(tubes, i, source, settings)) return other;
  return joint;
}

}  // namespace weldcell::geometry
