#pragma once
/// @file
/// @brief The edits the GUI makes to a cell, as Qt-free functions Cell -> Cell: goals added,
/// renamed, reordered, moved and deleted; meshes imported as a fixture or as the workpiece; the
/// weld program's procedures, rotation curves, section order and skipped sections.
/// Each checks its arguments and names the problem; the GUI wraps each in one undo step.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "project/Cell.hpp"
#include "weld/RotationCurve.hpp"
#include "weld/WeldProcedure.hpp"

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

/// @brief Stores the tubes found in the mesh workpiece (geometry::findJointSeams, the GUI's
/// import), or forgets them (nullopt): its weld sections follow. Goals lose their source
/// section. Errors: a parametric workpiece; tubes that make no joint (named).
[[nodiscard]] Result<Cell> setWorkpieceFoundJoint(const Cell& cell, const std::optional<geometry::FoundJoint>& joint);

/// @brief The ids of the workpiece's weld sections ("b0_crown_heel", ...), brace by brace, as
/// CellModel::sections makes them (sectionId()). Error for a mesh workpiece (no sections) or
/// joint parameters that give none.
[[nodiscard]] Result<std::vector<std::string>> weldSectionIds(const Cell& cell);

// The weld program's edits below take section ids (weldSectionIds); an id naming no section is
// refused with the list of ids, as is a mesh workpiece.

/// @brief Sets the weld procedure of every section without an override (weld::validate; the
/// error names workpiece.weld_procedure and the member). Overrides keep their own values.
[[nodiscard]] Result<Cell> setWorkpieceProcedure(const Cell& cell, const weld::WeldProcedure& procedure);
/// @brief Sets section `id`'s procedure override (validated, the error naming
/// workpiece.section_procedures.<id>); nullopt removes it: the section follows the workpiece's.
[[nodiscard]] Result<Cell> setSectionProcedure(const Cell& cell, const std::string& id,
                                               const std::optional<weld::WeldProcedure>& procedure);
/// @brief Sets the operator's rotation curve of section `id` (weld::validate, the error naming
/// workpiece.rotation_curves.<id>); nullopt removes it: the rotation is optimised again.
[[nodiscard]] Result<Cell> setRotationCurve(const Cell& cell, const std::string& id,
                                            const std::optional<weld::RotationCurve>& curve);
/// @brief Sets the weld program's section order: known ids, none twice; sections it leaves out
/// follow in their own order (programSections). Empty: the sections' own order.
[[nodiscard]] Result<Cell> setProgramOrder(const Cell& cell, const std::vector<std::string>& ids);
/// @brief Leaves section `id` out of the weld program (true) or puts it back (false).
[[nodiscard]] Result<Cell> setSectionSkipped(const Cell& cell, const std::string& id, bool skipped);

}  // namespace weldcell::project
