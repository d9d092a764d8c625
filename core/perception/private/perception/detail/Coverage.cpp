#include "perception/detail/Coverage.hpp"

#include <cmath>
#include <unordered_map>

namespace weldcell::perception::detail {

Coverage topSurfaceCoverage(const PointCloud& model, const geometry::Pose& T_scene_model, const KdTree& sceneTree,
                            double distance, double cell, const std::optional<CropBox>& crop,
                            const std::optional<Plane>& plane, double margin) {
  Coverage c;
  if (model.empty() || !(cell > 0.0)) return c;
  std::unordered_map<std::int64_t, Eigen::Vector3d> tops;  // column -> highest point
  tops.reserve(model.size() / 4);
  for (const auto& p : model.points) {
    const Eigen::Vector3d q = T_scene_model * p.cast<double>();
    const auto ix = static_cast<std::int64_t>(std::floor(q.x() / cell));
    const auto iy = static_cast<std::int64_t>(std::floor(q.y() / cell));
    const std::int64_t key = (ix << 32) ^ (iy & 0xffffffff);
    auto [it, fresh] = tops.try_emplace(key, q);
    if (!fresh && q.z() > it->second.z()) it->second = q;
  }
  const geometry::Pose T_work_world = crop ? crop->T_world_work.inverse() : geometry::Pose::Identity();
  const auto d2 = static_cast<float>(distance * distance);
  for (const auto& [key, top] : tops) {
    if (crop && !crop->box.contains(T_work_world * top)) continue;
    if (plane && plane->signedDistance(top) <= margin) continue;
    ++c.expected;
    float got = 0.0f;
    if (sceneTree.nearest(top.cast<float>(), d2, got) >= 0) ++c.seen;
  }
  return c;
}

}  // namespace weldcell::perception::detail
