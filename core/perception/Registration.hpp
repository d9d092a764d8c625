#pragma once
/// @file
/// @brief Locating the workpiece: scene clouds (world frame) → crop → voxel → DoN → global
/// first guess → ICP against the model cloud (part frame). Result: T_scene_model.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "common/Units.hpp"
#include "perception/PointCloud.hpp"
#include "perception/Preprocess.hpp"
#include "perception/RegistrationModel.hpp"
#include "perception/SupportPlane.hpp"

namespace weldcell::perception {

enum class RegistrationMethod {
  Icp,        ///< PCL point-to-point ICP (the paper's), kd-tree correspondences
  IcpPlane,   ///< point-to-plane ICP (model normals)
  GlobalIcp,  ///< global first guess (upright yaw/position search) + point-to-plane ICP
};

[[nodiscard]] std::string toString(RegistrationMethod m);
[[nodiscard]] std::optional<RegistrationMethod> registrationMethodFromString(const std::string& s);

struct RegistrationSettings {
  RegistrationMethod method = RegistrationMethod::GlobalIcp;
  /// Initial T_scene_model. Absent: the global stage runs whatever the method.
  std::optional<geometry::Pose> initialGuess;

  // Preprocessing of the scene
  std::optional<CropBox> crop;          ///< none: keep every point
  /// The support plane (bench or table top) under the part: removed with its margin from the
  /// cropped scene before DoN and the global search, whatever the crop says. Known (a
  /// project's workbench) or searched (RANSAC; accepted only when largest, at the bottom and
  /// wider than the part, so a part lying on its side keeps its faces).
  SupportPlaneSettings supportPlane;
  double voxel = 0.004;                 ///< scene voxel leaf [m] (0: none)
  /// DoN of the pipeline; none: skip. The paper's r2 = 50 mm and threshold 0.1, but r1 = 12 mm:
  /// at Kinect noise (sigma_z 3-6 mm at 1.5-2 m) and pixel spacing (z / 365 = 5 mm at 2 m) a
  /// 5 mm small scale is noise-dominated and its survivors mislead the global search (pose
  /// errors of about a centimetre). DonSettings{} is the paper's.
  std::optional<DonSettings> don = DonSettings{0.012, 0.05, 0.1};
  std::size_t maxScenePoints = 2500;    ///< points handed to ICP (uniform subsample) (0: all)
  /// Final ICP on the DoN-filtered points (true) or on the whole cropped, voxelized scene
  /// (false; DoN then serves the global search only).
  bool refineOnFiltered = false;

  // ICP
  int maxIterations = 40;               ///< ICP iterations (paper: 10)
  double maxCorrespondenceDistance = 0.05;  ///< [m] (the ICP start; it shrinks toward inlierDistance)
  double inlierDistance = 0.01;         ///< [m] residual that counts as an inlier for the scores
  double transformationEpsilon = 1e-6;  ///< [m or rad] convergence on the update size

  // Global stage
  /// Rotation of the part that is known (upright): T_scene_model.linear() = Rz(yaw) * uprightRotation.
  Eigen::Matrix3d uprightRotation = Eigen::Matrix3d::Identity();
  int yawHypotheses = 24;               ///< yaw samples over 360°
  /// Global-stage poses whose upright axis (uprightRotation's z) leaves the vertical by more
  /// than this are dropped while others are left [rad]: a part resting in its cell's fixtures
  /// cannot lie upside down (kRestingMaxTilt). π: any orientation (a model without a cell).
  double maxTilt = units::kPi;
  double coarseVoxel = 0.012;           ///< model/scene voxel for the search [m]

