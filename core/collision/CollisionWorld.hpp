#pragma once
/// @file
/// @brief CollisionWorld: robot links, the torch and the cell's objects for validity and
/// clearance queries (FCL inside; the planner's inner loop).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "collision/AllowedCollisionMatrix.hpp"
#include "common/Result.hpp"
#include "geometry/TriangleMesh.hpp"
#include "kinematics/RobotModel.hpp"

namespace weldcell::collision {

using geometry::Pose;
using kinematics::JointVector;
using kinematics::Shape;

/// @brief A fixed object of the cell: workbench, workpiece, fixture, floor.
struct EnvironmentObject {
  EnvironmentObject() = default;
  EnvironmentObject(std::string name_, Shape shape_, const Pose& T = Pose::Identity(), std::vector<Shape> more = {})
      : name(std::move(name_)), shape(std::move(shape_)), T_world_object(T), moreShapes(std::move(more)) {}
  std::string name;
  Shape shape;                      ///< Box, Cylinder, Sphere, Capsule or Mesh (`mesh` set)
  Pose T_world_object = Pose::Identity();
  /// Further shapes of the same object (a compound, e.g. a tubular joint's chord and braces as
  /// cylinders), each placed by its T_link_shape in the object frame. Contacts name the object.
  std::vector<Shape> moreShapes;
};

/// @brief The two bodies of a contact or of the closest pair, by name.
struct CollisionPair {
  std::string first;   ///< robot link name or "tool"
  std::string second;  ///< link name, "tool", or an environment object name
  bool selfCollision = false;
};

/// @brief Closest pair and its distance [m]; distance <= 0 means in contact.
struct DistanceReport {
  double distance = 0.0;
  CollisionPair pair;
  Eigen::Vector3d pointFirst = Eigen::Vector3d::Zero();   ///< world frame [m]
  Eigen::Vector3d pointSecond = Eigen::Vector3d::Zero();  ///< world frame [m]
};

/// @brief Counters of the work done, for benchmarks and tuning.
struct CollisionStats {
  std::uint64_t stateChecks = 0;    ///< isValid / firstCollision calls
  std::uint64_t pairsCulled = 0;    ///< pairs rejected by the bounding-volume early out
  std::uint64_t narrowPhase = 0;    ///< FCL narrow-phase calls
};

/// @brief Robot (+ torch) against the environment and itself.
///
/// Bodies are the collision shapes of each link (the link's name), the tool shapes
/// ("tool", attached to the tip link) and environment objects. Pairs in the
/// allowed-collision matrix are skipped. Geometry objects are built once and shared;
/// a query only moves them. Each robot body has a bounding sphere and each environment
/// object a world AABB, so far-apart pairs never reach FCL (the broadphase: with a
/// handful of bodies a sphere/AABB sweep beats a dynamic tree's update cost).
/// Capsule `length` is the cylindrical part between the hemisphere centres.
///
/// Thread-safety: queries are const but move cached objects, so one instance serves one
/// thread. Copies are independent (geometry is shared read-only): give each thread a copy.
class CollisionWorld {
 public:
  /// @brief World with the robot's base at T_world_base. Fails when a shape is unusable
  /// (a Mesh without vertices, non-positive sizes), naming the link.
  static Result<CollisionWorld> create(std::shared_ptr<const kinematics::RobotModel> robot,
                                       const Pose& T_world_base = Pose::Identity());

  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld& other);
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  ~CollisionWorld();

  /// @brief Torch shapes in the tip-link (flange) frame, body name "tool". Replaces any tool.
  Status setTool(const std::vector<Shape>& shapes_in_flange);
  /// @brief Adds or replaces (same name) an environment object.
  Status addObject(const EnvironmentObject& object);
  bool removeObject(const std::string& name);
  Status setObjectPose(const std::string& name, const Pose& T_world_object);
  [[nodiscard]] std::vector<std::string> objectNames() const;

  void setAllowedCollisions(AllowedCollisionMatrix acm);
  [[nodiscard]] const AllowedCollisionMatrix& allowedCollisions() const;

  /// @brief Adjacent robot bodies (a link and its nearest ancestor with geometry, the tool
  /// and its link) plus, from `samples` seeded random configurations, robot pairs that never
  /// or always touch. Environment objects are not involved. Deterministic for a seed.
  [[nodiscard]] AllowedCollisionMatrix computeAllowedCollisions(int samples = 10000, std::uint64_t seed = 1) const;
  /// @brief A stored robot matrix (link pairs only, computed without a tool) completed with the
  /// tool's pairs: the tool and its link adjacent, other tool pairs sampled as above. Link pairs
  /// the stored matrix does not allow stay checked; provenance fields are the stored ones.
  [[nodiscard]] AllowedCollisionMatrix completeAllowedCollisions(const AllowedCollisionMatrix& robotPairs, int samples = 10000,
                                                                 std::uint64_t seed = 1) const;

  /// @brief Within the joint limits and free of any non-allowed contact.
  [[nodiscard]] bool isValid(const JointVector& q) const;
  /// @brief The first contact found (robot–environment, then self), or nothing when free.
  /// Limits are not tested here.
  [[nodiscard]] std::optional<CollisionPair> firstCollision(const JointVector& q) const;
  /// @brief Every contact (for colouring), in a fixed order.
  [[nodiscard]] std::vector<CollisionPair> allCollisions(const JointVector& q) const;
  /// @brief Closest non-allowed pair over robot–environment and self pairs.
  [[nodiscard]] DistanceReport distance(const JointVector& q) const;
  /// @brief Smallest distance [m] over non-allowed pairs (0 when in contact).
  [[nodiscard]] double clearance(const JointVector& q) const { return distance(q).distance; }

  [[nodiscard]] const kinematics::RobotModel& robot() const;
  [[nodiscard]] std::shared_ptr<const kinematics::RobotModel> robotPtr() const;
  [[nodiscard]] const Pose& T_world_base() const;
  [[nodiscard]] std::vector<std::string> robotBodyNames() const;
  [[nodiscard]] CollisionStats stats() const;
  void resetStats() const;

  struct Impl;

 private:
  explicit CollisionWorld(std::unique_ptr<Impl> impl);
  [[nodiscard]] AllowedCollisionMatrix sampleAllowedCollisions(AllowedCollisionMatrix acm, int samples, std::uint64_t seed,
                                                               bool toolPairsOnly) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace weldcell::collision
