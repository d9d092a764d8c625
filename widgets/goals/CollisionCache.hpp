#pragma once
/// @file
/// @brief The collision world of the open cell, rebuilt only when the environment changed
/// (robot base, tool, workbench, workpiece, fixtures): moving a goal or jogging reuses it.

#include <memory>
#include <string>
#include <vector>

#include "collision/CollisionWorld.hpp"
#include "project/CellModel.hpp"

namespace weldcell::widgets {

class CollisionCache {
 public:
  /// @brief The world for `model`; null (with `error` set) when it cannot be built.
  std::shared_ptr<const collision::CollisionWorld> worldFor(const project::CellModel& model, std::string* error = nullptr);
  /// @brief Every contact at q, or empty; the error text when the world cannot be built.
  std::vector<collision::CollisionPair> contacts(const project::CellModel& model, const kinematics::JointVector& q);
  void clear();

 private:
  [[nodiscard]] static std::string environmentKey(const project::CellModel& model);
  std::string key_;
  std::shared_ptr<collision::CollisionWorld> world_;
};

}  // namespace weldcell::widgets
