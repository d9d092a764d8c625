// The registration's kd-tree against brute force: exact nearest neighbours (any maximum
// distance, from any hint), approximate ones within their bound, radius searches complete.
#include <gtest/gtest.h>

#include <random>

#include "perception/detail/Icp.hpp"
#include "perception/detail/KdTree.hpp"

namespace weldcell::perception::detail {
namespace {

std::vector<Eigen::Vector3f> randomPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> pts;
  for (std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 0.2f * u(rng));  // a slab, like a scan
  return pts;
}

float bruteNearest2(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& q) {
  float best = std::numeric_limits<float>::infinity();
  for (const auto& p : pts) best = std::min(best, (p - q).squaredNorm());
  return best;
}

TEST(KdTree, NearestIsExactWithinAnyMaximum) {
  const auto pts = randomPoints(5000, 1);
  const KdTree tree(pts);
  const auto queries = randomPoints(500, 2);
  for (const auto& q0 : queries) {
    const Eigen::Vector3f q = 1.5f * q0;  // some outside the cloud
    const float truth = bruteNearest2(pts, q);
    float d2 = 0.0f;
    const auto j = tree.nearest(q, 100.0f, d2);
    ASSERT_GE(j, 0);
    EXPECT_FLOAT_EQ(d2, truth);
    EXPECT_FLOAT_EQ((pts[static_cast<std::size_t>(j)] - q).squaredNorm(), truth);
    // a maximum below the nearest finds nothing
    EXPECT_EQ(tree.nearest(q, 0.99f * truth, d2), -1);
  }
}

TEST(KdTree, ApproximateNearestStaysWithinItsBoundAndIsOftenExact) {
  const auto pts = randomPoints(5000, 3);
  const KdTree tree(pts);
  int exact = 0;
  const auto queries = randomPoints(500, 4);
  for (const auto& q0 : queries) {
    const Eigen::Vector3f q = 1.5f * q0;
    const float truth = bruteNearest2(pts, q);
    float d2 = 0.0f;
    const auto j = tree.nearest(q, 100.0f, d2, 1.0f);
    ASSERT_GE(j, 0);
    EXPECT_LE(d2, 4.0f * truth * 1.0001f);  // (1 + 1)^2
    EXPECT_FLOAT_EQ((pts[static_cast<std::size_t>(j)] - q).squaredNorm(), d2);
    exact += d2 <= truth * 1.0001f ? 1 : 0;
  }
  EXPECT_GT(exact, 250);  // the bound is rarely used in full
  EXPECT_LT(exact, 500);  // but it is used: the search is approximate
}

TEST(KdTree, SearchFromAHintFindsTheSameNearestWhateverTheHint) {
  const auto pts = randomPoints(5000, 7);
  const KdTree tree(pts);
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<std::int64_t> anyIndex(0, static_cast<std::int64_t>(pts.size()) - 1);
  for (const auto& q0 : randomPoints(300, 9)) {
    const Eigen::Vector3f q = 1.5f * q0;
    const float truth = bruteNearest2(pts, q);
    float d2 = 0.0f;
    const auto nearest = tree.nearest(q, 100.0f, d2);
    // no hint, the nearest itself, a random point (near or far), a neighbour of the nearest
    for (const std::int64_t hint : {std::int64_t{-1}, nearest, anyIndex(rng), (nearest + 1) % 5000}) {
      const auto j = nearestFrom(tree, pts, q, 100.0f, hint, d2);
      ASSERT_GE(j, 0);
      EXPECT_FLOAT_EQ(d2, truth);
      EXPECT_FLOAT_EQ((pts[static_cast<std::size_t>(j)] - q).squaredNorm(), truth);
      // the maximum still holds: nothing within 0.99 x the nearest, whatever the hint says
      EXPECT_EQ(nearestFrom(tree, pts, q, 0.99f * truth, hint, d2), -1);
    }
    // approximate: within its bound from any hint
    const auto j = nearestFrom(tree, pts, q, 100.0f, anyIndex(rng), d2, 1.0f);
    ASSERT_GE(j, 0);
    EXPECT_LE(d2, 4.0f * truth * 1.0001f);
  }
}

TEST(KdTree, RadiusFindsEveryPointWithin) {
  const auto pts = randomPoints(3000, 5);
  const KdTree tree(pts);
  std::vector<Eigen::Vector3f> found;
  for (const auto& q : randomPoints(100, 6)) {
    found.clear();
    tree.visitRadius(q, 0.1f, [&](const Eigen::Vector3f& p) { found.push_back(p); });
    std::size_t truth = 0;
    for (const auto& p : pts) truth += (p - q).squaredNorm() <= 0.01f ? 1 : 0;
    EXPECT_EQ(found.size(), truth);
    for (const auto& p : found) EXPECT_LE((p - q).squaredNorm(), 0.01f);
  }
}

TEST(KdTree, EmptyTreeFindsNothing) {
  const KdTree tree(std::vector<Eigen::Vector3f>{});
  float d2 = 0.0f;
  EXPECT_EQ(tree.nearest(Eigen::Vector3f::Zero(), 1.0f, d2), -1);
  int found = 0;
  tree.visitRadius(Eigen::Vector3f::Zero(), 1.0f, [&](const Eigen::Vector3f&) { ++found; });
  EXPECT_EQ(found, 0);
}

}  // namespace
}  // namespace weldcell::perception::detail
