#pragma once
/// @file
/// @brief Internal: a small static 3-D kd-tree (nearest neighbour, radius search), thread-safe
/// for concurrent queries. Used by normals, DoN and the ICP loops, where one tree serves many
/// queries and PCL's per-query overhead would dominate.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace weldcell::perception::detail {

class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(const std::vector<Eigen::Vector3f>& points);

  [[nodiscard]] bool empty() const { return index_.empty(); }
  [[nodiscard]] std::size_t size() const { return index_.size(); }

  /// @brief Index of the nearest point within sqrt(maxDist2), or -1. `dist2` gets its squared distance.
  /// With `approx` > 0, cells farther than best / (1 + approx) are skipped, best starting at
  /// sqrt(maxDist2): the answer may be up to (1 + approx) times farther than the nearest, and a
  /// query whose nearest lies beyond sqrt(maxDist2) / (1 + approx) may find none (a shorter
  /// reach). The short coarse ICP runs of the global search need no exact neighbours, and far
  /// queries get much cheaper.
  [[nodiscard]] std::int64_t nearest(const Eigen::Vector3f& q, float maxDist2, float& dist2, float approx = 0.0f) const;

  /// @brief Calls visit(point) for every point within `radius` of q (no index list: for sums
  /// over a neighbourhood, such as a normal's covariance).
  template <class Visit>
  void visitRadius(const Eigen::Vector3f& q, float radius, Visit&& visit) const {
    if (!nodes_.empty()) visitRec(0, q, radius * radius, visit);
  }

 private:
  struct Node {
    float split = 0.0f;
    std::uint32_t begin = 0, end = 0;  // range in index_ (leaves)
    std::int32_t left = -1, right = -1;
    std::uint8_t axis = 0;
  };
  std::int32_t build(std::uint32_t begin, std::uint32_t end, int depth);
  struct NearestQuery;
  void nearestRec(std::int32_t node, NearestQuery& query, float offDist2) const;

  template <class Visit>
  void visitRec(std::int32_t node, const Eigen::Vector3f& q, float r2, Visit& visit) const {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.left < 0) {
      for (std::uint32_t i = n.begin; i < n.end; ++i)
        if ((local_[i] - q).squaredNorm() <= r2) visit(local_[i]);
      return;
    }
    const float diff = q[n.axis] - n.split;
    if (diff < 0 || diff * diff <= r2) visitRec(n.left, q, r2, visit);
    if (diff >= 0 || diff * diff <= r2) visitRec(n.right, q, r2, visit);
  }

  const std::vector<Eigen::Vector3f>* points_ = nullptr;
  std::vector<Eigen::Vector3f> local_;  // points copied in leaf order for cache locality
  std::vector<std::uint32_t> index_;
  std::vector<Node> nodes_;
};

}  // namespace weldcell::perception::detail
