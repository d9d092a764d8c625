// Polygons of PLY and OBJ faces as triangles: a fan when convex, ear clipping when not.
#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <vector>

#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry::detail {
namespace {

/// Twice the signed area of the 2-D triangle (a, b, c): positive counter-clockwise.
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return u.x() * v.y() - u.y() * v.x();
}

bool inside(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

void fan(const std::vector<int>& polygon, std::vector<Eigen::Vector3i>& out) {
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) out.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
}

}  // namespace

std::string triangulationError(Triangulation why, const std::string& where, std::size_t corners) {
  if (why == Triangulation::TooManyCorners)
    return where + ": a concave face of " + std::to_string(corners) + " corners (at most " + std::to_string(kMaxConcaveCorners) + ")";
  return where + ": a concave face of " + std::to_string(corners) +
         " corners, over the work the file's concave faces may take to triangulate (" +
         std::to_string(EarClipBudget{}.steps) + " steps of ear clipping)";
}

Triangulation triangulatePolygon(const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& polygon,
                                 std::vector<Eigen::Vector3i>& out, EarClipBudget& budget) {
  const std::size_t n = polygon.size();
  if (n < 3) return Triangulation::Done;
  if (n == 3) {
    out.emplace_back(polygon[0], polygon[1], polygon[2]);
    return Triangulation::Done;
  }
  // the polygon's plane by Newell's method, then its corners in 2-D, counter-clockwise
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(polygon[i])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(polygon[(i + 1) % n])];
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (!(normal.norm() > 0) || !normal.allFinite()) {  // degenerate: zero-area triangles
    fan(polygon, out);
    return Triangulation::Done;
  }
  normal.normalize();
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Eigen::Vector2d> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& q = vertices[static_cast<std::size_t>(polygon[i])];
    p[i] = Eigen::Vector2d(q.dot(u), q.dot(v));
  }
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) convex = cross2(p[i], p[(i + 1) % n], p[(i + 2) % n]) >= 0;
  if (convex) {
    fan(polygon, out);
    return Triangulation::Done;
  }
  if (n > kMaxConcaveCorners) return Triangulation::TooManyCorners;
  // Ear clipping: a corner is an ear when it turns left and no reflex corner (the only ones that
  // can lie inside: the others keep it convex) lies in its triangle. After a clip the corner
  // before it is tried again; a full round without an ear leaves a self-intersecting rest.
  std::vector<std::size_t> ring(n);
  for (std::size_t i = 0; i < n; ++i) ring[i] = i;
  const auto turn = [&](std::size_t at) {
    const std::size_t m = ring.size();
    return cross2(p[ring[(at + m - 1) % m]], p[ring[at]], p[ring[(at + 1) % m]]);
  };
  std::vector<std::size_t> reflex;  // corners turning right or straight on, as the ring stands
  for (std::size_t at = 0; at < n; ++at)
    if (turn(at) <= 0) reflex.push_back(ring[at]);
  std::vector<Eigen::Vector3i> triangles;
  std::size_t k = 0, tried = 0;  // tried: corners tried since the last clip
  while (ring.size() > 3 && tried < ring.size()) {
    const std::size_t m = ring.size();
    k %= m;
    const std::size_t a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
    bool ear = cross2(p[a], p[b], p[c]) > 0;
    const std::uint64_t cost = ear ? reflex.size() + 1 : 1;  // the containment tests of a convex corner
    if (budget.steps < cost) return Triangulation::OverBudget;
    budget.steps -= cost;
    for (std::size_t i = 0; i < reflex.size() && ear; ++i) {
      const std::size_t o = reflex[i];
      ear = o == a || o == b || o == c || !inside(p[o], p[a], p[b], p[c]);
    }
    if (!ear) {
      ++k, ++tried;
      continue;
    }
    triangles.emplace_back(polygon[a], polygon[b], polygon[c]);
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
    tried = 0;
    // its neighbours may have turned convex (a convex corner stays convex)
    const std::size_t before = (k + ring.size() - 1) % ring.size(), after = k % ring.size();
    for (const std::size_t at : {before, after})
      if (turn(at) > 0) reflex.erase(std::remove(reflex.begin(), reflex.end(), ring[at]), reflex.end());
    k = before;
  }
  if (ring.size() >= 3) {
    std::vector<int> rest;
    for (const std::size_t i : ring) rest.push_back(polygon[i]);
    fan(rest, triangles);
  }
  out.insert(out.end(), triangles.begin(), triangles.end());
  return Triangulation::Done;
}

}  // namespace weldcell::geometry::detail
