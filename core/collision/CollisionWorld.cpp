#include "collision/CollisionWorld.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cmath>

#include "collision/detail/CollisionWorldImpl.hpp"

namespace weldcell::collision {

namespace detail {

Body::Body(const Body& o)
    : name(o.name), link(o.link), objectIndex(o.objectIndex), T_link_body(o.T_link_body), geometry(o.geometry),
      object(o.geometry ? std::make_unique<fcl::CollisionObjectd>(o.geometry, o.object->getTransform()) : nullptr),
      sphereCenterLocal(o.sphereCenterLocal), sphereRadius(o.sphereRadius), sphereCenterWorld(o.sphereCenterWorld),
      aabbWorld(o.aabbWorld), boxCenterLocal(o.boxCenterLocal), boxHalf(o.boxHalf) {}

Body& Body::operator=(const Body& o) {
  if (this != &o) {
    Body copy(o);
    *this = std::move(copy);
  }
  return *this;
}

Result<Body> makeBody(const Shape& s, const std::string& name, const std::string& owner) {
  Body b;
  b.name = name;
  b.T_link_body = s.T_link_shape;
  auto positive = [&](double v, const char* what) -> Status {
    if (!(v > 0.0) || !std::isfinite(v))
      return Error::invalid(owner + ": collision " + what + " must be positive, got " + std::to_string(v));
    return {};
  };
  using T = Shape::Type;
  switch (s.type) {
    case T::Box: {
      for (int i = 0; i < 3; ++i)
        if (auto st = positive(s.size[i], "box size"); !st) return st.error();
      b.geometry = std::make_shared<fcl::Boxd>(s.size);
      b.sphereRadius = 0.5 * s.size.norm();
      b.boxHalf = 0.5 * s.size;
      break;
    }
    case T::Sphere: {
      if (auto st = positive(s.radius, "sphere radius"); !st) return st.error();
      b.geometry = std::make_shared<fcl::Sphered>(s.radius);
      b.sphereRadius = s.radius;
      b.boxHalf = Eigen::Vector3d::Constant(s.radius);
      break;
    }
    case T::Cylinder: {
      if (auto st = positive(s.radius, "cylinder radius"); !st) return st.error();
      if (auto st = positive(s.length, "cylinder length"); !st) return st.error();
      b.geometry = std::make_shared<fcl::Cylinderd>(s.radius, s.length);
      b.sphereRadius = std::hypot(s.radius, 0.5 * s.length);
      b.boxHalf = {s.radius, s.radius, 0.5 * s.length};
      break;
    }
    case T::Capsule: {
      // length: the cylindrical part between the two hemisphere centres (FCL's convention)
      if (auto st = positive(s.radius, "capsule radius"); !st) return st.error();
      if (s.length < 0.0 || !std::isfinite(s.length))
        return Error::invalid(owner + ": collision capsule length must be >= 0");
      b.geometry = std::make_shared<fcl::Capsuled>(s.radius, s.length);
      b.sphereRadius = 0.5 * s.length + s.radius;
      b.boxHalf = {s.radius, s.radius, 0.5 * s.length + s.radius};
      break;
    }
    case T::Mesh: {
      if (!s.mesh || s.mesh->empty() || !s.mesh->isValid())
        return Error::invalid(owner + ": collision mesh '" + s.meshPath.string() + "' has no valid triangles");
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      model->beginModel(static_cast<int>(s.mesh->triangleCount()), static_cast<int>(s.mesh->vertexCount()));
      std::vector<Eigen::Vector3d> v = s.mesh->vertices;
      std::vector<fcl::Triangle> t;
      t.reserve(s.mesh->triangleCount());
      for (const auto& tri : s.mesh->triangles)
        t.emplace_back(static_cast<std::size_t>(tri[0]), static_cast<std::size_t>(tri[1]), static_cast<std::size_t>(tri[2]));
      model->addSubModel(v, t);
      model->endModel();
      const Eigen::AlignedBox3d box = s.mesh->bounds();
      b.sphereCenterLocal = box.center();
      b.boxCenterLocal = box.center();
      b.boxHalf = 0.5 * box.sizes();
      double r = 0.0;
      for (const auto& p : v) r = std::max(r, (p - b.sphereCenterLocal).norm());
      b.sphereRadius = r;
      b.geometry = model;
      break;
    }
  }
  b.geometry->computeLocalAABB();
  b.object = std::make_unique<fcl::CollisionObjectd>(b.geometry, fcl::Transform3d::Identity());
  return b;
}

}  // namespace detail

CollisionWorld::CollisionWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CollisionWorld::CollisionWorld(const CollisionWorld& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;
CollisionWorld::~CollisionWorld() = default;

Result<CollisionWorld> CollisionWorld::create(std::shared_ptr<const kinematics::RobotModel> robot,
                                             const Pose& T_world_base) {
  if (!robot) return Error::invalid("collision world: no robot");
  if (robot->links.empty() || robot->dof() == 0)
    return Error::invalid("collision world: robot '" + robot->name + "' has no links or no joints");
  auto impl = std::make_unique<Impl>();
  impl->T_world_base = T_world_base;
  impl->frames = kinematics::LinkFrames(*robot, T_world_base);
  for (std::size_t li = 0; li < robot->links.size(); ++li) {
    const auto& link = robot->links[li];
    for (std::size_t si = 0; si < link.collisions.size(); ++si) {
      auto body = detail::makeBody(link.collisions[si], link.name,
                                   "robot '" + robot->name + "' link '" + link.name + "' shape " + std::to_string(si));
      if (!body) return body.error();
      body->link = static_cast<int>(li);
      impl->robotBodies.push_back(std::move(*body));
    }
  }
  impl->robot = std::move(robot);
  impl->rebuildPairs();
  return CollisionWorld(std::move(impl));
}

Status CollisionWorld::setTool(const std::vector<Shape>& shapes) {
  std::vector<detail::Body> bodies;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    auto body = detail::makeBody(shapes[i], "tool", "tool shape " + std::to_string(i));
    if (!body) return body.error();
    body->link = impl_->robot->tipLink;
    bodies.push_back(std::move(*body));
  }
  auto& rb = impl_->robotBodies;
  rb.erase(std::remove_if(rb.begin(), rb.end(), [](const detail::Body& b) { return b.name == "tool"; }), rb.end());
  for (auto& b : bodies) rb.push_back(std::move(b));
  impl_->rebuildPairs();
  return {};
}

Status CollisionWorld::addObject(const EnvironmentObject& object) {
  if (object.name.empty()) return Error::invalid("collision world: an environment object needs a name");
  if (object.name == "tool" || impl_->robot->linkIndex(object.name) >= 0)
    return Error::invalid("collision world: object name '" + object.name + "' is taken by the robot");
  std::vector<detail::Body> bodies;
  for (std::size_t k = 0; k <= object.moreShapes.size(); ++k) {
    const Shape& s = k == 0 ? object.shape : object.moreShapes[k - 1];
    auto body = detail::makeBody(s, object.name, "object '" + object.name + "'" + (k ? " shape " + std::to_string(k) : ""));
    if (!body) return body.error();
    bodies.push_back(std::move(*body));
  }
  removeObject(object.name);
  impl_->objects.push_back(object);
  for (auto& b : bodies) {
    b.objectIndex = static_cast<int>(impl_->objects.size() - 1);
    impl_->env.push_back(std::move(b));
  }
  return setObjectPose(object.name, object.T_world_object);
}

bool CollisionWorld::removeObject(const std::string& name) {
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    if (impl_->objects[i].name == name) {
      const int gone = static_cast<int>(i);
      impl_->objects.erase(impl_->objects.begin() + static_cast<std::ptrdiff_t>(i));
      auto& env = impl_->env;
      env.erase(std::remove_if(env.begin(), env.end(), [gone](const detail::Body& b) { return b.objectIndex == gone; }),
                env.end());
      for (auto& b : env)
        if (b.objectIndex > gone) --b.objectIndex;
      impl_->rebuildPairs();
      return true;
    }
  }
  return false;
}

