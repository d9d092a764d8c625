#include "widgets/goals/CollisionCache.hpp"

#include <sstream>

#include "project/CellCollision.hpp"

namespace weldcell::widgets {
namespace {

void put(std::ostringstream& o, const geometry::Pose& T) {
  for (double v : geometry::toRowMajor(T)) o << v << ',';
}

}  // namespace

std::string CollisionCache::environmentKey(const project::CellModel& m) {
  std::ostringstream o;
  o.precision(17);
  const auto& c = m.cell;
  o << c.robot.urdf << '|' << c.robot.baseLink << '|' << c.robot.tipLink << '|';
  put(o, c.robot.T_world_base);
  if (c.robot.pedestal) o << "pedestal" << c.robot.pedestal->transpose() << '|';
  o << c.tool.file << '|' << c.tool.mesh << '|';
  put(o, m.tool.T_flange_tcp);
  o << c.workbench.size.transpose() << '|';
  put(o, c.workbench.T_world_bench);
  put(o, c.workpiece.T_world_part);
  o << m.workpiece.vertexCount() << '/' << m.workpiece.triangleCount() << '|';
  if (!m.workpiece.vertices.empty()) o << m.workpiece.vertices.front().transpose() << m.workpiece.vertices.back().transpose();
  for (std::size_t i = 0; i < c.fixtures.size(); ++i) {
    const auto& f = c.fixtures[i];
    o << '|' << f.name << static_cast<int>(f.shape) << f.boxSize.transpose() << f.mesh;
    put(o, f.T_world_fixture);
  }
  return o.str();
}

std::shared_ptr<const collision::CollisionWorld> CollisionCache::worldFor(const project::CellModel& model, std::string* error) {
  const std::string key = environmentKey(model);
  if (world_ && key == key_) return world_;
  world_.reset();
  auto w = project::makeCollisionWorld(model);
  if (!w) {
    if (error) *error = w.error().message;
    return nullptr;
  }
  world_ = std::make_shared<collision::CollisionWorld>(std::move(*w));
  key_ = key;
  return world_;
}

std::vector<collision::CollisionPair> CollisionCache::contacts(const project::CellModel& model, const kinematics::JointVector& q) {
  const auto world = worldFor(model);
  if (!world || q.size() != model.robot.dof()) return {};
  return world->allCollisions(q);
}

void CollisionCache::clear() {
  world_.reset();
  key_.clear();
}

}  // namespace weldcell::widgets
