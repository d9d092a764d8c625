#pragma once
/// @file
/// @brief The demo cell without meshes and its collision world, for the project tests that plan
/// or solve goals on it.

#include <gtest/gtest.h>

#include "TestData.hpp"
#include "project/CellCollision.hpp"
#include "project/CellModel.hpp"

namespace weldcell::test {

struct DemoWithWorld {
  project::CellModel model;
  collision::CollisionWorld world;
};

inline DemoWithWorld demoWithWorld() {
  project::CellModelOptions o;
  o.loadMeshes = false;
  auto m = project::loadCellModel(demoCellFile(), o);
  EXPECT_TRUE(m.ok()) << m.error().message;
  auto w = project::makeCollisionWorld(*m);
  EXPECT_TRUE(w.ok()) << w.error().message;
  return {std::move(*m), std::move(*w)};
}

}  // namespace weldcell::test
