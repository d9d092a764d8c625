#include "geometry/detail/CylinderLeastSquares.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

namespace weldcell::geometry::detail {
namespace {

/// Two unit vectors completing `a` to a right-handed frame.
void completeFrame(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper = std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = a.cross(helper).normalized();
  v = a.cross(u);
}

/// The cylinder at parameters x = (shift along u, shift along v, axis tilt to u, to v, radius)
/// about the base cylinder `c` with frame (u, v).
Cylinder at(const Cylinder& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v, const Eigen::Matrix<double, 5, 1>& x) {
  Cylinder out;
  out.point = c.point + x[0] * u + x[1] * v;
  out.axis = (c.axis + x[2] * u + x[3] * v).normalized();
  out.radius = c.radius + x[4];
  return out;
}

double cost(const std::vector<Eigen::Vector3d>& points, const Cylinder& c) {
  double sum = 0.0;
  for (const auto& p : points) {
    const double d = c.distance(p);
    sum += d * d;
  }
  return sum;
}

}  // namespace

Cylinder refineCylinder(const std::vector<Eigen::Vector3d>& points, const Cylinder& initial, int iterations) {
  Cylinder c = initial;
  c.axis.normalize();
  if (points.size() < 5) return c;
  double current = cost(points, c);
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    Eigen::Vector3d u, v;
    completeFrame(c.axis, u, v);
    // Analytic Jacobian of d_i = |w_perp| - r at x = 0, w = p - c.point, w_perp = w - (w.a) a.
    Eigen::Matrix<double, 5, 5> JtJ = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> Jtr = Eigen::Matrix<double, 5, 1>::Zero();
    for (const auto& p : points) {
      const Eigen::Vector3d w = p - c.point;
      const double along = w.dot(c.axis);
      const Eigen::Vector3d perp = w - along * c.axis;
      const double rho = perp.norm();
      if (rho < 1e-12) continue;
      const Eigen::Vector3d n = perp / rho;
      Eigen::Matrix<double, 5, 1> J;
      J[0] = -n.dot(u);        // moving the axis point along u
      J[1] = -n.dot(v);
      J[2] = -along * n.dot(u);  // tilting the axis towards u: d(perp) = -along du
      J[3] = -along * n.dot(v);
      J[4] = -1.0;
      const double r = rho - c.radius;
      JtJ += J * J.transpose();
      Jtr += J * r;
    }
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix<double, 5, 5> A = JtJ;
      A.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix<double, 5, 1> step = A.ldlt().solve(-Jtr);
      if (!step.allFinite()) break;
      const Cylinder next = at(c, u, v, step);
      const double nextCost = cost(points, next);
      if (nextCost < current) {
        const bool converged = current - nextCost <= 1e-14 * current || step.norm() < 1e-12;
        c = next;
        current = nextCost;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        if (converged) return c;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return c;
}

double rmsDistance(const std::vector<Eigen::Vector3d>& points, const Cylinder& c) {
  if (points.empty()) return 0.0;
  return std::sqrt(cost(points, c) / static_cast<double>(points.size()));
}

}  // namespace weldcell::geometry::detail