Status CollisionWorld::setObjectPose(const std::string& name, const Pose& T_world_object) {
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    if (impl_->objects[i].name != name) continue;
    impl_->objects[i].T_world_object = T_world_object;
    for (auto& b : impl_->env) {
      if (b.objectIndex != static_cast<int>(i)) continue;
      b.object->setTransform(T_world_object * b.T_link_body);
      b.object->computeAABB();
      const auto& aabb = b.object->getAABB();
      b.aabbWorld = Eigen::AlignedBox3d(aabb.min_, aabb.max_);
      b.sphereCenterWorld = b.object->getTransform() * b.sphereCenterLocal;
    }
    impl_->rebuildPairs();
    return {};
  }
  return Error::notFound("collision world: no object named '" + name + "'");
}

std::vector<std::string> CollisionWorld::objectNames() const {
  std::vector<std::string> n;
  for (const auto& o : impl_->objects) n.push_back(o.name);
  return n;
}

void CollisionWorld::setAllowedCollisions(AllowedCollisionMatrix acm) {
  impl_->acm = std::move(acm);
  impl_->rebuildPairs();
}
const AllowedCollisionMatrix& CollisionWorld::allowedCollisions() const { return impl_->acm; }
const kinematics::RobotModel& CollisionWorld::robot() const { return *impl_->robot; }
std::shared_ptr<const kinematics::RobotModel> CollisionWorld::robotPtr() const { return impl_->robot; }
const Pose& CollisionWorld::T_world_base() const { return impl_->T_world_base; }
CollisionStats CollisionWorld::stats() const { return impl_->stats; }
void CollisionWorld::resetStats() const { impl_->stats = {}; }

std::vector<std::string> CollisionWorld::robotBodyNames() const {
  std::vector<std::string> n;
  for (const auto& b : impl_->robotBodies)
    if (std::find(n.begin(), n.end(), b.name) == n.end()) n.push_back(b.name);
  return n;
}

void CollisionWorld::Impl::rebuildPairs() {
  envPairs.clear();
  selfPairs.clear();
  const auto nr = static_cast<int>(robotBodies.size());
  for (int i = 0; i < nr; ++i) {
    for (int e = 0; e < static_cast<int>(env.size()); ++e)
      if (!acm.isAllowed(robotBodies[static_cast<std::size_t>(i)].name, env[static_cast<std::size_t>(e)].name))
        envPairs.emplace_back(i, e);
    for (int j = i + 1; j < nr; ++j) {
      const auto& a = robotBodies[static_cast<std::size_t>(i)];
      const auto& b = robotBodies[static_cast<std::size_t>(j)];
      if (a.name == b.name || acm.isAllowed(a.name, b.name)) continue;
      selfPairs.emplace_back(i, j);
    }
  }
  lastEnvHit = 0;
  lastSelfHit = 0;
}

}  // namespace weldcell::collision
