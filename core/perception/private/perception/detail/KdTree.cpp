#include "perception/detail/KdTree.hpp"

#include <algorithm>

namespace weldcell::perception::detail {
namespace {
constexpr std::uint32_t kLeafSize = 32;  // points per leaf, tuned on bench_registration
}

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points) : points_(&points) {
  index_.resize(points.size());
  for (std::uint32_t i = 0; i < index_.size(); ++i) index_[i] = i;
  nodes_.reserve(2 * points.size() / kLeafSize + 2);
  if (!index_.empty()) build(0, static_cast<std::uint32_t>(index_.size()), 0);
  local_.resize(index_.size());
  for (std::size_t i = 0; i < index_.size(); ++i) local_[i] = points[index_[i]];
  points_ = nullptr;
}

std::int32_t KdTree::build(std::uint32_t begin, std::uint32_t end, int depth) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= kLeafSize || depth > 40) return id;
  const auto& pts = *points_;
  Eigen::Vector3f lo = pts[index_[begin]], hi = lo;
  for (std::uint32_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(pts[index_[i]]);
    hi = hi.cwiseMax(pts[index_[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(index_.begin() + begin, index_.begin() + mid, index_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return pts[a][axis] < pts[b][axis]; });
  const float split = pts[index_[mid]][axis];
  const std::int32_t l = build(begin, mid, depth + 1);
  const std::int32_t r = build(mid, end, depth + 1);
  nodes_[id].axis = static_cast<std::uint8_t>(axis);
  nodes_[id].split = split;
  nodes_[id].left = l;
  nodes_[id].right = r;
  return id;
}

struct KdTree::NearestQuery {
  Eigen::Vector3f q;
  Eigen::Vector3f off = Eigen::Vector3f::Zero();  // per axis, distance from q to the current cell
  float best2;
  float shrink2;  // 1 / (1 + approx)^2
  std::int64_t best = -1;
};

std::int64_t KdTree::nearest(const Eigen::Vector3f& q, float maxDist2, float& dist2, float approx) const {
  NearestQuery query{q, Eigen::Vector3f::Zero(), maxDist2, 1.0f / ((1.0f + approx) * (1.0f + approx)), -1};
  if (!nodes_.empty()) nearestRec(0, query, 0.0f);
  dist2 = query.best2;
  return query.best;
}

// The far child is skipped when its cell lies beyond the best distance so far: `offDist2` is
// the squared distance from q to the cell of `node`, kept incrementally per axis (Arya and
// Mount's incremental distance), a tighter bound than the one splitting plane.
void KdTree::nearestRec(std::int32_t node, NearestQuery& query, float offDist2) const {
  const Node& n = nodes_[node];
  if (n.left < 0) {
    for (std::uint32_t i = n.begin; i < n.end; ++i) {
      const float d2 = (local_[i] - query.q).squaredNorm();
      if (d2 < query.best2) {
        query.best2 = d2;
        query.best = index_[i];
      }
    }
    return;
  }
  const float diff = query.q[n.axis] - n.split;
  nearestRec(diff < 0 ? n.left : n.right, query, offDist2);
  const float old = query.off[n.axis];
  const float farDist2 = offDist2 - old * old + diff * diff;
  if (farDist2 < query.best2 * query.shrink2) {
    query.off[n.axis] = diff;
    nearestRec(diff < 0 ? n.right : n.left, query, farDist2);
    query.off[n.axis] = old;
  }
}

}  // namespace weldcell::perception::detail
