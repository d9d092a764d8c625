#pragma once
/// @file
/// @brief What the tests of the mesh seam finder share: joints' meshes merged, moved, made
/// noisy or holed, and the distance between a found seam and the analytic one.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/Seam.hpp"
#include "geometry/TriangleMesh.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::test::found_joint {

using geometry::SeamPoint;
using geometry::TriangleMesh;

/// The parametric joint's mesh (valid parameters: the test asserts).
inline TriangleMesh jointMesh(const geometry::TubularJointParameters& p) {
  auto mesh = geometry::makeTubularJointMesh(p);
  EXPECT_TRUE(mesh.ok()) << (mesh ? "" : mesh.error().message);
  return mesh ? *mesh : TriangleMesh{};
}

/// A rigid motion of a file's frame that is nothing like the part frame.
inline geometry::Pose someFileFrame() {
  geometry::Pose T = geometry::Pose::Identity();
  T.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                Eigen::AngleAxisd(-1.9, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.25, -0.4, 3.1);
  return T;
}

/// Seeded Gaussian noise of `sigma` [m] on every vertex.
inline void addNoise(TriangleMesh& mesh, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  for (auto& v : mesh.vertices) v += Eigen::Vector3d(n(rng), n(rng), n(rng));
}

/// Removes every triangle whose centroid lies within `radius` of one of `patches` centroids
/// drawn (seeded) from the triangles.
inline void punchHoles(TriangleMesh& mesh, int patches, double radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangleCount() - 1);
  auto centroid = [&](const Eigen::Vector3i& t) {
    return (mesh.vertices[static_cast<std::size_t>(t[0])] + mesh.vertices[static_cast<std::size_t>(t[1])] +
            mesh.vertices[static_cast<std::size_t>(t[2])]) /
           3.0;
  };
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k < patches; ++k) centres.push_back(centroid(mesh.triangles[pick(rng)]));
  std::erase_if(mesh.triangles, [&](const Eigen::Vector3i& t) {
    const Eigen::Vector3d c = centroid(t);
    return std::any_of(centres.begin(), centres.end(), [&](const Eigen::Vector3d& h) { return (c - h).norm() < radius; });
  });
}

/// The area of the triangles (the holes' share of it).
inline double area(const TriangleMesh& mesh) { return mesh.surfaceArea(); }

inline double pointToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// [m] the largest distance from a point of `from` to the closed polyline `to`.
inline double seamDistance(const std::vector<SeamPoint>& from, const std::vector<SeamPoint>& to) {
  double worst = 0.0;
  for (const SeamPoint& p : from) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < to.size(); ++i)
      best = std::min(best, pointToSegment(p.position, to[i].position, to[(i + 1) % to.size()].position));
    worst = std::max(worst, best);
  }
  return worst;
}

inline Eigen::Vector3d centroidOf(const std::vector<SeamPoint>& seam) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : seam) c += p.position;
  return c / static_cast<double>(std::max<std::size_t>(1, seam.size()));
}

/// The analytic seam moved by T (a mesh moved by T has this seam).
inline std::vector<SeamPoint> moved(std::vector<SeamPoint> seam, const geometry::Pose& T) {
  for (auto& p : seam) {
    p.position = T * p.position;
    p.tangent = T.linear() * p.tangent;
    p.chordNormal = T.linear() * p.chordNormal;
    p.braceNormal = T.linear() * p.braceNormal;
  }
  return seam;
}

/// [m] both ways between the found seams and the expected ones, each expected seam matched to
/// the found one with the nearest centroid; infinity when the counts differ.
inline double worstSeamError(const std::vector<std::vector<SeamPoint>>& found,
                             const std::vector<std::vector<SeamPoint>>& expected) {
  if (found.size() != expected.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (const auto& e : expected) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < found.size(); ++i)
      if ((centroidOf(found[i]) - centroidOf(e)).norm() < (centroidOf(found[best]) - centroidOf(e)).norm()) best = i;
    worst = std::max({worst, seamDistance(e, found[best]), seamDistance(found[best], e)});
  }
  return worst;
}

}  // namespace weldcell::test::found_joint
