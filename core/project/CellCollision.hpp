#pragma once
/// @file
/// @brief The Cell -> planning adapter: the collision world of a loaded cell (robot at its
/// base pose, torch, workbench, workpiece at T_world_part, fixtures), the IK-backed goal
/// configurations, and a PlanRequest from the cell's planner settings.
///
/// Header-only on purpose: core/project does not link weldcell_collision/planning (it comes
/// after them in the dependency order but its CMakeLists is not ours to change); the
/// executables link weldcell_core, which holds every module. Move it to a .cpp once
/// weldcell_project DEPENDS on weldcell_planning.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "common/AtomicFile.hpp"
#include "common/Diagnostics.hpp"
#include "planning/PlanSequence.hpp"
#include "planning/PlanningTypes.hpp"
#include "project/CellModel.hpp"
#include "project/GoalReach.hpp"

namespace weldcell::project {

/// @brief The collision world's name of the robot's pedestal (RobotSetup::pedestal).
inline constexpr const char* kPedestalObject = "robot_pedestal";

struct CellCollisionOptions {
  int acmSamples = 5000;      ///< self-collision sampling when no stored matrix is found
  std::uint64_t acmSeed = 1;
};

/// @brief Where the robot's allowed-collision matrix is stored: `<urdf stem>.acm.json` next to
/// the URDF (format weldcell-acm, see collision/AllowedCollisionMatrix.hpp).
inline std::filesystem::path acmPathFor(const std::filesystem::path& urdf) {
  return urdf.parent_path() / (urdf.stem().string() + ".acm.json");
}

/// @brief Collision world of the cell. The ACM is read from acmPathFor(urdf) when present,
/// else computed (seeded) — its JSON can then be saved there with acm.toJson().
inline Result<collision::CollisionWorld> makeCollisionWorld(const CellModel& model, const CellCollisionOptions& o = {}) {
  const auto& cell = model.cell;
  auto world = collision::CollisionWorld::create(std::make_shared<kinematics::RobotModel>(model.robot), cell.robot.T_world_base);
  if (!world) return world.error().withContext(cell.sourcePath.string());
  std::vector<kinematics::Shape> tool = model.tool.collisions;
  if (tool.empty() && !model.tool.visuals.empty()) {
    tool = model.tool.visuals;
    diagnostics::warning("collision", "tool '" + model.tool.name + "' has no collision geometry: its visual meshes are used");
  }
  if (auto st = world->setTool(tool); !st) return st.error().withContext("tool '" + model.tool.name + "'");
  auto add = [&](const std::string& name, kinematics::Shape s, const geometry::Pose& T) -> Status {
    return world->addObject({name, std::move(s), T});
  };
  kinematics::Shape bench;
  bench.type = kinematics::Shape::Type::Box;
  bench.size = cell.workbench.size;
  if (auto st = add("workbench", bench, cell.workbench.T_world_bench); !st) return st.error();
  if (cell.robot.pedestal) {
    kinematics::Shape pedestal;
    pedestal.type = kinematics::Shape::Type::Box;
    pedestal.size = *cell.robot.pedestal;
    if (auto st = add(kPedestalObject, pedestal, cell.robot.T_world_pedestal()); !st) return st.error();
  }
  if (!model.workpiece.empty()) {
    kinematics::Shape wp;
    wp.type = kinematics::Shape::Type::Mesh;
    wp.mesh = std::make_shared<geometry::TriangleMesh>(model.workpiece);
    if (auto st = add("workpiece", wp, cell.workpiece.T_world_part); !st) return st.error();
  }
  for (std::size_t i = 0; i < cell.fixtures.size(); ++i) {
    const auto& f = cell.fixtures[i];
    kinematics::Shape s;
    if (i < model.fixtureMeshes.size() && model.fixtureMeshes[i]) {
      s.type = kinematics::Shape::Type::Mesh;
      s.mesh = model.fixtureMeshes[i];
    } else {
      s.type = kinematics::Shape::Type::Box;
      s.size = f.boxSize;
    }
    const std::string name = f.name.empty() ? "fixture_" + std::to_string(i) : f.name;
    if (auto st = add(name, s, f.T_world_fixture); !st) return st.error();
  }
  collision::AllowedCollisionMatrix acm;
  const auto stored = acmPathFor(cell.robot.urdf);
  bool loaded = false;
  if (!cell.robot.urdf.empty() && std::filesystem::exists(stored)) {
    if (auto text = readFile(stored); text) {
      if (auto parsed = collision::AllowedCollisionMatrix::fromJson(*text); parsed) {
        acm = std::move(*parsed);
        loaded = true;
      } else {
        diagnostics::warning("collision", stored.string() + ": " + parsed.error().message + " (recomputing)");
      }
    }
  }
  if (!loaded) acm = world->computeAllowedCollisions(o.acmSamples, o.acmSeed);
  // the robot stands on its pedestal: the base link touches it by design
  if (cell.robot.pedestal && !model.robot.links.empty())
    acm.allow(model.robot.links.front().name, kPedestalObject, collision::AllowedCollisionMatrix::Reason::User);
  world->setAllowedCollisions(std::move(acm));
  return world;
}

/// @brief The hook GoalReach takes: true when q touches nothing (limits not included).
inline CollisionCheck collisionCheckOf(const collision::CollisionWorld& world) {
  auto w = std::make_shared<collision::CollisionWorld>(world);  // own copy: queries move cached objects
  return [w](const kinematics::JointVector& q) { return !w->firstCollision(q).has_value(); };
}

/// @brief The named goals with their usable IK configurations (preferred first); a goal whose
/// IK gives none keeps an empty list (the planner then reports it). `names` empty: all goals.
inline Result<std::vector<planning::NamedGoal>> planningGoals(const CellModel& model, const collision::CollisionWorld& world,
                                                             const std::vector<std::string>& names = {}) {
  std::vector<planning::NamedGoal> out;
  const auto check = collisionCheckOf(world);
  auto one = [&](const Goal& g) {
    const auto reach = solveGoal(model, g, check);
    planning::NamedGoal ng{g.name, {}};
    for (const auto& c : reach.solutions)
      if (c.usable()) ng.configurations.push_back(c.q);
    out.push_back(std::move(ng));
  };
  if (names.empty()) {
    for (const auto& g : model.cell.goals) one(g);
    return out;
  }
  for (const auto& n : names) {
    const int i = model.cell.goalIndex(n);
    if (i < 0) return Error::notFound(model.cell.sourcePath.string() + ": no goal named '" + n + "'");
    one(model.cell.goals[static_cast<std::size_t>(i)]);
  }
  return out;
}

/// @brief PlanRequest settings from the cell's planner settings (start/goals left empty).
inline Result<planning::PlanRequest> planRequestFromCell(const CellModel& model) {
  const auto& s = model.cell.planner;
  planning::PlanRequest r;
  auto p = planning::parsePlanner(s.planner);
  if (!p) return p.error().withContext(model.cell.sourcePath.string() + ": planner");
  r.planner = *p;
  r.objective = s.objective == "path_length" ? planning::ObjectiveType::Length : planning::ObjectiveType::CPos;
  r.timeLimit_s = s.timeLimit;
  r.seed = static_cast<std::uint32_t>(s.seed);
  r.settings.simplify = s.simplify;
  if (s.collisionResolution > 0) r.settings.motionResolution = std::min(s.collisionResolution, r.settings.motionResolution);
  r.settings.velocityScale = s.velocityScale;
  r.settings.accelerationScale = s.accelerationScale;
  return r;
}

/// @brief The main job's planning stage for the demo: home -> goals[0] -> goals[1] -> ... (names of
/// the cell's goals; empty: all goals in order), each through every usable IK solution (nearest
/// first), joined and densely re-checked. `request` gives planner, objective, time, seed and
/// settings (planRequestFromCell gives the cell's). A goal without a usable IK solution fails
/// its leg with GoalOutOfLimits/InvalidInput and a message naming it.
inline Result<planning::SequenceResult> planCellSequence(const CellModel& model, const collision::CollisionWorld& world,
                                                         const std::vector<std::string>& goalNames,
                                                         const planning::PlanRequest& request, bool returnHome = false,
                                                         const Progress& progress = Progress::none()) {
  auto goals = planningGoals(model, world, goalNames);
  if (!goals) return goals.error();
  planning::SequenceRequest s;
  s.home = model.home;
  s.goals = std::move(*goals);
  s.returnHome = returnHome;
  s.base = request;
  return planning::planSequence(world, model.tool.T_flange_tcp, s, progress);
}

}  // namespace weldcell::project
