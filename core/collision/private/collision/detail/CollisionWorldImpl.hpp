#pragma once
/// @file
/// @brief Private to core/collision: the FCL side of CollisionWorld. Include only from .cpp
/// files of this module (it names FCL types).

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <memory>
#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "kinematics/LinkFrames.hpp"

namespace weldcell::collision {

namespace detail {

/// One rigid collision body with its shared FCL geometry and its own FCL object.
struct Body {
  std::string name;   ///< link name, "tool" or object name (the ACM key)
  int link = -1;      ///< robot link index it moves with (-1: environment)
  int objectIndex = -1;  ///< environment: index of its EnvironmentObject (a compound has several bodies)
  Pose T_link_body = Pose::Identity();  ///< robot: in the link frame
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  std::unique_ptr<fcl::CollisionObjectd> object;
  Eigen::Vector3d sphereCenterLocal = Eigen::Vector3d::Zero();  ///< bounding sphere in the body frame
  double sphereRadius = 0.0;
  Eigen::Vector3d sphereCenterWorld = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d aabbWorld;  ///< environment only
  /// Oriented box holding the shape, in the body frame (centre, half extents): the second early
  /// out, much tighter than the sphere for long links and long tubes.
  Eigen::Vector3d boxCenterLocal = Eigen::Vector3d::Zero();
  Eigen::Vector3d boxHalf = Eigen::Vector3d::Zero();

  Body() = default;
  Body(const Body& o);
  Body& operator=(const Body& o);
  Body(Body&&) noexcept = default;
  Body& operator=(Body&&) noexcept = default;
};

/// FCL geometry and a bounding sphere (in the shape frame) of a shape; errors name `owner`.
Result<Body> makeBody(const Shape& shape, const std::string& name, const std::string& owner);

}  // namespace detail

struct CollisionWorld::Impl {
  std::shared_ptr<const kinematics::RobotModel> robot;
  Pose T_world_base = Pose::Identity();
  std::vector<detail::Body> robotBodies;   ///< link bodies, then tool bodies
  std::vector<EnvironmentObject> objects;  ///< descriptions
  std::vector<detail::Body> env;           ///< their bodies, in object order (Body::objectIndex)
  AllowedCollisionMatrix acm;

  std::vector<std::pair<int, int>> envPairs;   ///< (robot body, env body) to test
  std::vector<std::pair<int, int>> selfPairs;  ///< (robot body, robot body) to test

  kinematics::LinkFrames frames;           ///< world frames of the links, precomputed per joint
  mutable std::vector<kinematics::Frame> linkFrames;
  /// libccd's GJK: with no contact asked for it answers yes/no by GJK alone, where FCL's own solver
  /// (GST_INDEP) also runs EPA on every touching pair.
  mutable fcl::CollisionRequestd request{1, false, 1, false, true, fcl::GST_LIBCCD};
  mutable fcl::CollisionResultd result;
  mutable CollisionStats stats;
  mutable std::size_t lastEnvHit = 0;
  mutable std::size_t lastSelfHit = 0;

  /// Rebuilds envPairs/selfPairs from the bodies and the ACM.
  void rebuildPairs();
  /// Moves every robot body to configuration q (no limit test).
  void update(const JointVector& q) const;
  /// Narrow phase of one pair after the bounding-volume early out.
  bool collideEnv(std::size_t pairIndex) const;
  bool collideSelf(std::size_t pairIndex) const;
  bool collideBodies(const detail::Body& a, const detail::Body& b) const;
  [[nodiscard]] CollisionPair pairName(int robotBody, int other, bool self) const;
};

}  // namespace weldcell::collision
