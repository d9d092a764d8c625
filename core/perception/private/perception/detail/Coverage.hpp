#pragma once
/// @file
/// @brief Internal: how much of the model's visible surface a pose explains — the model's top
/// surface as seen from straight above (every sensor of a welding cell, and a scanner on an arm,
/// looks down on the part) against the scene points.

#include <optional>

#include "geometry/Pose.hpp"
#include "perception/PointCloud.hpp"
#include "perception/Preprocess.hpp"
#include "perception/SupportPlane.hpp"
#include "perception/detail/KdTree.hpp"

namespace weldcell::perception::detail {

struct Coverage {
  std::size_t expected = 0;  ///< top-surface points that the scene could show
  std::size_t seen = 0;      ///< of those, with a scene point within the distance
  [[nodiscard]] double ratio() const { return expected == 0 ? 0.0 : static_cast<double>(seen) / static_cast<double>(expected); }
};

/// @brief The model's points (part frame) at `T_scene_model`, binned in columns of `cell` [m]
/// over the scene's horizontal plane; the highest point of each column is the top surface.
/// Tops outside the crop box, or not more than `margin` above the removed support plane (both
/// cut from the scene), are not expected. A top is seen when a point of `sceneTree` lies within
/// `distance` [m].
[[nodiscard]] Coverage topSurfaceCoverage(const PointCloud& model, const geometry::Pose& T_scene_model,
                                          const KdTree& sceneTree, double distance, double cell,
                                          const std::optional<CropBox>& crop, const std::optional<Plane>& plane,
                                          double margin);

}  // namespace weldcell::perception::detail
