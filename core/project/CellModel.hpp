#pragma once
/// @file
/// @brief CellModel: a Cell with the resources it names loaded — the robot from its URDF, the
/// tool, the workpiece mesh (generated from the joint parameters or read from a file), the
/// fixture meshes — and the weld sections of a parametric workpiece.
///
/// The collision world (planning) and the virtual sensors (perception) are built from this.

#include <filesystem>
#include <memory>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "geometry/TriangleMesh.hpp"
#include "geometry/TubularJoint.hpp"
#include "geometry/WeldSection.hpp"
#include "kinematics/RobotModel.hpp"
#include "kinematics/Tool.hpp"
#include "project/Cell.hpp"

namespace weldcell::project {

struct CellModelOptions {
  /// Load the robot's, tool's and fixtures' mesh files (false: kinematics and primitives only,
  /// e.g. for `weldcell-cli goals`). The workpiece mesh is always made or loaded.
  bool loadMeshes = true;
  geometry::TubularJointTessellation tessellation;  ///< parametric workpieces
};

struct CellModel {
  Cell cell;
  kinematics::RobotModel robot;
  kinematics::Tool tool;                 ///< from the tool file, or built from the inline tool
  geometry::TriangleMesh workpiece;      ///< in the part frame [m]
  /// Weld sections of a parametric workpiece, brace by brace (empty for a mesh workpiece).
  std::vector<geometry::WeldSection> sections;
  /// One per cell.fixtures entry: the mesh in the fixture frame, nullptr for a box.
  std::vector<std::shared_ptr<const geometry::TriangleMesh>> fixtureMeshes;
  kinematics::JointVector home;          ///< cell.home checked against the robot (zeros when empty)

  /// @brief TCP pose in the world at configuration q: T_world_base * FK(q) * T_flange_tcp.
  [[nodiscard]] geometry::Pose tcpInWorld(const kinematics::JointVector& q) const;
  /// @brief A world TCP pose in the robot base frame (what IK takes with the tool).
  [[nodiscard]] geometry::Pose tcpInBase(const geometry::Pose& T_world_tcp) const;
};

/// @brief Loads every resource the cell names. Errors name the file (URDF, tool, mesh) or the
/// cell's field ("cell.wcell: home_deg: 5 values, but robot 'abb_irb2600' has 6 joints").
Result<CellModel> loadCellModel(const Cell& cell, const CellModelOptions& options = {},
                                const Progress& progress = Progress::none());

/// @brief The model of an edited cell, reusing what `previous` loaded where the edit left its
/// source unchanged: the robot (same URDF, packages, links), the tool (same file and mesh), the
/// workpiece mesh (same mesh file or joint parameters), the fixture meshes (same files). A pose
/// edit therefore loads nothing. Weld sections and configurations are recomputed and checked as
/// loadCellModel does; on error nothing of `previous` changes.
Result<CellModel> rebuildCellModel(const CellModel& previous, const Cell& cell, const CellModelOptions& options = {});

/// @brief loadProject + loadCellModel.
Result<CellModel> loadCellModel(const std::filesystem::path& projectFile, const CellModelOptions& options = {},
                                const Progress& progress = Progress::none());

}  // namespace weldcell::project