  // The verdict: converged only when every test passes (the message names those that fail).
  /// Scene points (cropped, plane-free) within inlierDistance of the model: at least this
  /// fraction. The inlier distance is set by the sensor noise (Kinect sigma_z 3-6 mm at
  /// 1.5-2 m; a lidar's ~2 mm): 10 mm by default.
  double minInlierRatio = 0.6;
  /// The model's top surface (seen from above, inside the crop, above the support plane's
  /// margin) with a scene point within coverageDistance: at least this fraction.
  double minCoverage = 0.4;
  double coverageDistance = 0.015;      ///< [m]
  /// The verdict's own tilt limit [rad]: a pose tilted from upright beyond min(maxTilt, this) is
  /// not converged. A part resting on its bench in its cell is found within a degree or two of
  /// upright (kRestingVerdictTilt), while the search keeps maxTilt's wider bound (a tighter
  /// search bound lets a turned-round pose win); π: maxTilt alone.
  double maxVerdictTilt = units::kPi;
  double maxModelToSceneExtent = 4.0;   ///< model diagonal / scene diagonal above this: refuse
  std::uint64_t seed = 1;               ///< subsampling
};

/// @brief maxTilt for a workpiece resting in its cell (its virtual rotation known): 30° [rad].
inline constexpr double kRestingMaxTilt = units::degToRad(30.0);
/// @brief maxVerdictTilt for a workpiece resting on its bench in its cell: 10° [rad].
inline constexpr double kRestingVerdictTilt = units::degToRad(10.0);

struct RegistrationResult {
  geometry::Pose T_scene_model = geometry::Pose::Identity();  ///< model (part) frame → scene (world) frame
  bool converged = false;
  double fitness = 0.0;      ///< mean squared distance of inliers [m²]
  double rmse = 0.0;         ///< sqrt(fitness) [m]
  double inlierRatio = 0.0;  ///< scene points within inlierDistance of the model
  int iterations = 0;        ///< ICP iterations of the final stage
  double time = 0.0;         ///< wall time of the whole call [s]
  std::size_t scenePoints = 0;  ///< points that went into the final ICP
  double coverage = 0.0;     ///< fraction of the model's top surface the scene shows (minCoverage)
  double tilt = 0.0;         ///< of the part's upright axis from the vertical [rad]
  std::optional<Plane> supportPlane;  ///< the plane removed from the scene, if any
  std::size_t supportPlanePoints = 0; ///< scene voxels removed with it
  std::string supportPlaneNote;       ///< what was found, or why a plane found was kept
  std::string message;       ///< why it did not converge, or what was done
};

/// @brief Registers the model cloud (part frame, normals recommended) to the scene clouds
/// (world frame), which are merged first. Errors for unusable input (empty or all-NaN
/// clouds, a crop or filter that leaves nothing); `converged = false` with a reason when it
/// ran but the answer cannot be trusted.
Result<RegistrationResult> registerModel(const PointCloud& model, const std::vector<PointCloud>& scenes,
                                         const RegistrationSettings& settings = {},
                                         const Progress& progress = Progress::none());

/// @brief The same against a model prepared once (RegistrationModel::prepare, or
/// prepareModel below). A model prepared at another coarse voxel than `settings` asks for is
/// prepared again for this call.
Result<RegistrationResult> registerModel(const RegistrationModel& model, const std::vector<PointCloud>& scenes,
                                         const RegistrationSettings& settings = {},
                                         const Progress& progress = Progress::none());

/// @brief RegistrationModel::prepare with the coarse voxel and normal radius `settings` imply.
Result<RegistrationModel> prepareModel(const PointCloud& model, const RegistrationSettings& settings = {});

/// @brief The diagonal of the model's footprint resting at `uprightRotation` (its bounding box
/// in the horizontal plane) [m]: no horizontal face of the part is wider, whatever its yaw.
[[nodiscard]] double horizontalExtent(const PointCloud& model, const Eigen::Matrix3d& uprightRotation);

/// @brief The scene part of registerModel alone: merge, crop, voxel, support plane, DoN.
/// `partExtent` [m] is what a searched support plane must be wider than (horizontalExtent).
Result<PointCloud> preprocessScene(const std::vector<PointCloud>& scenes, const RegistrationSettings& settings,
                                   double partExtent, const Progress& progress = Progress::none());

}  // namespace weldcell::perception
