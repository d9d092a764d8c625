#include "project/GoalReach.hpp"

#include <cmath>

#include "common/Units.hpp"

namespace weldcell::project {
namespace {

using units::kPi;

/// The same arm with every revolute joint free on (-pi, pi]: its solutions are all the arm's
/// solutions, one per branch, whatever the limits.
kinematics::RobotModel withoutLimits(const kinematics::RobotModel& robot) {
  kinematics::RobotModel free = robot;
  for (int j : free.activeJoints) {
    auto& joint = free.joints[static_cast<std::size_t>(j)];
    if (joint.type != kinematics::Joint::Type::Revolute) continue;
    joint.limits.lower = -kPi;
    joint.limits.upper = kPi;
  }
  return free;
}

double wrapToPi(double a) {
  const double w = std::remainder(a, 2.0 * kPi);
  return w <= -kPi ? w + 2.0 * kPi : w;
}

/// True when a and b are the same configuration up to whole turns of revolute joints.
bool sameUpToTurns(const kinematics::RobotModel& robot, const kinematics::JointVector& a, const kinematics::JointVector& b) {
  for (int i = 0; i < robot.dof(); ++i) {
    const auto& joint = robot.joints[static_cast<std::size_t>(robot.activeJoints[static_cast<std::size_t>(i)])];
    const double d = joint.type == kinematics::Joint::Type::Prismatic ? a[i] - b[i] : wrapToPi(a[i] - b[i]);
    if (std::abs(d) > 1e-6) return false;
  }
  return true;
}

}  // namespace

GoalReach solveGoal(const CellModel& model, const Goal& goal, const CollisionCheck& collisionFree) {
  GoalReach reach;
  reach.goal = goal.name;
  const kinematics::JointVector near = goal.preferredConfiguration ? *goal.preferredConfiguration : model.home;
  const geometry::Pose T_base_tcp = model.tcpInBase(goal.T_world_tcp);
  const kinematics::IkResult within = kinematics::solveIkForTcp(model.robot, model.tool, T_base_tcp, &near);
  reach.status = within.status;
  reach.message = within.message;
  for (const auto& q : within.solutions) reach.solutions.push_back({q, true, std::nullopt});

  const kinematics::RobotModel free = withoutLimits(model.robot);
  const kinematics::IkResult all = kinematics::solveIkForTcp(free, model.tool, T_base_tcp, &near);
  for (const auto& q : all.solutions) {
    bool known = false;
    for (const auto& s : within.solutions) known = known || sameUpToTurns(model.robot, q, s);
    if (known) continue;
    kinematics::JointVector wrapped = q;
    for (const auto& c : reach.solutions) known = known || (!c.withinLimits && sameUpToTurns(model.robot, c.q, q));
    if (!known) reach.solutions.push_back({wrapped, false, std::nullopt});
  }

  for (std::size_t i = 0; i < reach.solutions.size(); ++i) {
    auto& c = reach.solutions[i];
    if (collisionFree) c.collisionFree = collisionFree(c.q);
    if (reach.chosen < 0 && c.usable()) reach.chosen = static_cast<int>(i);
  }
  if (reach.chosen < 0 && reach.message.empty())
    reach.message = reach.solutions.empty() ? "no IK solution" : "every solution within the limits collides";
  return reach;
}

std::vector<GoalReach> solveGoals(const CellModel& model, const CollisionCheck& collisionFree) {
  std::vector<GoalReach> out;
  out.reserve(model.cell.goals.size());
  for (const auto& g : model.cell.goals) out.push_back(solveGoal(model, g, collisionFree));
  return out;
}

}  // namespace weldcell::project
