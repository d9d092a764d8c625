#include "project/CellCollision.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <optional>

#include "collision/RobotFingerprint.hpp"
#include "common/AtomicFile.hpp"
#include "common/Diagnostics.hpp"

namespace weldcell::project {

namespace {

kinematics::Shape cylinderAlong(const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length, double radius) {
  kinematics::Shape s;
  s.type = kinematics::Shape::Type::Cylinder;
  s.radius = radius;
  s.length = length;
  s.T_link_shape = geometry::Pose::Identity();
  s.T_link_shape.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir.normalized()).toRotationMatrix();
  s.T_link_shape.translation() = from + 0.5 * length * dir.normalized();
  return s;
}

}  // namespace

Result<collision::EnvironmentObject> tubularJointCollisionObject(const geometry::TubularJointParameters& joint,
                                                                 const geometry::Pose& T_world_part) {
  auto braces = geometry::resolveBraces(joint);
  if (!braces) return braces.error();
  collision::EnvironmentObject o;
  o.name = "workpiece";
  o.T_world_object = T_world_part;
  o.shape = cylinderAlong({-0.5 * joint.chordLength, 0, 0}, Eigen::Vector3d::UnitX(), joint.chordLength,
                          0.5 * joint.chordOuterDiameter);
  for (const auto& b : *braces) o.moreShapes.push_back(cylinderAlong(b.origin, b.d, b.length, b.outerRadius));
  return o;
}

