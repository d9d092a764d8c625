#pragma once
/// @file
/// @brief The Cell -> planning adapter: the collision world of a loaded cell (robot at its
/// base pose, torch, workbench, workpiece at T_world_part, fixtures) with the robot's stored
/// allowed-collision matrix, the IK-backed goal configurations, and a PlanRequest from the
/// cell's planner settings.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/AtomicFile.hpp"   // callers used to get it (and Diagnostics) from the old header
#include "common/Diagnostics.hpp"
#include "common/Progress.hpp"
#include "geometry/TubularJoint.hpp"
#include "planning/PlanSequence.hpp"
#include "planning/PlanningTypes.hpp"
#include "project/CellModel.hpp"
#include "project/GoalReach.hpp"

namespace weldcell::project {

/// @brief The collision world's name of the robot's pedestal (RobotSetup::pedestal).
inline constexpr const char* kPedestalObject = "robot_pedestal";

struct CellCollisionOptions {
  int acmSamples = 5000;  ///< self-collision sampling (the tool's pairs; all pairs when no stored matrix is usable)
  std::uint64_t acmSeed = 1;
};

/// @brief Where the robot's allowed-collision matrix is stored: `<urdf stem>.acm.json` next to
/// the URDF (format weldcell-acm, see collision/AllowedCollisionMatrix.hpp).
[[nodiscard]] std::filesystem::path acmPathFor(const std::filesystem::path& urdf);

/// @brief The robot's own matrix (link pairs, no tool), sampled, with the robot's name and
/// collision fingerprint recorded: what acmPathFor() holds (`weldcell-cli acm` writes it).
Result<collision::AllowedCollisionMatrix> computeRobotAllowedCollisions(const kinematics::RobotModel& robot,
                                                                       int samples = 5000, std::uint64_t seed = 1);

/// @brief The collision object of a parametric tubular joint, named "workpiece": the chord and
/// each brace as a solid cylinder (a brace from the chord axis to its end), in the part frame.
/// Exact up to the closed bores, so at least as cautious as the joint's mesh.
Result<collision::EnvironmentObject> tubularJointCollisionObject(const geometry::TubularJointParameters& joint,
                                                                 const geometry::Pose& T_world_part);

/// @brief Collision world of the cell: the workpiece as tubularJointCollisionObject() when it is
/// parametric, else as its mesh; fixtures as boxes or meshes. The robot's matrix is read from acmPathFor(urdf) when it
/// is there and its fingerprint matches this robot (then only the tool's pairs are sampled),
/// else every pair is sampled; a diagnostic (source "collision") says which and why.
Result<collision::CollisionWorld> makeCollisionWorld(const CellModel& model, const CellCollisionOptions& o = {});

/// @brief The hook GoalReach takes: true when q touches nothing (limits not included).
CollisionCheck collisionCheckOf(const collision::CollisionWorld& world);

/// @brief The named goals with their usable IK configurations (preferred first); a goal whose
/// IK gives none keeps an empty list (the planner then reports it). `names` empty: all goals.
Result<std::vector<planning::NamedGoal>> planningGoals(const CellModel& model, const collision::CollisionWorld& world,
                                                      const std::vector<std::string>& names = {});

/// @brief PlanRequest settings from the cell's planner settings (start/goals left empty):
/// planner, objective (integral_cost: the weighted c_pos/c_orient objective with the cell's
/// weights), time, seed, range, motion resolution, simplification, speed scales.
Result<planning::PlanRequest> planRequestFromCell(const CellModel& model);

/// @brief The main job's planning stage for the demo: home -> goals[0] -> goals[1] -> ... (names of
/// the cell's goals; empty: all goals in order), each through every usable IK solution (nearest
/// first), joined and densely re-checked. `request` gives planner, objective, time, seed and
/// settings (planRequestFromCell gives the cell's). A goal without a usable IK solution fails
/// its leg with GoalOutOfLimits/InvalidInput and a message naming it.
Result<planning::SequenceResult> planCellSequence(const CellModel& model, const collision::CollisionWorld& world,
                                                  const std::vector<std::string>& goalNames,
                                                  const planning::PlanRequest& request, bool returnHome = false,
                                                  const Progress& progress = Progress::none());

}  // namespace weldcell::project
