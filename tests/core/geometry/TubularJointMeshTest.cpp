// makeTubularJointMesh: closed, outward-oriented, free of self-intersections, with the volume
// of the analytic solid, for T, Y and K joints.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

#include "common/Units.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;
using P = TubularJointParameters;

/// Volume of a brace cylinder of radius rho from the chord's outer cylinder (radius R) to the
/// brace end at `length` along an axis at `angle`: pi rho^2 L - (1/sin) int_disk sqrt(R^2 - v^2).
double trimmedCylinderVolume(double rho, double R, double length, double angle) {
  // int_{-rho}^{rho} 2 sqrt(rho^2 - v^2) sqrt(R^2 - v^2) dv with v = rho sin s (Simpson).
  const int n = 4000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double s = -kPi / 2 + kPi * i / n;
    const double f =
        2 * rho * rho * std::cos(s) * std::cos(s) * std::sqrt(R * R - rho * rho * std::sin(s) * std::sin(s));
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  const double integral = sum * (kPi / n) / 3;
  return kPi * rho * rho * length - integral / std::sin(angle);
}

double analyticVolume(const P& p) {
  const double R = p.chordOuterDiameter / 2;
  const double Ri = R - p.chordWallThickness;
  double v = kPi * (R * R - Ri * Ri) * p.chordLength;
  for (const auto& b : p.braces) {
    const double r = b.outerDiameter / 2;
    v += trimmedCylinderVolume(r, R, b.length, b.angle) -
         trimmedCylinderVolume(r - b.wallThickness, R, b.length, b.angle);
  }
  return v;
}

P variant(TubularJointType type, int i) {
  P p = P::defaults(type);
  if (i == 1) {  // thick walls, steep/shallow braces, large beta
    p.chordWallThickness = 0.04;
    for (auto& b : p.braces) {
      b.outerDiameter = 0.42;
      b.wallThickness = 0.03;
      b.length = 1.2;
    }
    if (type == TubularJointType::Y) p.braces[0].angle = units::degToRad(30), p.braces[0].length = 1.5;
    if (type == TubularJointType::K) p.gap = 0.03, p.chordLength = 3.0;
  }
  return p;
}

class JointMesh : public ::testing::TestWithParam<std::tuple<TubularJointType, int>> {};

