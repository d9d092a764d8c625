#include "perception/Preprocess.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>

#include "perception/detail/KdTree.hpp"

namespace weldcell::perception {

PointCloud cropBox(const PointCloud& cloud, const CropBox& crop) {
  const geometry::Pose T_work_world = crop.T_world_work.inverse();
  const Eigen::Matrix3f R = T_work_world.linear().cast<float>();
  const Eigen::Vector3f t = T_work_world.translation().cast<float>();
  const Eigen::Vector3f lo = crop.box.min().cast<float>(), hi = crop.box.max().cast<float>();
  std::vector<std::size_t> keep;
  keep.reserve(cloud.size() / 2);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f q = R * cloud.points[i] + t;
    if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) keep.push_back(i);
  }
  return cloud.select(keep);
}

PointCloud voxelGrid(const PointCloud& cloud, double leaf) {
  if (!(leaf > 0.0) || cloud.empty()) return cloud;
  const float inv = static_cast<float>(1.0 / leaf);
  struct Acc {
    Eigen::Vector3f p = Eigen::Vector3f::Zero();
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    std::uint32_t count = 0;
  };
  // Cells in a flat open-addressing table (linear probing, at most half full, doubled as it
  // fills), not a node-based map, which allocates per cell. Cells keep the order of their first
  // point.
  constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  int bits = 4;
  while ((std::size_t{1} << bits) < cloud.size() / 2) ++bits;  // ~4 points per cell expected
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> cells;
  const auto slotOf = [&](std::uint64_t k) {
    const std::uint64_t mask = keys.size() - 1;
    std::uint64_t slot = (k * 0x9E3779B97F4A7C15ull) >> (64 - bits);  // Fibonacci hashing
    while (keys[slot] != k && keys[slot] != kEmpty) slot = (slot + 1) & mask;
    return slot;
  };
  const auto resize = [&] {  // re-inserts the filled slots into a table of 2^bits
    std::vector<std::uint64_t> oldKeys(std::size_t{1} << bits, kEmpty);
    std::vector<std::uint32_t> oldCells(oldKeys.size(), 0);
    keys.swap(oldKeys);
    cells.swap(oldCells);
    for (std::size_t i = 0; i < oldKeys.size(); ++i) {
      if (oldKeys[i] == kEmpty) continue;
      const auto slot = slotOf(oldKeys[i]);
      keys[slot] = oldKeys[i];
      cells[slot] = oldCells[i];
    }
  };
  resize();
  std::vector<Acc> acc;
  const bool normals = cloud.hasNormals(), colors = cloud.hasColors();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    const auto key = [&](int a) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(p[a] * inv)) + (1 << 20)) & 0x1FFFFFu;
    };
    const std::uint64_t k = key(0) | (key(1) << 21) | (key(2) << 42);
    auto slot = slotOf(k);
    if (keys[slot] == kEmpty) {
      if (2 * (acc.size() + 1) > keys.size()) {
        ++bits;
        resize();
        slot = slotOf(k);
      }
      keys[slot] = k;
      cells[slot] = static_cast<std::uint32_t>(acc.size());
      acc.emplace_back();
    }
    Acc& a = acc[cells[slot]];
    a.p += p;
    if (normals) {
      const Eigen::Vector3f& n = cloud.normals[i];
      a.n += (a.count > 0 && a.n.dot(n) < 0) ? Eigen::Vector3f(-n) : n;
    }
    if (colors) a.c += Eigen::Vector3f(cloud.colors[i][0], cloud.colors[i][1], cloud.colors[i][2]);
    ++a.count;
  }
  PointCloud out;
  out.frame = cloud.frame;
  out.points.reserve(acc.size());
  for (const Acc& a : acc) {
    const float w = 1.0f / static_cast<float>(a.count);
    out.points.push_back(a.p * w);
    if (normals) out.normals.push_back(a.n.norm() > 0 ? Eigen::Vector3f(a.n.normalized()) : Eigen::Vector3f::Zero());
    if (colors) {
      const Eigen::Vector3f c = a.c * w;
      out.colors.push_back({static_cast<std::uint8_t>(c.x()), static_cast<std::uint8_t>(c.y()), static_cast<std::uint8_t>(c.z())});
    }
  }
  return out;
}

