#include "geometry/TubeFit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include "common/Units.hpp"
#include "geometry/SurfaceSampling.hpp"
#include "geometry/detail/CylinderLeastSquares.hpp"
#include "geometry/detail/MmText.hpp"
#include "geometry/detail/SplitMix.hpp"

namespace weldcell::geometry {
namespace {

using detail::Cylinder;

using detail::mmText;

/// What a supporting sample must satisfy, from the settings.
struct SupportTest {
  double distance = 0.0;
  double cosRadial = 0.0;  ///< |n . radial| at least this
  double sinAxial = 0.0;   ///< |n . axis| at most this

  [[nodiscard]] bool supports(const Cylinder& c, const SurfaceSample& s) const {
    const Eigen::Vector3d w = s.position - c.point;
    const Eigen::Vector3d perp = w - w.dot(c.axis) * c.axis;
    const double rho = perp.norm();
    if (std::abs(rho - c.radius) > distance || rho <= 0.0) return false;
    if (std::abs(s.normal.dot(c.axis)) > sinAxial) return false;
    return std::abs(s.normal.dot(perp)) >= cosRadial * rho;
  }
};

/// The cylinder through two samples with their normals, if they determine one.
bool hypothesis(const SurfaceSample& a, const SurfaceSample& b, Cylinder& out) {
  const Eigen::Vector3d axis = a.normal.cross(b.normal);
  const double sinAngle = axis.norm();
  if (sinAngle < 0.17) return false;  // normals within 10 deg: the axis is ill-determined
  out.axis = axis / sinAngle;
  // In the plane across the axis: a.position + s a.normal = b.position + t b.normal, i.e.
  // s - c t = a.normal . w and c s - t = b.normal . w with c = a.normal . b.normal.
  Eigen::Vector3d w = b.position - a.position;
  w -= w.dot(out.axis) * out.axis;
  const double c = a.normal.dot(b.normal);
  const double wa = a.normal.dot(w);
  const double wb = -b.normal.dot(w);
  const double det = 1.0 - c * c;
  const double s = (wa + c * wb) / det;
  const double t = (c * wa + wb) / det;
  const double ra = std::abs(s);
  const double rb = std::abs(t);
  out.point = a.position + s * a.normal;
  out.radius = 0.5 * (ra + rb);
  return std::abs(ra - rb) <= 0.2 * out.radius;
}

/// Angular span [rad] of the points around the cylinder's axis, by 36 bins.
double coverage(const Cylinder& c, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d u = c.axis.cross(std::abs(c.axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  u.normalize();
  const Eigen::Vector3d v = c.axis.cross(u);
  std::array<bool, 36> bins{};
  for (const auto& p : points) {
    const Eigen::Vector3d w = p - c.point;
    const double angle = std::atan2(w.dot(v), w.dot(u)) + units::kPi;
    bins[std::min<std::size_t>(35, static_cast<std::size_t>(angle / (2.0 * units::kPi) * 36.0))] = true;
  }
  return 2.0 * units::kPi * static_cast<double>(std::count(bins.begin(), bins.end(), true)) / 36.0;
}

FoundTube tubeOf(const Cylinder& c, const std::vector<Eigen::Vector3d>& points) {
  double lo = 1e300, hi = -1e300;
  for (const auto& p : points) {
    const double s = (p - c.point).dot(c.axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  FoundTube t;
  t.axis = c.axis;
  Eigen::Index largest = 0;
  t.axis.cwiseAbs().maxCoeff(&largest);
  if (t.axis[largest] < 0.0) t.axis = -t.axis;
  t.axisPoint = c.point + 0.5 * (lo + hi) * c.axis;
  t.radius = c.radius;
  t.halfLength = 0.5 * (hi - lo);
  t.residual = detail::rmsDistance(points, c);
  t.support = points.size();
  return t;
}

Status checkSettings(const TubeFitSettings& s) {
  if (s.samples < 1000 || s.samples > 5'000'000) return Error::invalid("samples: must be in 1000..5000000");
  if (!(s.inlierDistance > 0.0) || !std::isfinite(s.inlierDistance))
    return Error::invalid("inlierDistance: must be a positive length [m]");
  if (!(s.normalTolerance > 0.0 && s.normalTolerance < 0.5 * units::kPi))
    return Error::invalid("normalTolerance: must be within (0, 90) deg");
  if (s.hypotheses < 10) return Error::invalid("hypotheses: must be at least 10");
  if (s.maxCylinders < 1) return Error::invalid("maxCylinders: must be at least 1");
  if (!(s.minSupportFraction >= 0.0 && s.minSupportFraction < 1.0))
    return Error::invalid("minSupportFraction: must be in [0, 1)");
  if (!(s.minRadius > 0.0)) return Error::invalid("minRadius: must be a positive length [m]");
  return {};
}

}  // namespace

Result<std::vector<FoundTube>> fitTubes(const TriangleMesh& mesh, const TubeFitSettings& settings,
                                        const Progress& progress) {
  if (auto s = checkSettings(settings); !s) return s.error();
  if (mesh.empty()) return Error::invalid("tube fit: the mesh has no triangles");
  const std::vector<SurfaceSample> samples = sampleSurface(mesh, settings.samples, settings.seed);
  if (samples.empty()) return Error::invalid("tube fit: the mesh has no surface (every triangle is degenerate)");
  const Eigen::AlignedBox3d box = mesh.bounds();
  const double diagonal = box.diagonal().norm();
  const double maxRadius = 0.5 * diagonal;
  const double pairRadius = std::max(0.2 * diagonal, 20.0 * settings.inlierDistance);
  const double spacing = std::sqrt(mesh.surfaceArea() / static_cast<double>(samples.size()));
  const std::size_t minSupport = std::max(
      settings.minSupport,
      static_cast<std::size_t>(settings.minSupportFraction * static_cast<double>(samples.size())));
  const SupportTest test{settings.inlierDistance, std::cos(settings.normalTolerance), std::sin(settings.normalTolerance)};
  detail::SplitMix rng(settings.seed ^ 0x5DEECE66Dull);

  std::vector<std::size_t> remaining(samples.size());
  std::iota(remaining.begin(), remaining.end(), std::size_t{0});
  struct Found {
    Cylinder cylinder;
    FoundTube tube;
  };
  std::vector<Found> found;
  std::size_t bestFailedSupport = 0;
  std::size_t notRound = 0;       // candidates with support that do not go round their axis
  double bestNotRoundSpan = 0.0;  // [rad] the widest of them
  for (int round = 0; round < settings.maxCylinders && remaining.size() >= minSupport; ++round) {
    progress.report(1.0 - static_cast<double>(remaining.size()) / static_cast<double>(samples.size()),
                    "fitting cylinders");
    // Hypotheses scored on a subset of the remaining samples.
    std::vector<std::size_t> subset;
    const std::size_t subsetSize = std::min<std::size_t>(remaining.size(), 4000);
    subset.reserve(subsetSize);
    for (std::size_t k = 0; k < subsetSize; ++k) subset.push_back(remaining[rng.index(remaining.size())]);
    Cylinder best;
    std::size_t bestScore = 0;
    for (int h = 0; h < settings.hypotheses; ++h) {
      if (h % 256 == 0 && progress.cancelled()) return Error::cancelled();
      const SurfaceSample& a = samples[remaining[rng.index(remaining.size())]];
      const SurfaceSample* b = nullptr;
      for (int tries = 0; tries < 32 && !b; ++tries) {
        const SurfaceSample& c = samples[remaining[rng.index(remaining.size())]];
        if ((c.position - a.position).norm() <= pairRadius) b = &c;
      }
      Cylinder c;
      if (!b || !hypothesis(a, *b, c)) continue;
      if (c.radius < settings.minRadius || c.radius > maxRadius) continue;
      std::size_t score = 0;
      for (std::size_t i : subset) score += test.supports(c, samples[i]) ? 1u : 0u;
      if (score > bestScore) {
        bestScore = score;
        best = c;
      }
    }
    if (bestScore == 0) break;
    // Refine on every supporting sample, take them again, refine again.
    std::vector<std::size_t> inliers;
    std::vector<Eigen::Vector3d> points;
    auto collect = [&](const Cylinder& c) {
      inliers.clear();
      points.clear();
      for (std::size_t i : remaining)
        if (test.supports(c, samples[i])) {
          inliers.push_back(i);
          points.push_back(samples[i].position);
        }
    };
    collect(best);
    for (int pass = 0; pass < 3 && points.size() >= 6; ++pass) {
      best = detail::refineCylinder(points, best);
      collect(best);
    }
    if (inliers.size() < minSupport) {
      bestFailedSupport = std::max(bestFailedSupport, inliers.size());
      break;
    }
    // Whatever happens to this cylinder, its samples are explained.
    std::vector<bool> used(samples.size(), false);
    for (std::size_t i : inliers) used[i] = true;
    std::erase_if(remaining, [&](std::size_t i) { return used[i]; });
    if (best.radius < settings.minRadius || best.radius > maxRadius) continue;
    // Split along the axis where the samples leave a gap (coaxial tubes apart).
    std::vector<std::pair<double, std::size_t>> along;
    along.reserve(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) along.emplace_back((points[k] - best.point).dot(best.axis), k);
    std::sort(along.begin(), along.end());
    const double gap = std::max(0.5 * best.radius, 10.0 * spacing);
    std::vector<std::vector<Eigen::Vector3d>> parts(1);
    for (std::size_t k = 0; k < along.size(); ++k) {
      if (k > 0 && along[k].first - along[k - 1].first > gap) parts.emplace_back();
      parts.back().push_back(points[along[k].second]);
    }
    for (const auto& part : parts) {
      if (part.size() < minSupport) continue;
      const Cylinder c = parts.size() == 1 ? best : detail::refineCylinder(part, best);
      if (const double span = coverage(c, part); span < settings.minCoverage) {
        ++notRound;
        bestNotRoundSpan = std::max(bestNotRoundSpan, span);
        continue;
      }
      found.push_back({c, tubeOf(c, part)});
    }
  }
  if (progress.cancelled()) return Error::cancelled();

  // Bores: smaller, coaxial and within a tube's extent. The nearest one gives the wall.
  std::vector<bool> bore(found.size(), false);
  for (std::size_t i = 0; i < found.size(); ++i)
    for (std::size_t j = 0; j < found.size(); ++j) {
      const FoundTube& outer = found[i].tube;
      const FoundTube& inner = found[j].tube;
      if (i == j || inner.radius >= outer.radius - settings.inlierDistance) continue;
      if (std::abs(outer.axis.dot(inner.axis)) < std::cos(units::degToRad(3.0))) continue;
      const Eigen::Vector3d w = inner.axisPoint - outer.axisPoint;
      const double s = w.dot(outer.axis);
      if ((w - s * outer.axis).norm() > std::max(0.05 * outer.radius, 2.0 * settings.inlierDistance)) continue;
      if (std::abs(s) > outer.halfLength + settings.inlierDistance) continue;
      bore[j] = true;
      const double wall = outer.radius - inner.radius;
      FoundTube& o = found[i].tube;
      if (o.wallThickness == 0.0 || wall < o.wallThickness) o.wallThickness = wall;
    }
  std::vector<FoundTube> tubes;
  for (std::size_t i = 0; i < found.size(); ++i)
    if (!bore[i]) tubes.push_back(found[i].tube);
  if (tubes.empty() && notRound > 0)
    return Error::failed("tube fit: no round tube: " + std::to_string(notRound) +
                         " candidate cylinder(s) had support but their samples cover at most " +
                         std::to_string(static_cast<int>(std::lround(units::radToDeg(bestNotRoundSpan)))) +
                         " deg around the axis (" +
                         std::to_string(static_cast<int>(std::lround(units::radToDeg(settings.minCoverage)))) +
                         " deg needed): the part's tubes are not cylinders (square or rectangular sections?), "
                         "or too much of their surface is missing");
  if (tubes.empty())
    return Error::failed("tube fit: no cylinder with enough support (the best had " +
                         std::to_string(bestFailedSupport) + " of " + std::to_string(samples.size()) +
                         " surface samples within " + mmText(settings.inlierDistance) + " mm, " +
                         std::to_string(minSupport) + " needed): the part has no tube, or too much of it is missing");
  std::stable_sort(tubes.begin(), tubes.end(), [](const FoundTube& a, const FoundTube& b) {
    return a.radius != b.radius ? a.radius > b.radius : a.support > b.support;
  });
  progress.report(1.0, "cylinders fitted");
  return tubes;
}

}  // namespace weldcell::geometry
