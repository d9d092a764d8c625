#include "geometry/SurfaceSampling.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/detail/SplitMix.hpp"

namespace weldcell::geometry {

std::vector<SurfaceSample> sampleSurface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative;
  std::vector<std::size_t> triangle;
  cumulative.reserve(mesh.triangleCount());
  double total = 0.0;
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const double area =
        0.5 * (mesh.vertices[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a).norm();
    if (!(area > 0.0) || !std::isfinite(area)) continue;
    total += area;
    cumulative.push_back(total);
    triangle.push_back(i);
  }
  std::vector<SurfaceSample> samples;
  if (cumulative.empty()) return samples;
  samples.reserve(count);
  detail::SplitMix rng(seed);
  for (std::size_t k = 0; k < count; ++k) {
    const double pick = rng.uniform() * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    const std::size_t j = std::min(static_cast<std::size_t>(it - cumulative.begin()), cumulative.size() - 1);
    const Eigen::Vector3i& t = mesh.triangles[triangle[j]];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    // Uniform on the triangle: sqrt of one variate for the distance from a.
    const double r1 = std::sqrt(rng.uniform());
    const double r2 = rng.uniform();
    SurfaceSample s;
    s.position = (1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c;
    s.normal = (b - a).cross(c - a).normalized();
    samples.push_back(s);
  }
  return samples;
}

}  // namespace weldcell::geometry