namespace {

Status addEnvironment(collision::CollisionWorld& world, const CellModel& model) {
  const auto& cell = model.cell;
  auto add = [&](const std::string& name, kinematics::Shape s, const geometry::Pose& T) -> Status {
    return world.addObject({name, std::move(s), T});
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
  if (cell.workpiece.joint) {
    // the parametric joint as its solid tubes: exact cylinders (the mesh's facets lie within
    // them), bores closed — a few primitives instead of a BVH over thousands of triangles
    auto wp = tubularJointCollisionObject(*cell.workpiece.joint, cell.workpiece.T_world_part);
    if (!wp) return wp.error().withContext(model.cell.sourcePath.string() + ": workpiece.tubular_joint");
    if (auto st = world.addObject(*wp); !st) return st.error();
  } else if (!model.workpiece.empty()) {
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
  return {};
}

/// The stored robot matrix when it is there, readable and made for this robot; else nothing,
/// with a diagnostic saying why.
std::optional<collision::AllowedCollisionMatrix> storedRobotMatrix(const CellModel& model) {
  const auto& urdf = model.cell.robot.urdf;
  if (urdf.empty()) return std::nullopt;
  const auto path = acmPathFor(urdf);
  const std::string regenerate = " (store one with: weldcell-cli acm " + urdf.string() + ")";
  if (!std::filesystem::exists(path)) {
    diagnostics::info("collision", "no stored allowed-collision matrix " + path.string() +
                                       ": computed by sampling" + regenerate);
    return std::nullopt;
  }
  auto text = readFile(path);
  if (!text) {
    diagnostics::warning("collision", text.error().message + ": recomputed by sampling");
    return std::nullopt;
  }
  auto parsed = collision::AllowedCollisionMatrix::fromJson(*text);
  if (!parsed) {
    diagnostics::warning("collision", path.string() + ": " + parsed.error().message + ": recomputed by sampling" + regenerate);
    return std::nullopt;
  }
  const auto fingerprint = collision::robotCollisionFingerprint(model.robot);
  if (parsed->robotFingerprint != fingerprint) {
    diagnostics::warning("collision", path.string() + ": made for other robot geometry (fingerprint '" +
                                          parsed->robotFingerprint + "', robot '" + model.robot.name + "' has '" +
                                          fingerprint + "'): recomputed by sampling" + regenerate);
    return std::nullopt;
  }
  diagnostics::info("collision", "allowed-collision matrix of robot '" + model.robot.name + "' loaded from " + path.string());
  return std::move(*parsed);
}

}  // namespace

std::filesystem::path acmPathFor(const std::filesystem::path& urdf) {
  return urdf.parent_path() / (urdf.stem().string() + ".acm.json");
}

Result<collision::AllowedCollisionMatrix> computeRobotAllowedCollisions(const kinematics::RobotModel& robot, int samples,
                                                                       std::uint64_t seed) {
  if (samples < 1) return Error::invalid("allowed-collision matrix: samples must be at least 1");
  auto world = collision::CollisionWorld::create(std::make_shared<kinematics::RobotModel>(robot));
  if (!world) return world.error();
  auto acm = world->computeAllowedCollisions(samples, seed);
  acm.robot = robot.name;
  acm.robotFingerprint = collision::robotCollisionFingerprint(robot);
  return acm;
}

Result<collision::CollisionWorld> makeCollisionWorld(const CellModel& model, const CellCollisionOptions& o) {
  const auto& cell = model.cell;
  auto world = collision::CollisionWorld::create(std::make_shared<kinematics::RobotModel>(model.robot), cell.robot.T_world_base);
  if (!world) return world.error().withContext(cell.sourcePath.string());
  std::vector<kinematics::Shape> tool = model.tool.collisions;
  if (tool.empty() && !model.tool.visuals.empty()) {
    tool = model.tool.visuals;
    diagnostics::warning("collision", "tool '" + model.tool.name + "' has no collision geometry: its visual meshes are used");
  }
  if (auto st = world->setTool(tool); !st) return st.error().withContext("tool '" + model.tool.name + "'");
  if (auto st = addEnvironment(*world, model); !st) return st.error();
  auto stored = storedRobotMatrix(model);
  auto acm = stored ? world->completeAllowedCollisions(*stored, o.acmSamples, o.acmSeed)
                    : world->computeAllowedCollisions(o.acmSamples, o.acmSeed);
  // the robot stands on its pedestal: the base link touches it by design
  if (cell.robot.pedestal && !model.robot.links.empty())
    acm.allow(model.robot.links.front().name, kPedestalObject, collision::AllowedCollisionMatrix::Reason::User);
  world->setAllowedCollisions(std::move(acm));
  return world;
}

CollisionCheck collisionCheckOf(const collision::CollisionWorld& world) {
  auto w = std::make_shared<collision::CollisionWorld>(world);  // own copy: queries move cached objects
  return [w](const kinematics::JointVector& q) { return !w->firstCollision(q).has_value(); };
}

Result<std::vector<planning::NamedGoal>> planningGoals(const CellModel& model, const collision::CollisionWorld& world,
                                                      const std::vector<std::string>& names) {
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

Result<planning::PlanRequest> planRequestFromCell(const CellModel& model) {
  const auto& s = model.cell.planner;
  planning::PlanRequest r;
  auto p = planning::parsePlanner(s.planner);
  if (!p) return p.error().withContext(model.cell.sourcePath.string() + ": planner");
  r.planner = *p;
  r.objective = s.objective == "path_length" ? planning::ObjectiveType::Length : planning::ObjectiveType::Weighted;
  r.weights = {s.weightPosition, s.weightOrientation};
  r.timeLimit = s.timeLimit;
  r.seed = static_cast<std::uint32_t>(s.seed);
  r.settings.simplify = s.simplify;
  r.settings.range = s.range;
  // the planner's motion-check step; the dense check after planning stays at <= 0.5 deg and 1 mm of TCP travel
  if (s.collisionResolution > 0) r.settings.motionResolution = s.collisionResolution;
  r.settings.velocityScale = s.velocityScale;
  r.settings.accelerationScale = s.accelerationScale;
  return r;
}

Result<planning::SequenceResult> planCellSequence(const CellModel& model, const collision::CollisionWorld& world,
                                                  const std::vector<std::string>& goalNames,
                                                  const planning::PlanRequest& request, bool returnHome,
                                                  const Progress& progress) {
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
