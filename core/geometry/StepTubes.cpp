#include "geometry/StepTubes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace weldcell::geometry {
namespace {

std::string str(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string str(const Eigen::Vector3d& p) { return "(" + str(p.x()) + ", " + str(p.y()) + ", " + str(p.z()) + ")"; }

std::string describe(const FoundTube& t) { return "r = " + str(t.radius) + " m, axis through " + str(t.axisPoint); }

void note(std::vector<std::string>* notes, std::string text) {
  if (notes != nullptr) notes->push_back(std::move(text));
}

/// The direction with its largest component positive (both senses of one axis give one line).
Eigen::Vector3d canonicalAxis(const Eigen::Vector3d& d) {
  Eigen::Index i = 0;
  d.cwiseAbs().maxCoeff(&i);
  return d[i] < 0 ? Eigen::Vector3d(-d) : d;
}

double distanceToLine(const Eigen::Vector3d& p, const Eigen::Vector3d& linePoint, const Eigen::Vector3d& lineDir) {
  const Eigen::Vector3d w = p - linePoint;
  return (w - w.dot(lineDir) * lineDir).norm();
}

struct AxisLine {
  Eigen::Vector3d point;
  Eigen::Vector3d dir;
};

/// Faces of one axis line, one radius and one connected extent.
struct Cluster {
  double radius = 0.0;
  double from = 0.0;
  double to = 0.0;
  std::size_t faces = 0;
  std::size_t concaveFaces = 0;
};

/// The points of the two lines nearest each other: parameters along each from its point.
struct NearestPoints {
  double alongChord = 0.0;
  double alongBrace = 0.0;
  bool parallel = false;
};

NearestPoints nearestPoints(const Eigen::Vector3d& c0, const Eigen::Vector3d& c, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& d) {
  const Eigen::Vector3d w = p0 - c0;
  const double b = c.dot(d);
  const double denom = 1.0 - b * b;
  if (denom < 1e-18) return {0.0, 0.0, true};
  const double dc = c.dot(w);
  const double e = d.dot(w);
  return {(dc - b * e) / denom, (b * dc - e) / denom, false};
}

/// A brace candidate with what the checks and the order need.
struct BraceCandidate {
  FoundTube tube;
  BraceAxis axis;
  double alongChord = 0.0;  ///< where its axis comes nearest the chord axis
  double around = 0.0;      ///< [rad] its direction around the chord axis
  std::vector<Eigen::Vector3d> seam;
};

Eigen::Vector3d perpendicular(const Eigen::Vector3d& c) {
  const Eigen::Vector3d helper = std::abs(c.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return (helper - helper.dot(c) * c).normalized();
}

bool insideBrace(const Eigen::Vector3d& q, const BraceAxis& axis, double tolerance) {
  const Eigen::Vector3d v = q - axis.origin;
  const double along = v.dot(axis.d);
  return along > 0.0 && (v - along * axis.d).norm() < axis.outerRadius - tolerance;
}

}  // namespace

std::vector<FoundTube> groupCylinderFaces(const std::vector<CylinderFace>& faces, const TubeFindOptions& options,
                                          std::vector<std::string>* notes) {
  std::vector<AxisLine> lines;
  std::vector<std::vector<Cluster>> entries;  // per line, one entry per face first
  for (const CylinderFace& f : faces) {
    const double n = f.axis.norm();
    if (!(f.radius > 0.0) || !std::isfinite(f.radius) || !(n > 0.0) || !f.axisPoint.allFinite() || !f.axis.allFinite() ||
        !std::isfinite(f.from) || !std::isfinite(f.to)) {
      note(notes, "a degenerate cylindrical face (radius " + str(f.radius) + " m) of part " + std::to_string(f.part) +
                      ": left out");
      continue;
    }
    Eigen::Vector3d d = f.axis / n;
    double from = std::min(f.from, f.to) * n;
    double to = std::max(f.from, f.to) * n;
    const Eigen::Vector3d cd = canonicalAxis(d);
    if (cd.dot(d) < 0) {
      d = cd;
      std::swap(from, to);
      from = -from;
      to = -to;
    }
    std::size_t li = 0;
    for (; li < lines.size(); ++li)
      if (lines[li].dir.cross(d).norm() <= options.angleTolerance &&
          distanceToLine(f.axisPoint, lines[li].point, lines[li].dir) <= options.coaxialTolerance)
        break;
    if (li == lines.size()) {
      lines.push_back({f.axisPoint, d});
      entries.emplace_back();
    }
    const double s = (f.axisPoint - lines[li].point).dot(lines[li].dir);
    entries[li].push_back({f.radius, s + from, s + to, 1, f.concave ? 1u : 0u});
  }

  std::vector<FoundTube> tubes;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    auto& es = entries[li];
    // Largest radius first; within one radius (tolerance) by start of extent.
    std::sort(es.begin(), es.end(), [](const Cluster& a, const Cluster& b) { return a.radius > b.radius; });
    std::vector<Cluster> clusters;
    for (std::size_t i = 0; i < es.size();) {
      std::size_t j = i + 1;
      while (j < es.size() && es[i].radius - es[j].radius <= options.radiusTolerance) ++j;
      std::vector<Cluster> same(es.begin() + static_cast<std::ptrdiff_t>(i), es.begin() + static_cast<std::ptrdiff_t>(j));
      std::sort(same.begin(), same.end(), [](const Cluster& a, const Cluster& b) { return a.from < b.from; });
      Cluster current = same.front();
      double radiusSum = current.radius;
      auto flush = [&] {
        current.radius = radiusSum / static_cast<double>(current.faces);
        clusters.push_back(current);
      };
      for (std::size_t k = 1; k < same.size(); ++k) {
        if (same[k].from <= current.to + options.coaxialTolerance) {
          current.to = std::max(current.to, same[k].to);
          current.faces += same[k].faces;
          current.concaveFaces += same[k].concaveFaces;
          radiusSum += same[k].radius;
        } else {
          flush();
          current = same[k];
          radiusSum = current.radius;
        }
      }
      flush();
      i = j;
    }
    std::vector<Cluster> kept;
    for (const Cluster& cl : clusters) {
      const Eigen::Vector3d mid = lines[li].point + 0.5 * (cl.from + cl.to) * lines[li].dir;
      if (cl.concaveFaces == cl.faces) {
        note(notes, "a bore (concave cylinder) of r = " + str(cl.radius) + " m, axis through " + str(mid) + ": left out");
        continue;
      }
      const bool within = std::any_of(kept.begin(), kept.end(), [&](const Cluster& outer) {
        return outer.radius > cl.radius + options.radiusTolerance &&
               std::min(outer.to, cl.to) - std::max(outer.from, cl.from) > options.coaxialTolerance;
      });
      if (within) {
        note(notes, "an inner cylinder of r = " + str(cl.radius) + " m inside a wider one, axis through " + str(mid) +
                        ": left out (a bore)");
        continue;
      }
      kept.push_back(cl);
    }
    std::sort(kept.begin(), kept.end(), [](const Cluster& a, const Cluster& b) { return a.from < b.from; });
    for (const Cluster& cl : kept) {
      FoundTube t;
      t.axis = lines[li].dir;
      t.axisPoint = lines[li].point + 0.5 * (cl.from + cl.to) * t.axis;
      t.radius = cl.radius;
      t.halfLength = 0.5 * (cl.to - cl.from);
      t.residual = 0.0;
      t.support = cl.faces;
      tubes.push_back(t);
    }
  }
  return tubes;
}

std::optional<Eigen::Vector3d> analyticSeamPoint(const FoundTube& chord, const BraceAxis& axis, double radius,
                                                 double t) {
  const Eigen::Vector3d c = chord.axis.normalized();
  const Eigen::Vector3d u = radius * (std::cos(t) * axis.e1 + std::sin(t) * axis.e2);
  const Eigen::Vector3d m = axis.origin + u - chord.axisPoint;
  const Eigen::Vector3d mp = m - m.dot(c) * c;
  const Eigen::Vector3d dp = axis.d - axis.d.dot(c) * c;
  const double A = dp.squaredNorm();
  const double B = mp.dot(dp);
  const double C = mp.squaredNorm() - chord.radius * chord.radius;
  const double disc = B * B - A * C;
  if (A < 1e-18 || disc < 0.0) return std::nullopt;
  const double a = (-B + std::sqrt(disc)) / A;
  return Eigen::Vector3d(axis.origin + a * axis.d + u);
}

Result<BraceAxis> braceAxis(const FoundJoint& joint, std::size_t brace) {
  if (brace >= joint.braces.size())
    return Error::invalid("brace " + std::to_string(brace) + ": out of range (the joint has " +
                          std::to_string(joint.braces.size()) + " braces)");
  const FoundTube& b = joint.braces[brace];
  const double cn = joint.chord.axis.norm();
  const double dn = b.axis.norm();
  if (!(cn > 0.0) || !(dn > 0.0)) return Error::invalid("brace " + std::to_string(brace) + ": an axis of zero length");
  const Eigen::Vector3d c = joint.chord.axis / cn;
  const Eigen::Vector3d d = b.axis / dn;
  const NearestPoints np = nearestPoints(joint.chord.axisPoint, c, b.axisPoint, d);
  if (np.parallel) return Error::invalid("brace " + std::to_string(brace) + ": parallel to the chord");
  BraceAxis axis;
  axis.origin = b.axisPoint + np.alongBrace * d;
  axis.d = d;
  const double lean = d.dot(c);
  const Eigen::Vector3d towards = lean < -1e-12 ? Eigen::Vector3d(-c) : c;
  axis.e1 = (towards - towards.dot(d) * d).normalized();
  axis.e2 = d.cross(axis.e1);
  axis.outerRadius = b.radius;
  axis.innerRadius = 0.0;
  axis.length = (b.axisPoint - axis.origin).dot(d) + b.halfLength;
  axis.angle = std::acos(std::min(1.0, std::abs(lean)));
  return axis;
}

Result<FoundJoint> findJoint(const std::vector<FoundTube>& tubes, TubeSource source, const TubeFindOptions& options,
                             std::vector<std::string>* notes) {
  if (tubes.empty()) return Error::notFound("no tube: no cylindrical face found");
  std::size_t ci = 0;
  for (std::size_t i = 1; i < tubes.size(); ++i) {
    const bool wider = tubes[i].radius > tubes[ci].radius + options.radiusTolerance;
    const bool asWide = std::abs(tubes[i].radius - tubes[ci].radius) <= options.radiusTolerance;
    if (wider || (asWide && tubes[i].halfLength > tubes[ci].halfLength)) ci = i;
  }
  FoundJoint joint;
  joint.source = source;
  joint.chord = tubes[ci];
  joint.chord.axis.normalize();
  const FoundTube& chord = joint.chord;
  const Eigen::Vector3d c = chord.axis;
  const Eigen::Vector3d u1 = perpendicular(c);
  const Eigen::Vector3d u2 = c.cross(u1);
  const double R = chord.radius;
  const double tol = options.surfaceTolerance;

  std::vector<BraceCandidate> braces;
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    if (i == ci) continue;
    const FoundTube& t = tubes[i];
    const std::string name = "tube " + std::to_string(i) + " (" + describe(t) + ")";
    if (t.radius >= R - options.radiusTolerance) {
      note(notes, name + ": as wide as the chord, not a brace: left out");
      continue;
    }
    Eigen::Vector3d d = t.axis.normalized();
    const double sinAngle = std::min(1.0, c.cross(d).norm());
    if (std::asin(sinAngle) < options.minBraceAngle) {
      note(notes, name + ": parallel to the chord axis, not a brace: left out");
      continue;
    }
    const NearestPoints np = nearestPoints(chord.axisPoint, c, t.axisPoint, d);
    const Eigen::Vector3d onChord = chord.axisPoint + np.alongChord * c;
    const Eigen::Vector3d onBrace = t.axisPoint + np.alongBrace * d;
    const double offset = (onBrace - onChord).norm();
    if (offset > R - t.radius + tol) {
      note(notes, name + ": its axis passes " + str(offset) + " m from the chord axis, more than R - r: not a brace: left out");
      continue;
    }
    // Extent along d measured from the point nearest the chord axis; d away from the chord.
    double nearEnd = -np.alongBrace - t.halfLength;
    double farEnd = -np.alongBrace + t.halfLength;
    if (std::abs(nearEnd) > std::abs(farEnd)) {
      d = -d;
      std::swap(nearEnd, farEnd);
      nearEnd = -nearEnd;
      farEnd = -farEnd;
    }
    FoundTube bt = t;
    bt.axis = d;
    FoundJoint one;
    one.chord = chord;
    one.braces = {bt};
    auto axis = braceAxis(one, 0);
    if (!axis) {
      note(notes, name + ": " + axis.error().message + ": left out");
      continue;
    }
    BraceCandidate cand{bt, *axis, np.alongChord, std::atan2(d.dot(u2), d.dot(u1)), {}};
    double aMax = -1e300;
    double footMin = 1e300;
    double footMax = -1e300;
    bool missed = false;
    constexpr int kSamples = 360;
    for (int k = 0; k < kSamples && !missed; ++k) {
      const auto q = analyticSeamPoint(chord, *axis, t.radius, 2.0 * std::numbers::pi * k / kSamples);
      if (!q) {
        missed = true;
        break;
      }
      aMax = std::max(aMax, (*q - axis->origin).dot(d));
      const double along = (*q - chord.axisPoint).dot(c);
      footMin = std::min(footMin, along);
      footMax = std::max(footMax, along);
      cand.seam.push_back(*q);
    }
    if (missed) {
      note(notes, name + ": its cylinder misses the chord's: not a brace: left out");
      continue;
    }
    if (nearEnd < -tol) {
      note(notes, name + ": passes through the chord axis (a through member, not a brace ending on the chord): left out");
      continue;
    }
    if (nearEnd > aMax + tol) {
      note(notes, name + ": its end is " + str(nearEnd - aMax) + " m off the chord's surface: not a brace: left out");
      continue;
    }
    if (farEnd <= aMax + tol) {
      note(notes, name + ": does not stand out of the chord: not a brace: left out");
      continue;
    }
    if (footMin < -chord.halfLength - tol || footMax > chord.halfLength + tol) {
      note(notes, name + ": its footprint on the chord runs past the chord's end: not a brace: left out");
      continue;
    }
    braces.push_back(std::move(cand));
  }
  if (braces.empty())
    return Error::notFound("no brace: no tube narrower than the chord (" + describe(chord) + ") ends on its surface");

