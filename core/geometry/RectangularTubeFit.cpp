#include "geometry/RectangularTubeFit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "geometry/detail/PointInPolygon.hpp"

namespace weldcell::geometry {
namespace {

std::string ratioText(double r) {
  std::ostringstream s;
  s.precision(3);
  s << r;
  return s.str();
}

/// A direction shared by faces of the mesh (unsigned) and the area of those faces.
struct Direction {
  Eigen::Vector3d n;
  double area = 0.0;
};

/// The faces' normal directions, largest area first; those under 0.2 % of the area are dropped
/// (a small brace's faces on a long chord hold about 1 %). Meshes of more than 200,000 triangles
/// are read at an even stride (directions are a statistic of the whole).
std::vector<Direction> dominantDirections(const TriangleMesh& mesh, double cosTolerance) {
  constexpr std::size_t kMaxFaces = 200'000;
  const std::size_t stride = (mesh.triangleCount() + kMaxFaces - 1) / kMaxFaces;
  std::vector<std::pair<double, Eigen::Vector3d>> faces;
  faces.reserve(std::min(mesh.triangleCount(), kMaxFaces));
  double total = 0.0;
  for (std::size_t i = 0; i < mesh.triangleCount(); i += std::max<std::size_t>(1, stride)) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3d c = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double area = 0.5 * c.norm();
    if (!(area > 0.0)) continue;
    faces.emplace_back(area, c.normalized());
    total += area;
  }
  std::stable_sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Direction> dirs;
  for (const auto& [area, n] : faces) {
    bool joined = false;
    for (auto& d : dirs)
      if (std::abs(d.n.dot(n)) >= cosTolerance) {
        d.area += area;
        joined = true;
        break;
      }
    if (!joined && dirs.size() < 64) dirs.push_back({n, area});
  }
  std::erase_if(dirs, [&](const Direction& d) { return d.area < 0.002 * total; });
  std::stable_sort(dirs.begin(), dirs.end(), [](const Direction& a, const Direction& b) { return a.area > b.area; });
  return dirs;
}

/// A candidate tube axis with the two face directions across it.
struct AxisFrame {
  Eigen::Vector3d axis, u, v;
};

/// The axes across perpendicular pairs of directions, those of the largest faces first (the pair's
/// smaller area), at most 24.
std::vector<AxisFrame> candidateAxes(const std::vector<Direction>& dirs, double sinTolerance) {
  struct Pair {
    double area;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j)
      if (std::abs(dirs[i].n.dot(dirs[j].n)) <= sinTolerance) pairs.push_back({std::min(dirs[i].area, dirs[j].area), i, j});
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.area > b.area; });
  std::vector<AxisFrame> axes;
  const double cosTolerance = std::sqrt(1.0 - sinTolerance * sinTolerance);
  for (const Pair& p : pairs) {
    if (axes.size() == 24) break;
    Eigen::Vector3d a = dirs[p.i].n.cross(dirs[p.j].n).normalized();
    Eigen::Index largest = 0;
    a.cwiseAbs().maxCoeff(&largest);
    if (a[largest] < 0.0) a = -a;
    bool known = false;
    for (const auto& f : axes) known = known || std::abs(f.axis.dot(a)) >= cosTolerance;
    if (known) continue;
    const Eigen::Vector3d u = (dirs[p.i].n - dirs[p.i].n.dot(a) * a).normalized();
    axes.push_back({a, u, a.cross(u)});
  }
  return axes;
}

/// A closed loop of a cut, in the cut's (u, v) coordinates.
using Loop = std::vector<Eigen::Vector2d>;

