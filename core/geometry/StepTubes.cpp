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

}  // namespace weldcell::geometry