TEST_P(JointMesh, IsWatertightOutwardWithTheAnalyticVolume) {
  const auto [type, i] = GetParam();
  const P p = variant(type, i);
  auto mesh = makeTubularJointMesh(p, {128, 8});
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_TRUE(mesh->isValid());
  EXPECT_TRUE(mesh->isWatertight());
  const double exact = analyticVolume(p);
  EXPECT_GT(mesh->signedVolume(), 0.0);
  // Inscribed polygons lose ~ (2 pi / N)^2 / 6 = 4e-4 of the area at N = 128.
  EXPECT_NEAR(mesh->signedVolume() / exact, 1.0, 1.5e-3) << "exact " << exact;
  for (std::size_t t = 0; t < mesh->triangleCount(); ++t) ASSERT_GT(mesh->triangleNormal(t).norm(), 0.5) << t;
  // STL stores floats: no two vertices may collapse there (K braces of equal diameter have
  // nearly equal footprint boxes, whose edges must merge into one grid line).
  std::set<std::array<float, 3>> corners;
  for (const auto& v : mesh->vertices)
    corners.insert({static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
  EXPECT_EQ(corners.size(), mesh->vertexCount());
}

INSTANTIATE_TEST_SUITE_P(TYK, JointMesh,
                         ::testing::Combine(::testing::Values(TubularJointType::T, TubularJointType::Y,
                                                              TubularJointType::K),
                                            ::testing::Values(0, 1)));

TEST(TubularJointMeshTest, VolumeConvergesToTheAnalyticValue) {
  const P p = P::defaults(TubularJointType::K);
  const double exact = analyticVolume(p);
  double previous = 1.0;
  for (int n : {24, 48, 96, 192}) {
    auto mesh = makeTubularJointMesh(p, {n, 4});
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    ASSERT_TRUE(mesh->isWatertight()) << n;
    const double err = std::abs(mesh->signedVolume() / exact - 1.0);
    EXPECT_LT(err, previous / 3.0) << "N = " << n;  // second order: / 4 per doubling
    previous = err;
  }
  EXPECT_LT(previous, 3e-4);
}

TEST(TubularJointMeshTest, SurfacesFaceOutOfTheSolid) {
  const P p = P::defaults(TubularJointType::Y);
  auto mesh = makeTubularJointMesh(p, {64, 4});
  ASSERT_TRUE(mesh.ok());
  const double R = p.chordOuterDiameter / 2;
  const double Ri = R - p.chordWallThickness;
  int outer = 0, bore = 0;
  for (std::size_t t = 0; t < mesh->triangleCount(); ++t) {
    const auto& tri = mesh->triangles[t];
    auto radius = [&](int k) { return mesh->vertices[static_cast<std::size_t>(tri[k])].tail<2>().norm(); };
    const Eigen::Vector3d c =
        (mesh->vertices[static_cast<std::size_t>(tri[0])] + mesh->vertices[static_cast<std::size_t>(tri[1])] +
         mesh->vertices[static_cast<std::size_t>(tri[2])]) /
        3.0;
    const Eigen::Vector3d radial = Eigen::Vector3d(0, c.y(), c.z()).normalized();
    const Eigen::Vector3d n = mesh->triangleNormal(t);
    bool allOuter = true, allBore = true;
    for (int k = 0; k < 3; ++k) {
      allOuter = allOuter && std::abs(radius(k) - R) < 1e-9;
      allBore = allBore && std::abs(radius(k) - Ri) < 1e-9;
    }
    if (allOuter) {
      ++outer;
      EXPECT_GT(n.dot(radial), 0.0) << "chord outer triangle " << t;
    }
    if (allBore) {
      ++bore;
      EXPECT_LT(n.dot(radial), 0.0) << "bore triangle " << t;
    }
  }
  EXPECT_GT(outer, 1000);
  EXPECT_GT(bore, 1000);
}

/// Edge pq crosses the interior of triangle abc (Moller-Trumbore, strict).
bool edgeCrossesTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d dir = q - p, e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-18) return false;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = dir.dot(qv) / det;
  const double t = e2.dot(qv) / det;
  constexpr double eps = 1e-9;
  return u > eps && v > eps && u + v < 1 - eps && t > eps && t < 1 - eps;
}

TEST(TubularJointMeshTest, HasNoSelfIntersections) {
  for (auto type : {TubularJointType::Y, TubularJointType::K}) {
    P p = P::defaults(type);
    if (type == TubularJointType::Y) p.braces[0].angle = units::degToRad(25), p.braces[0].length = 1.5;  // thin heel wedge
    if (type == TubularJointType::K) p.gap = 0.01;
    auto mesh = makeTubularJointMesh(p, {24, 2});
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const auto& V = mesh->vertices;
    const auto& T = mesh->triangles;
    std::vector<Eigen::AlignedBox3d> boxes(T.size());
    std::vector<std::size_t> order(T.size());
    for (std::size_t i = 0; i < T.size(); ++i) {
      for (int k = 0; k < 3; ++k) boxes[i].extend(V[static_cast<std::size_t>(T[i][k])]);
      order[i] = i;
    }
    std::sort(order.begin(), order.end(), [&](auto x, auto y) { return boxes[x].min().x() < boxes[y].min().x(); });
    int hits = 0;
    for (std::size_t oi = 0; oi < order.size(); ++oi) {
      const std::size_t i = order[oi];
      for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
        const std::size_t j = order[oj];
        if (boxes[j].min().x() > boxes[i].max().x()) break;
        if (!boxes[i].intersects(boxes[j])) continue;
        bool shared = false;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) shared = shared || T[i][a] == T[j][b];
        if (shared) continue;
        auto vi = [&](int k) { return V[static_cast<std::size_t>(T[i][k])]; };
        auto vj = [&](int k) { return V[static_cast<std::size_t>(T[j][k])]; };
        for (int k = 0; k < 3; ++k) {
          if (edgeCrossesTriangle(vi(k), vi((k + 1) % 3), vj(0), vj(1), vj(2))) ++hits;
          if (edgeCrossesTriangle(vj(k), vj((k + 1) % 3), vi(0), vi(1), vi(2))) ++hits;
        }
      }
    }
    EXPECT_EQ(hits, 0) << toString(type) << " mesh of " << T.size() << " triangles";
  }
}