/// The closed loops where the plane axis . x = s cuts the mesh. A vertex on the plane counts as
/// below it, so that every edge is cut or not the same way from both its triangles; each cut
/// point is computed from its edge's endpoints in one order (the smaller vertex index first)
/// and keyed by the edge, so neighbouring triangles share it exactly.
std::vector<Loop> cut(const TriangleMesh& mesh, const std::vector<double>& along, const std::vector<std::size_t>& crossing,
                      double s, const AxisFrame& f) {
  std::map<std::pair<int, int>, int> pointOf;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::vector<int>> links;
  auto edgePoint = [&](int i, int j) {
    if (i > j) std::swap(i, j);
    auto [it, inserted] = pointOf.try_emplace({i, j}, static_cast<int>(points.size()));
    if (inserted) {
      const double w = (s - along[static_cast<std::size_t>(i)]) / (along[static_cast<std::size_t>(j)] - along[static_cast<std::size_t>(i)]);
      const Eigen::Vector3d p = mesh.vertices[static_cast<std::size_t>(i)] +
                                w * (mesh.vertices[static_cast<std::size_t>(j)] - mesh.vertices[static_cast<std::size_t>(i)]);
      points.emplace_back(p.dot(f.u), p.dot(f.v));
      links.emplace_back();
    }
    return it->second;
  };
  for (std::size_t t : crossing) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    int ends[2];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      const bool aAbove = along[static_cast<std::size_t>(a)] > s, bAbove = along[static_cast<std::size_t>(b)] > s;
      if (aAbove != bAbove && n < 2) ends[n++] = edgePoint(a, b);
    }
    if (n != 2 || ends[0] == ends[1]) continue;
    links[static_cast<std::size_t>(ends[0])].push_back(ends[1]);
    links[static_cast<std::size_t>(ends[1])].push_back(ends[0]);
  }
  // Chains through points of exactly two links; a chain that closes is a loop.
  std::vector<Loop> loops;
  std::vector<bool> used(points.size(), false);
  for (std::size_t start = 0; start < points.size(); ++start) {
    if (used[start] || links[start].size() != 2) continue;
    Loop loop;
    int previous = -1, at = static_cast<int>(start);
    bool closed = false;
    while (true) {
      const auto& l = links[static_cast<std::size_t>(at)];
      if (used[static_cast<std::size_t>(at)] || l.size() != 2) break;
      used[static_cast<std::size_t>(at)] = true;
      loop.push_back(points[static_cast<std::size_t>(at)]);
      const int next = l[0] != previous ? l[0] : l[1];
      previous = at;
      at = next;
      if (at == static_cast<int>(start)) {
        closed = true;
        break;
      }
    }
    if (closed && loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

double area(const Loop& loop) {
  double a = 0.0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) a += loop[j].x() * loop[i].y() - loop[i].x() * loop[j].y();
  return 0.5 * std::abs(a);
}

/// A rectangle of a cut: centre and half sides in (u, v), and its loop's squared distances to it.
struct Rect {
  Eigen::Vector2d centre, half;
  double squaredResidual = 0.0;  ///< sum over the loop's points
  std::size_t points = 0;
};

bool rectangleOf(const Loop& loop, double fill, double minSide, Rect& out) {
  Eigen::AlignedBox2d box;
  for (const auto& p : loop) box.extend(p);
  const Eigen::Vector2d size = box.sizes();
  if (size.minCoeff() < minSide || area(loop) < fill * size.prod()) return false;
  out.centre = box.center();
  out.half = 0.5 * size;
  out.squaredResidual = 0.0;
  for (const auto& p : loop) {
    const Eigen::Vector2d q = (p - out.centre).cwiseAbs() - out.half;  // <= 0 inside
    const double d = std::max(q.x(), q.y());                          // to the nearest side
    out.squaredResidual += d * d;
  }
  out.points = loop.size();
  return true;
}

bool same(const Rect& a, const Rect& b, double tolerance) {
  const double tol = tolerance + 0.005 * a.half.maxCoeff();
  return (a.centre - b.centre).cwiseAbs().maxCoeff() <= tol && (a.half - b.half).cwiseAbs().maxCoeff() <= tol;
}

/// The same rectangle over cuts first..last of one axis: `latest` the last cut's (a run follows
/// a rectangle that drifts within the tolerance from cut to cut, as where a brace's oblique end
/// truncates its section), `rect` the median of its cuts' once the run is complete.
struct Run {
  Rect rect, latest;
  std::vector<Rect> cuts;
  int first = 0, last = 0;
  double squaredResidual = 0.0;
  std::size_t points = 0;
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The run's rectangle: the per-component median of its cuts' (the full section where most are).
void settle(Run& run) {
  for (int k = 0; k < 2; ++k) {
    std::vector<double> c, h;
    for (const Rect& r : run.cuts) {
      c.push_back(r.centre[k]);
      h.push_back(r.half[k]);
    }
    run.rect.centre[k] = median(c);
    run.rect.half[k] = median(h);
  }
}

struct AxisTubes {
  AxisFrame frame;
  std::vector<std::pair<double, std::size_t>> vertices;  ///< (axis coordinate, index), ascending
  double lo = 0.0, step = 0.0;  ///< the mesh's lowest axis coordinate, the cuts' spacing: cut k at lo + (k + 0.5) step
  std::vector<Run> runs;
};

}  // namespace

double flatFaceShare(const TriangleMesh& mesh, double directionTolerance) {
  const auto dirs = dominantDirections(mesh, std::cos(directionTolerance));
  double total = 0.0;
  for (const auto& t : mesh.triangles)
    total += 0.5 * (mesh.vertices[static_cast<std::size_t>(t[1])] - mesh.vertices[static_cast<std::size_t>(t[0])])
                       .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - mesh.vertices[static_cast<std::size_t>(t[0])])
                       .norm();
  double flat = 0.0;
  for (std::size_t k = 0; k < dirs.size() && k < 8; ++k) flat += dirs[k].area;
  return total > 0.0 ? flat / total : 0.0;
}

