#pragma once
/// @file
/// @brief The support plane under the part — the bench or table top it rests on — found in a
/// cropped scene (RANSAC, PCL's SACSegmentation) or given (a project's workbench), and removed
/// with a margin before DoN and the global search: a loosely set crop that reaches into the
/// table otherwise fills the scene with a plane the part's model fits anywhere on.

#include <optional>
#include <string>

#include "common/Units.hpp"
#include "perception/PointCloud.hpp"

namespace weldcell::perception {

/// @brief The plane {x : normal·x = offset} (scene frame), normal a unit vector pointing up
/// (away from the support, toward the part).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  ///< [m]
  [[nodiscard]] double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
};

struct SupportPlaneSettings {
  bool enabled = true;          ///< false: nothing is removed
  /// The support plane when it is known (a project's workbench top, scene frame): then it is
  /// not searched and the tests below do not apply.
  std::optional<Plane> known;
  double distance = 0.008;      ///< RANSAC inlier distance [m] (a few times the scan noise)
  /// Points closer to the plane than this, or below it, are removed [m].
  double margin = 0.01;
  /// The plane's normal may leave the scene's vertical by at most this [rad].
  double maxAngle = units::degToRad(10.0);
  /// "At the bottom": of the points off the plane, at most this fraction lies below it.
  double maxBelowFraction = 0.2;
  int maxIterations = 300;      ///< RANSAC iterations
};

struct SupportPlaneResult {
  std::optional<Plane> plane;   ///< the plane removed, if any
  std::size_t planePoints = 0;  ///< points of the cloud within `distance` of it (0 when known)
  std::string note;             ///< what was found, or why the plane found was kept
};

/// @brief Finds the dominant horizontal plane of `cloud` (scene frame, z up) and accepts it as
/// the support only when it is the largest plane perpendicular to the vertical, lies at the
/// bottom (settings.maxBelowFraction) and is wider than the part (its in-plane extent, 2nd to
/// 98th percentile, beyond `partExtent`, the diagonal of the resting model's footprint: no
/// horizontal face of the part is that wide, so a part lying on its side keeps its faces). Deterministic (PCL's
/// fixed RANSAC seed). With `settings.known` that plane is returned as is.
[[nodiscard]] SupportPlaneResult findSupportPlane(const PointCloud& cloud, double partExtent,
                                                  const SupportPlaneSettings& settings);

/// @brief The points of `cloud` more than `margin` above `plane` (attributes kept).
[[nodiscard]] PointCloud removeSupportPlane(const PointCloud& cloud, const Plane& plane, double margin);

}  // namespace weldcell::perception