TEST(TubularJointMeshTest, RandomValidJointsGiveClosedOutwardMeshes) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int made = 0;
  while (made < 30) {
    const auto type = static_cast<TubularJointType>(made % 3);
    P p = P::defaults(type);
    p.chordOuterDiameter = 0.2 + u(rng);
    p.chordWallThickness = p.chordOuterDiameter * (0.02 + 0.2 * u(rng));
    p.chordLength = 1 + 5 * u(rng);
    p.gap = 0.001 + 0.2 * u(rng);
    for (auto& b : p.braces) {
      b.outerDiameter = p.chordOuterDiameter * (0.1 + 0.89 * u(rng));
      b.wallThickness = b.outerDiameter * (0.01 + 0.4 * u(rng));
      b.angle = type == TubularJointType::T ? kPi / 2 : units::degToRad(10 + 80 * u(rng));
      b.length = 0.2 + 4 * u(rng);
      b.position = 0.5 * (u(rng) - 0.5);
      b.lean = u(rng) < 0.5 ? BraceLean::PlusX : BraceLean::MinusX;
    }
    if (!validate(p).ok()) continue;
    ++made;
    const int n = 24 + static_cast<int>(40 * u(rng));
    auto mesh = makeTubularJointMesh(p, {n, 1 + static_cast<int>(6 * u(rng))});
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    ASSERT_TRUE(mesh->isWatertight()) << "joint " << made;
    const double R = p.chordOuterDiameter / 2;
    EXPECT_NEAR(mesh->signedVolume() / analyticVolume(p), 1.0, 0.02) << "joint " << made << ", N = " << n;
    for (std::size_t t = 0; t < mesh->triangleCount(); ++t) {
      const auto& tri = mesh->triangles[t];
      bool onChord = true;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const auto& v = mesh->vertices[static_cast<std::size_t>(tri[k])];
        onChord = onChord && std::abs(v.tail<2>().norm() - R) < 1e-9;
        c += v / 3;
      }
      if (onChord) {
        ASSERT_GT(mesh->triangleNormal(t).dot(Eigen::Vector3d(0, c.y(), c.z()).normalized()), 0.0) << t;
      }
    }
  }
}

TEST(TubularJointMeshTest, RejectsBadTessellationAndParameters) {
  auto coarse = makeTubularJointMesh(P::defaults(TubularJointType::T), {4, 4});
  ASSERT_FALSE(coarse.ok());
  EXPECT_NE(coarse.error().message.find("segmentsAround"), std::string::npos);
  auto along = makeTubularJointMesh(P::defaults(TubularJointType::T), {32, 0});
  ASSERT_FALSE(along.ok());
  EXPECT_NE(along.error().message.find("segmentsAlong"), std::string::npos);
  P p = P::defaults(TubularJointType::K);
  p.gap = -0.05;
  auto overlap = makeTubularJointMesh(p);
  ASSERT_FALSE(overlap.ok());
  EXPECT_NE(overlap.error().message.find("gap"), std::string::npos);
}

TEST(TubularJointMeshTest, SpansTheChordAndTheBraces) {
  const P p = P::defaults(TubularJointType::T);
  auto mesh = makeTubularJointMesh(p);
  ASSERT_TRUE(mesh.ok());
  const auto box = mesh->bounds();
  EXPECT_NEAR(box.min().x(), -1.0, 1e-12);
  EXPECT_NEAR(box.max().x(), 1.0, 1e-12);
  EXPECT_NEAR(box.min().z(), -0.25, 1e-3);
  EXPECT_NEAR(box.max().z(), 0.8, 1e-12);  // the T brace's end, 0.8 m above the chord axis
}

}  // namespace
}  // namespace weldcell::geometry