Result<std::vector<FoundTube>> fitRectangularTubes(const TriangleMesh& mesh, const RectangularTubeFitSettings& settings,
                                                   const Progress& progress) {
  if (settings.slices < 16 || settings.slices > 4096) return Error::invalid("slices: must be in 16..4096");
  if (!(settings.minLengthRatio > 0.0) || !std::isfinite(settings.minLengthRatio))
    return Error::invalid("minLengthRatio: must be positive");
  if (!(settings.minSide > 0.0) || !std::isfinite(settings.minSide)) return Error::invalid("minSide: must be a positive length [m]");
  if (!(settings.fill > 0.5 && settings.fill <= 1.0)) return Error::invalid("fill: must be in (0.5, 1]");
  if (!(settings.tolerance > 0.0) || !std::isfinite(settings.tolerance))
    return Error::invalid("tolerance: must be a positive length [m]");
  if (!(settings.directionTolerance > 0.0 && settings.directionTolerance < 0.3))
    return Error::invalid("directionTolerance: must be within (0, 0.3) rad");
  if (mesh.empty()) return Error::invalid("rectangular sections: the mesh has no triangles");
  if (!mesh.isValid()) return Error::invalid("rectangular sections: the mesh has an index out of range or a non-finite vertex");

  const auto dirs = dominantDirections(mesh, std::cos(settings.directionTolerance));
  const auto axes = candidateAxes(dirs, std::sin(settings.directionTolerance));
  std::vector<AxisTubes> found;
  std::size_t rectangles = 0;  // rectangle loops seen, for the message
  for (std::size_t ai = 0; ai < axes.size(); ++ai) {
    if (progress.cancelled()) return Error::cancelled();
    progress.report(static_cast<double>(ai) / static_cast<double>(axes.size()), "cutting the mesh into sections");
    const AxisFrame& f = axes[ai];
    std::vector<double> along(mesh.vertexCount());
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
      along[i] = mesh.vertices[i].dot(f.axis);
      lo = std::min(lo, along[i]);
      hi = std::max(hi, along[i]);
    }
    const int n = settings.slices;
    const double step = (hi - lo) / n;
    if (!(step > 0.0)) continue;
    // Each triangle listed at the cuts its extent along the axis spans.
    std::vector<std::vector<std::size_t>> crossing(static_cast<std::size_t>(n));
    auto cutAt = [&](int k) { return lo + (k + 0.5) * step; };
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
      const Eigen::Vector3i& tri = mesh.triangles[t];
      const double a = std::min({along[static_cast<std::size_t>(tri[0])], along[static_cast<std::size_t>(tri[1])], along[static_cast<std::size_t>(tri[2])]});
      const double b = std::max({along[static_cast<std::size_t>(tri[0])], along[static_cast<std::size_t>(tri[1])], along[static_cast<std::size_t>(tri[2])]});
      const int k0 = std::max(0, static_cast<int>(std::floor((a - lo) / step - 0.5)));
      const int k1 = std::min(n - 1, static_cast<int>(std::ceil((b - lo) / step - 0.5)));
      for (int k = k0; k <= k1; ++k)
        if (cutAt(k) >= a && cutAt(k) < b) crossing[static_cast<std::size_t>(k)].push_back(t);
    }
    std::vector<std::vector<Loop>> loops(static_cast<std::size_t>(n));
    std::vector<std::vector<Rect>> rects(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      if (k % 16 == 0 && progress.cancelled()) return Error::cancelled();
      loops[static_cast<std::size_t>(k)] = cut(mesh, along, crossing[static_cast<std::size_t>(k)], cutAt(k), f);
      for (const Loop& l : loops[static_cast<std::size_t>(k)]) {
        Rect r;
        if (rectangleOf(l, settings.fill, settings.minSide, r)) rects[static_cast<std::size_t>(k)].push_back(r);
      }
      rectangles += rects[static_cast<std::size_t>(k)].size();
    }
    // Runs of the same rectangle in consecutive cuts.
    std::vector<Run> runs;
    std::vector<Run> open;
    for (int k = 0; k < n; ++k) {
      std::vector<Run> next;
      for (const Rect& r : rects[static_cast<std::size_t>(k)]) {
        auto it = std::find_if(open.begin(), open.end(), [&](const Run& run) { return same(run.latest, r, settings.tolerance); });
        Run run = it != open.end() ? *it : Run{r, r, {}, k, k, 0.0, 0};
        if (it != open.end()) open.erase(it);
        run.latest = r;
        run.cuts.push_back(r);
        run.last = k;
        run.squaredResidual += r.squaredResidual;
        run.points += r.points;
        next.push_back(run);
      }
      for (auto& r : open) runs.push_back(r);
      open = std::move(next);
    }
    for (auto& r : open) runs.push_back(r);
    for (auto& r : runs) settle(r);
    // Join runs of one rectangle across cuts where its centre stays inside the part's outline.
    std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.first < b.first; });
    std::vector<Run> joined;
    for (const Run& r : runs) {
      auto it = std::find_if(joined.begin(), joined.end(), [&](const Run& j) {
        if (j.last >= r.first || !same(j.rect, r.rect, settings.tolerance)) return false;
        for (int k = j.last + 1; k < r.first; ++k) {
          bool within = false;
          for (const Loop& l : loops[static_cast<std::size_t>(k)]) within = within || detail::insidePolygon(l, j.rect.centre);
          if (!within) return false;
        }
        return true;
      });
      if (it == joined.end()) {
        joined.push_back(r);
        continue;
      }
      it->last = r.last;
      it->cuts.insert(it->cuts.end(), r.cuts.begin(), r.cuts.end());
      settle(*it);
      it->squaredResidual += r.squaredResidual;
      it->points += r.points;
    }
    AxisTubes tubes{f, {}, lo, step, {}};
    for (const Run& r : joined) {
      const double length = (r.last - r.first + 1) * step;
      if (length >= settings.minLengthRatio * 2.0 * r.rect.half.maxCoeff()) tubes.runs.push_back(r);
    }
    if (tubes.runs.empty()) continue;
    tubes.vertices.reserve(mesh.vertexCount());
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) tubes.vertices.emplace_back(along[i], i);
    std::sort(tubes.vertices.begin(), tubes.vertices.end());
    found.push_back(std::move(tubes));
  }
  if (progress.cancelled()) return Error::cancelled();

  std::vector<FoundTube> out;
  std::size_t solid = 0;
  for (const AxisTubes& a : found) {
    const AxisFrame& f = a.frame;
    std::vector<bool> bore(a.runs.size(), false);
    std::vector<double> wall(a.runs.size(), 0.0);
    for (std::size_t i = 0; i < a.runs.size(); ++i)
      for (std::size_t j = 0; j < a.runs.size(); ++j) {
        const Run& outer = a.runs[i];
        const Run& inner = a.runs[j];
        if (i == j || (inner.rect.half.array() >= outer.rect.half.array()).any()) continue;
        const Eigen::Vector2d gap = outer.rect.half - inner.rect.half;
        if ((inner.rect.centre - outer.rect.centre).cwiseAbs().maxCoeff() > settings.tolerance + 0.25 * gap.minCoeff()) continue;
        // the bore runs along at least half the tube
        const int common = std::min(inner.last, outer.last) - std::max(inner.first, outer.first) + 1;
        if (2 * common < outer.last - outer.first + 1) continue;
        bore[j] = true;
        const double w = gap.minCoeff();
        if (wall[i] == 0.0 || w < wall[i]) wall[i] = w;
      }
    for (std::size_t i = 0; i < a.runs.size(); ++i) {
      if (bore[i]) continue;
      if (wall[i] == 0.0) {  // solid: a bar, a plate or a box, not a hollow section
        ++solid;
        continue;
      }
      const Run& r = a.runs[i];
      // The extent along the axis: the vertices on the rectangle's faces, between the cuts just
      // outside the run.
      double lo = 1e300, hi = -1e300;
      const double from = a.lo + (r.first - 0.5) * a.step, to = a.lo + (r.last + 1.5) * a.step;
      const double tol = settings.tolerance + 0.005 * r.rect.half.maxCoeff();
      for (auto it = std::lower_bound(a.vertices.begin(), a.vertices.end(), std::make_pair(from, std::size_t{0}));
           it != a.vertices.end() && it->first <= to; ++it) {
        const double s = it->first;
        const Eigen::Vector3d& v = mesh.vertices[it->second];
        const Eigen::Vector2d q = (Eigen::Vector2d(v.dot(f.u), v.dot(f.v)) - r.rect.centre).cwiseAbs() - r.rect.half;
        if (q.maxCoeff() > tol || q.maxCoeff() < -tol) continue;  // not on a face
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      if (!(hi > lo)) {
        lo = a.lo + (r.first + 0.5) * a.step;
        hi = a.lo + (r.last + 0.5) * a.step;
      }
      FoundTube t;
      t.section = TubeSection::Rectangular;
      t.axis = f.axis;
      t.axisPoint = 0.5 * (lo + hi) * f.axis + r.rect.centre.x() * f.u + r.rect.centre.y() * f.v;
      t.halfLength = 0.5 * (hi - lo);
      t.halfWidth = r.rect.half.x();
      t.halfHeight = r.rect.half.y();
      t.widthDirection = f.u;
      t.radius = r.rect.half.norm();
      t.residual = r.points > 0 ? std::sqrt(r.squaredResidual / static_cast<double>(r.points)) : 0.0;
      t.support = static_cast<std::size_t>(r.last - r.first + 1);
      t.wallThickness = wall[i];
      out.push_back(t);
    }
  }
  if (out.empty())
    return Error::failed("rectangular sections: none found: " + std::to_string(axes.size()) +
                         " candidate axes from " + std::to_string(dirs.size()) + " face directions, " +
                         std::to_string(rectangles) + " rectangular cuts, " +
                         (solid > 0 ? std::to_string(solid) + " run(s) of them long enough but solid (no bore: a bar, a "
                                                              "plate or a box is not a hollow section)"
                                    : "no run of them at least " + ratioText(settings.minLengthRatio) +
                                          " times its wider side long") +
                         (dirs.size() < 2 ? " (the mesh has no two perpendicular flat faces)" : ""));
  std::stable_sort(out.begin(), out.end(), [](const FoundTube& a, const FoundTube& b) {
    return a.radius != b.radius ? a.radius > b.radius : a.halfLength > b.halfLength;
  });
  progress.report(1.0, "rectangular sections found");
  return out;
}

}  // namespace weldcell::geometry
