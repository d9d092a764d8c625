// Polygons of PLY and OBJ faces as triangles: a fan when convex, ear clipping when not.
#include <Eigen/Geometry>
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

bool triangulatePolygon(const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& polygon,
                        std::vector<Eigen::Vector3i>& out) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  if (n == 3) {
    out.emplace_back(polygon[0], polygon[1], polygon[2]);
    return true;
  }
  // the polygon's plane by Newell's method, then its corners in 2-D, counter-clockwise
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(polygon[i])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(polygon[(i + 1) % n])];
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (!(normal.norm() > 0) || !normal.allFinite()) {  // degenerate: zero-area triangles, dropped by the weld
    fan(polygon, out);
    return true;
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
    return true;
  }
  if (n > kMaxConcaveCorners) return false;
  // ear clipping, O(n^2) per ear at most: a corner is an ear when it turns left and no other
  // remaining corner lies in its triangle
  std::vector<std::size_t> ring(n);
  for (std::size_t i = 0; i < n; ++i) ring[i] = i;
  std::size_t guard = 0;
  while (ring.size() > 3 && guard < 2 * n * n) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size() && !clipped; ++k, ++guard) {
      const std::size_t a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k], c = ring[(k + 1) % ring.size()];
      if (cross2(p[a], p[b], p[c]) <= 0) continue;
      bool ear = true;
      for (const std::size_t o : ring)
        if (o != a && o != b && o != c && inside(p[o], p[a], p[b], p[c])) {
          ear = false;
          break;
        }
      if (!ear) continue;
      out.emplace_back(polygon[a], polygon[b], polygon[c]);
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;  // self-intersecting: the rest as a fan
  }
  if (ring.size() >= 3) {
    std::vector<int> rest;
    for (const std::size_t i : ring) rest.push_back(polygon[i]);
    fan(rest, out);
  }
  return true;
}

}  // namespace weldcell::geometry::detail
