#pragma once
/// @file
/// @brief Loading a serial chain (RobotModel) from any URDF file: joints and limits, visual
/// and collision geometry, `package://` and relative mesh URIs resolved through search paths.

#include <filesystem>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "kinematics/RobotModel.hpp"

namespace weldcell::kinematics {

struct UrdfLoadOptions {
  /// Folders that hold packages, as in ROS_PACKAGE_PATH: `package://NAME/rest` resolves to
  /// DIR/NAME/rest for the first DIR where that file exists. After them, the URDF's own
  /// folder tree is walked upwards: an ancestor named NAME, or one holding a folder NAME.
  std::vector<std::filesystem::path> packagePaths;
  /// Also search the folders of the ROS_PACKAGE_PATH environment variable (after packagePaths).
  bool useRosPackagePathEnv = false;
  /// Base link of the chain; empty: the URDF's root link.
  std::string baseLink;
  /// Tip link of the chain; empty: the single leaf at the end of the longest chain (most
  /// movable joints, then most joints); an error when two leaves tie.
  std::string tipLink;
  /// Load the mesh files (visual and collision). When false, mesh URIs are still resolved;
  /// one that cannot be resolved becomes a diagnostics warning instead of an error.
  bool loadMeshes = true;
  /// Read `<urdf stem>.robot.json` next to the URDF when present (joint accelerations,
  /// documented OPW parameters). See RobotDescription.hpp.
  bool readDescription = true;
  /// Detect the OPW parameters of 6R chains (sets RobotModel::opw when the chain is OPW).
  bool detectOpw = true;
};

/// @brief Joint acceleration [rad/s^2] used when no description gives one: the joint reaches
/// its velocity limit in kDefaultAccelerationTime seconds (a = v / 0.25 s).
inline constexpr double kDefaultAccelerationTime = 0.25;

/// @brief Loads the chain base -> tip of a URDF file.
///
/// Fixed joints in the chain are kept (as Joint::Type::Fixed); links rigidly attached to chain
/// links (through fixed joints, e.g. `base`, `tool0`, sensor frames) are appended after the
/// chain. Mimic joints in the chain are rejected. Primitives box / cylinder / sphere and
/// meshes (with scale) are read; visual and collision geometry stay apart. Errors name the
/// URDF file and the problem: malformed XML, link not found, no chain from base to tip,
/// ambiguous tip, missing mesh file, a mesh that cannot be read (loadMesh's error).
Result<RobotModel> loadUrdf(const std::filesystem::path& path, const UrdfLoadOptions& options = {});

/// @brief Same as loadUrdf for URDF text. Relative mesh URIs resolve against `baseDir`
/// (default: the current folder); `sourceName` names the text in error messages.
Result<RobotModel> loadUrdfFromString(const std::string& urdfText, const UrdfLoadOptions& options = {},
                                      const std::filesystem::path& baseDir = {},
                                      const std::string& sourceName = "<urdf string>");

/// @brief Resolves a URDF mesh URI (`package://`, `file://`, absolute or relative to
/// `urdfDir`) to an existing file; the error lists the folders searched.
Result<std::filesystem::path> resolveMeshUri(const std::string& uri, const std::filesystem::path& urdfDir,
                                             const UrdfLoadOptions& options);

}  // namespace weldcell::kinematics