  // Along the chord axis, then around it (positions closer than the tolerance count as equal).
  std::stable_sort(braces.begin(), braces.end(), [tol](const BraceCandidate& a, const BraceCandidate& b) {
    const double ka = std::round(a.alongChord / std::max(tol, 1e-12));
    const double kb = std::round(b.alongChord / std::max(tol, 1e-12));
    if (ka != kb) return ka < kb;
    return a.around < b.around;
  });
  for (std::size_t i = 0; i < braces.size(); ++i)
    for (std::size_t j = i + 1; j < braces.size(); ++j) {
      const auto inJ = std::any_of(braces[i].seam.begin(), braces[i].seam.end(),
                                   [&](const Eigen::Vector3d& q) { return insideBrace(q, braces[j].axis, tol); });
      const auto inI = std::any_of(braces[j].seam.begin(), braces[j].seam.end(),
                                   [&](const Eigen::Vector3d& q) { return insideBrace(q, braces[i].axis, tol); });
      if (inJ || inI)
        return Error::invalid("brace " + std::to_string(i) + " (" + describe(braces[i].tube) + ") and brace " +
                              std::to_string(j) + " (" + describe(braces[j].tube) +
                              ") overlap on the chord: their footprints cross, so neither seam is whole");
    }
  for (auto& b : braces) joint.braces.push_back(b.tube);
  return joint;
}

}  // namespace weldcell::geometry
