#pragma once
/// @file
/// @brief The cell as perception sees it — the pipeline the GUI and the CLI (capture, register,
/// sweep, demo) share: the fixed scene (bench and fixtures), the real workpiece's pose offset
/// from its virtual one, the default crop box, the capture of the real cell by the virtual
/// sensors, and the registration settings of the cell.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "common/Units.hpp"
#include "geometry/TriangleMesh.hpp"
#include "perception/PointCloud.hpp"
#include "perception/Preprocess.hpp"
#include "perception/Registration.hpp"
#include "perception/VirtualSensor.hpp"
#include "project/CellModel.hpp"

namespace weldcell::project {

/// @brief A closed box mesh of edge lengths `size` [m], centred on its frame.
[[nodiscard]] geometry::TriangleMesh boxMesh(const Eigen::Vector3d& size);

/// @brief The bench, the robot's pedestal and the fixtures at their world poses. Mesh fixtures use `fixtureMeshes`
/// (CellModel::fixtureMeshes) where loaded and read their file otherwise.
Result<std::vector<perception::SceneObject>> fixedSceneObjects(const Cell& cell,
                                                               const std::vector<std::shared_ptr<const geometry::TriangleMesh>>& fixtureMeshes = {});

/// @brief Where the real workpiece is in a simulated cell: the virtual pose turned by `yaw`
/// [rad] about the world z axis (through the part origin) and moved by `offset` [m] in the world
/// (the CLI's `capture --part-offset x,y,z,yaw`).
[[nodiscard]] geometry::Pose offsetPartPose(const geometry::Pose& T_world_part, const Eigen::Vector3d& offset, double yaw);

/// @brief Crop box in the work frame around the workpiece at its virtual pose: `margin` [m]
/// around its bounds, from 5 mm over the bench top (the bench is cut away).
[[nodiscard]] perception::CropBox defaultCropBox(const Cell& cell, const geometry::TriangleMesh& workpiece, double margin);

struct CellCaptureOptions {
  geometry::Pose T_world_part_real = geometry::Pose::Identity();  ///< where the workpiece really is
  bool noise = true;          ///< the sensors' noise models; false: exact depth
  std::uint64_t seed = 1;     ///< noise seed of the first sensor (+1 per sensor)
};

/// @brief Captures the real cell (fixed scene + the workpiece at T_world_part_real) with every
/// sensor of the cell: one world-frame cloud per sensor, in the cell's order. Errors name the
/// sensor that sees nothing.
Result<std::vector<perception::PointCloud>> captureCell(const CellModel& model, const CellCaptureOptions& options,
                                                        const Progress& progress = Progress::none());

/// @brief Grabs one frame per sensor of the cell from the connected OpenNI2 devices (the k-th
/// sensor from device #k, PCL's grabber) into the world frame by each sensor's pose. Errors say
/// "this build has no OpenNI2 support", "no OpenNI2 device connected", or the device's failure,
/// naming the sensor.
Result<std::vector<perception::PointCloud>> captureCellLive(const CellModel& model,
                                                            const Progress& progress = Progress::none());

/// @brief The workbench's top as the support plane under the part (world frame, normal up).
[[nodiscard]] perception::Plane workbenchTopPlane(const Cell& cell);

/// @brief The support plane of the cell's registration: the workbench top, known, with the
/// default crop's 5 mm clearance as its margin.
[[nodiscard]] perception::SupportPlaneSettings benchSupportPlane(const Cell& cell);

/// @brief The verdict's and the search's tilt limit for a cell's workpiece [rad]: it rests as the
/// virtual one does, so a pose tilted further is not it. 30 deg: 10 deg (which would refuse a
/// pose turned 28.8 deg about the chord, 400 mm up, seed 7, that passes) changes the search's
/// dropping of tilted poses, and the K joint turned round (seed 99, 600 mm up) came back; a
/// separate, tighter verdict limit is to come.
inline constexpr double kCellMaxTilt = perception::kRestingMaxTilt;

/// @brief Registration settings for the cell: the virtual part's rotation as the known upright
/// rotation, defaultCropBox(margin) as the crop and the workbench top as the known support
/// plane; everything else at its default.
[[nodiscard]] perception::RegistrationSettings cellRegistrationSettings(const CellModel& model, double margin = 0.35);

}  // namespace weldcell::project
