#pragma once
/// @file
/// @brief A robot and a cell built in code (no files): an OPW arm with the IRB 2600 class
/// dimensions of DESIGN.md, capsule/box links, a torch, and a TKY-like cell of primitives
/// (floor, workbench, chord, brace, fixtures, a post). Shared by the collision, planning
/// and export tests and by the benchmarks.

#include <memory>

#include "collision/CollisionWorld.hpp"
#include "common/Units.hpp"
#include "geometry/Pose.hpp"
#include "kinematics/RobotModel.hpp"

namespace weldcell::test {

using kinematics::JointVector;
using kinematics::Shape;

inline Shape capsule(double r, double len, const geometry::Pose& T) {
  Shape s;
  s.type = Shape::Type::Capsule;
  s.radius = r;
  s.length = len;
  s.T_link_shape = T;
  return s;
}
inline Shape box(const Eigen::Vector3d& size, const geometry::Pose& T) {
  Shape s;
  s.type = Shape::Type::Box;
  s.size = size;
  s.T_link_shape = T;
  return s;
}
inline Shape cylinder(double r, double len, const geometry::Pose& T) {
  Shape s;
  s.type = Shape::Type::Cylinder;
  s.radius = r;
  s.length = len;
  s.T_link_shape = T;
  return s;
}
inline Shape sphere(double r, const geometry::Pose& T) {
  Shape s;
  s.type = Shape::Type::Sphere;
  s.radius = r;
  s.T_link_shape = T;
  return s;
}
inline geometry::Pose at(double x, double y, double z) {
  geometry::Pose T = geometry::Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}
/// Pose at (x,y,z) whose local z points along the parent's x (capsules along the forearm).
inline geometry::Pose alongX(double x, double y, double z) {
  geometry::Pose T = at(x, y, z);
  T.linear() = Eigen::AngleAxisd(units::kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return T;
}

/// @brief 6-axis OPW arm: a1 0.150, a2 -0.115, c1 0.445, c2 0.700, c3 0.795, c4 0.085 m;
/// limits +-180, -95..155, -180..75, +-400, +-120, +-400 deg; speeds 175 x3, 360 x3 deg/s;
/// accelerations twice the speeds per second; tip link "tool0" (z out of the flange).
inline std::shared_ptr<kinematics::RobotModel> makeOpwRobot() {
  using kinematics::Joint;
  using units::degToRad;
  auto m = std::make_shared<kinematics::RobotModel>();
  m->name = "test_opw_arm";
  const char* names[] = {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6", "tool0"};
  for (const char* n : names) m->links.push_back({n, {}, {}});
  m->links[0].collisions = {box({0.5, 0.5, 0.3}, at(0, 0, 0.15))};
  m->links[1].collisions = {capsule(0.15, 0.15, at(0.05, 0, 0.38))};
  m->links[2].collisions = {capsule(0.10, 0.70, at(0, 0, 0.35))};
  m->links[3].collisions = {capsule(0.09, 0.30, alongX(0.02, 0, 0.115))};
  m->links[4].collisions = {capsule(0.07, 0.50, alongX(0.42, 0, 0))};
  m->links[5].collisions = {sphere(0.07, at(0.02, 0, 0))};
  m->links[6].collisions = {cylinder(0.045, 0.03, alongX(0.0, 0, 0))};
  const Eigen::Vector3d origins[] = {{0, 0, 0}, {0.150, 0, 0.445}, {0, 0, 0.700}, {0, 0, 0.115}, {0.795, 0, 0}, {0.085, 0, 0}};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  const double lo[] = {-180, -95, -180, -400, -120, -400}, hi[] = {180, 155, 75, 400, 120, 400};
  const double vel[] = {175, 175, 175, 360, 360, 360}, acc[] = {350, 350, 350, 700, 700, 700};
  for (int k = 0; k < 6; ++k) {
    Joint j;
    j.name = "joint_" + std::to_string(k + 1);
    j.type = Joint::Type::Revolute;
    j.T_parent_joint = at(origins[k].x(), origins[k].y(), origins[k].z());
    j.axis = axes[k];
    j.limits = {degToRad(lo[k]), degToRad(hi[k]), degToRad(vel[k]), degToRad(acc[k]), 0.0};
    j.parentLink = k;
    j.childLink = k + 1;
    m->joints.push_back(j);
    m->activeJoints.push_back(k);
  }
  Joint flange;
  flange.name = "joint_6-tool0";
  flange.type = Joint::Type::Fixed;
  flange.T_parent_joint = alongX(0, 0, 0);
  flange.parentLink = 6;
  flange.childLink = 7;
  m->joints.push_back(flange);
  m->tipLink = 7;
  return m;
}

/// @brief Torch in the flange (tool0) frame: a body at the flange and a straight neck; TCP 0.32 m out.
inline std::vector<Shape> makeTorch() {
  return {cylinder(0.035, 0.08, at(0, 0, 0.04)), capsule(0.018, 0.20, at(0, 0, 0.19))};
}
inline geometry::Pose torchTcp() { return at(0, 0, 0.32); }

/// @brief The code-built cell: floor, workbench, TKY chord and brace, two fixtures, a post.
inline collision::CollisionWorld makeCell(bool withRobotAcm = true) {
  auto world = collision::CollisionWorld::create(makeOpwRobot()).value();
  (void)world.setTool(makeTorch());
  auto add = [&](const std::string& name, Shape s, const geometry::Pose& T) {
    (void)world.addObject({name, std::move(s), T});
  };
  add("floor", box({4, 4, 0.02}, geometry::Pose::Identity()), at(0, 0, -0.011));
  add("workbench", box({0.8, 1.2, 0.6}, geometry::Pose::Identity()), at(1.25, 0, 0.3));
  geometry::Pose chord = at(1.25, 0, 0.76);
  chord.linear() = Eigen::AngleAxisd(units::kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  add("chord", cylinder(0.11, 1.0, geometry::Pose::Identity()), chord);
  add("brace", cylinder(0.08, 0.45, geometry::Pose::Identity()), at(1.25, 0, 1.09));
  add("fixture_left", box({0.12, 0.12, 0.05}, geometry::Pose::Identity()), at(1.25, 0.35, 0.625));
  add("fixture_right", box({0.12, 0.12, 0.05}, geometry::Pose::Identity()), at(1.25, -0.35, 0.625));
  add("post", box({0.08, 0.08, 1.0}, geometry::Pose::Identity()), at(1.0, 0.62, 1.1));
  if (withRobotAcm) {
    auto acm = world.computeAllowedCollisions(2000, 7);
    acm.allow("base_link", "floor");
    world.setAllowedCollisions(acm);
  }
  return world;
}

inline JointVector deg(std::initializer_list<double> d) {
  JointVector q(static_cast<Eigen::Index>(d.size()));
  Eigen::Index i = 0;
  for (double v : d) q[i++] = units::degToRad(v);
  return q;
}

/// Home and three weld-approach configurations of the code-built cell (torch at 45 deg
/// towards the brace foot: front, +y side, -y side).
inline JointVector home() { return deg({0, -30, 10, 0, 60, 0}); }
inline JointVector goal1() { return deg({0, -8.109, 13.601, 0, 39.507, 0}); }
inline JointVector goal2() { return deg({17.1765, 31.2412, -31.0888, -43.671, 101.943, 28.5139}); }
inline JointVector goal3() { return deg({-17.1765, 31.2412, -31.0888, 43.671, 101.943, -157.736}); }

}  // namespace weldcell::test
