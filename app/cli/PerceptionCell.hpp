#pragma once
/// @file
/// @brief CLI glue between a project Cell and core/perception (perception itself does not
/// depend on project): the cell's real scene, sensors and workpiece as perception inputs,
/// and the shared loaders of the capture, model-cloud, register and sweep commands.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/Result.hpp"
#include "perception/ModelCloud.hpp"
#include "perception/Preprocess.hpp"
#include "perception/Registration.hpp"
#include "perception/VirtualSensor.hpp"
#include "project/Cell.hpp"

namespace weldcell::cli {

struct PerceptionCell {
  project::Cell cell;
  geometry::TriangleMesh workpiece;             ///< part frame
  std::vector<perception::SceneObject> fixed;   ///< bench + fixtures, world poses
  std::vector<perception::SensorSpec> sensors;
};

/// @brief Loads the project and the meshes it names (joint generated, fixture meshes read).
Result<PerceptionCell> loadPerceptionCell(const std::filesystem::path& project);

/// @brief Crop box in the work frame around the workpiece's virtual pose: `margin` [m] around
/// its bounds in the bench plane and above, from 5 mm over the bench top.
[[nodiscard]] perception::CropBox defaultCrop(const PerceptionCell& pc, double margin);

/// @brief A mesh (.stl .obj .dae, or a .ply with faces) becomes a model cloud; a cloud file
/// (.pcd, or a .ply without faces) is read as is.
Result<perception::PointCloud> loadModel(const std::filesystem::path& path, const perception::ModelCloudSettings& s);

/// @brief "xmin,xmax,ymin,ymax,zmin,zmax" [m].
Result<Eigen::AlignedBox3d> parseCrop(const std::string& text);
/// @brief "x,y,z,roll,pitch,yaw" [m, deg].
Result<geometry::Pose> parsePose6(const std::string& text, const std::string& flag);
/// @brief "r1,r2,threshold" [m, m, -], or "off".
Result<std::optional<perception::DonSettings>> parseDon(const std::string& text);
/// @brief "icp" | "icp-plane" | "global-icp"; the error names `flag` ("--method").
Result<perception::RegistrationMethod> parseRegistrationMethod(const std::string& text, const std::string& flag);

/// @brief {"matrix", "translation", "rpy_deg"} of a pose.
[[nodiscard]] nlohmann::json poseJson(const geometry::Pose& T);

}  // namespace weldcell::cli
