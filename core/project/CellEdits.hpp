#pragma once
/// @file
/// @brief The edits the GUI makes to a cell, as Qt-free functions Cell -> Cell: goals added,
/// renamed, reordered, moved and deleted; meshes imported as a fixture or as the workpiece.
/// Each checks its arguments and names the problem; the GUI wraps each in one undo step.

#include <filesystem>
#include <string>

#include "common/Result.hpp"
#include "project/Cell.hpp"

namespace weldcell::project {

/// @brief `base` when no goal has that name, else "base 2", "base 3", ...
[[nodiscard]] std::string uniqueGoalName(const Cell& cell, const std::string& base);

/// @brief Inserts `goal` at `index` (-1 or past the end: appended). Its name must be non-empty
/// and unused.
[[nodiscard]] Result<Cell> addGoal(const Cell& cell, Goal goal, int index = -1);
/// @brief Renames goal `index`; the new name must be non-empty and unused by another goal.
[[nodiscard]] Result<Cell> renameGoal(const Cell& cell, int index, const std::string& name);
/// @brief Moves goal `from` to position `to` (the others keep their order).
[[nodiscard]] Result<Cell> moveGoal(const Cell& cell, int from, int to);
/// @brief Deletes goal `index`.
[[nodiscard]] Result<Cell> removeGoal(const Cell& cell, int index);
/// @brief Sets the TCP pose of goal `index` (a goal moved by hand keeps its source section).
[[nodiscard]] Result<Cell> setGoalPose(const Cell& cell, int index, const geometry::Pose& T_world_tcp);
/// @brief Sets the preferred IK configuration of goal `index` (the solution chosen in the GUI).
[[nodiscard]] Result<Cell> setGoalPreferredConfiguration(const Cell& cell, int index, const Eigen::VectorXd& q);

/// @brief Adds a mesh fixture named after the file (made unique) at `T_world_fixture`.
[[nodiscard]] Result<Cell> addMeshFixture(const Cell& cell, const std::filesystem::path& mesh, const geometry::Pose& T_world_fixture);
/// @brief Makes `mesh` the workpiece (no longer parametric): goals computed from its weld
/// sections lose their source (they stay where they are), the part pose is kept.
[[nodiscard]] Result<Cell> setWorkpieceMesh(const Cell& cell, const std::filesystem::path& mesh);

}  // namespace weldcell::project