namespace {

/// The normal of the points within `radius` of q: the least eigenvector of their covariance,
/// summed relative to q in one pass over the neighbourhood; zero for fewer than 3 points or a
/// collinear support.
Eigen::Vector3f pcaNormal(const detail::KdTree& tree, const Eigen::Vector3f& q, float radius) {
  std::size_t n = 0;
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  tree.visitRadius(q, radius, [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3d d = (p - q).cast<double>();
    ++n;
    s1 += d;
    xx += d.x() * d.x();
    xy += d.x() * d.y();
    xz += d.x() * d.z();
    yy += d.y() * d.y();
    yz += d.y() * d.z();
    zz += d.z() * d.z();
  });
  if (n < 3) return Eigen::Vector3f::Zero();
  Eigen::Matrix3d C;
  C << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  C.noalias() -= s1 * s1.transpose() / static_cast<double>(n);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(C);
  if (es.eigenvalues()(1) <= 1e-14) return Eigen::Vector3f::Zero();  // collinear support
  return es.eigenvectors().col(0).cast<float>();
}

std::vector<Eigen::Vector3f> normalsWith(const detail::KdTree& tree, const std::vector<Eigen::Vector3f>& queries,
                                         double radius) {
  std::vector<Eigen::Vector3f> out(queries.size(), Eigen::Vector3f::Zero());
  const auto r = static_cast<float>(radius);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 256), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) out[i] = pcaNormal(tree, queries[i], r);
  });
  return out;
}

/// The normal at scale r2 of the coarse support point nearest to each query: one fit per coarse
/// point instead of one per query (it varies over r2, not over the leaf).
std::vector<Eigen::Vector3f> largeScaleNormals(const std::vector<Eigen::Vector3f>& queries,
                                               const std::vector<Eigen::Vector3f>& coarse, double r2) {
  const detail::KdTree tree(coarse);
  const auto atCoarse = normalsWith(tree, coarse, r2);
  std::vector<Eigen::Vector3f> out(queries.size(), Eigen::Vector3f::Zero());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 1024), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      float d2 = 0.0f;
      const auto j = tree.nearest(queries[i], std::numeric_limits<float>::max(), d2);
      if (j >= 0) out[i] = atCoarse[static_cast<std::size_t>(j)];
    }
  });
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> estimateNormals(const std::vector<Eigen::Vector3f>& queries,
                                             const std::vector<Eigen::Vector3f>& support, double radius) {
  const detail::KdTree tree(support);
  return normalsWith(tree, queries, radius);
}

Result<DonResult> differenceOfNormals(const PointCloud& queries, const PointCloud& support, const DonSettings& s,
                                      const Progress& progress) {
  if (!(s.r1 > 0.0) || !(s.r2 > s.r1))
    return Error::invalid("DoN: radii must satisfy 0 < r1 < r2, got r1 = " + std::to_string(s.r1) + " m, r2 = " +
                          std::to_string(s.r2) + " m");
  if (!(s.threshold >= 0.0) || !(s.maxMagnitude >= s.threshold))
    return Error::invalid("DoN: threshold must be in [0, maxMagnitude]");
  if (queries.empty() || support.empty()) return Error::invalid("DoN: the cloud is empty");
  progress.report(0.0, "DoN: small-scale normals");
  const auto n1 = estimateNormals(queries.points, support.points, s.r1);
  if (progress.cancelled()) return Error::cancelled("DoN: cancelled by the user");
  progress.report(0.5, "DoN: large-scale normals");
  const double leaf = s.largeScaleLeaf < 0.0 ? s.r2 / 5.0 : s.largeScaleLeaf;
  const auto n2 = leaf > 0.0 ? largeScaleNormals(queries.points, voxelGrid(support, leaf).points, s.r2)
                             : estimateNormals(queries.points, support.points, s.r2);
  DonResult r;
  r.magnitude.assign(queries.size(), -1.0f);
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    if (n1[i].isZero() || n2[i].isZero()) {
      ++r.removedSparse;
      continue;
    }
    const float c = std::min(1.0f, std::abs(n1[i].dot(n2[i])));
    const float m = std::sqrt(std::max(0.0f, (1.0f - c) * 0.5f));  // ‖(n1 − n2)/2‖ for aligned signs
    r.magnitude[i] = m;
    if (m >= s.threshold && m <= s.maxMagnitude) {
      keep.push_back(i);
    } else {
      ++r.removedFlat;
    }
  }
  r.kept = queries.select(keep);
  r.kept.normals.clear();
  for (auto i : keep) r.kept.normals.push_back(n1[i]);
  progress.report(1.0, "DoN done");
  return r;
}

}  // namespace weldcell::perception
