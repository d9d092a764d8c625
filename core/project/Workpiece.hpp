#pragma once
/// @file
/// @brief Workpiece: the part to weld, from a mesh file or from tubular-joint parameters.

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Pose.hpp"
#include "geometry/TubularJoint.hpp"
#include "geometry/WeldSection.hpp"
#include "weld/RotationCurve.hpp"
#include "weld/WeldProcedure.hpp"

namespace weldcell::project {

/// @brief The workpiece at its pose. Exactly one source: a mesh file (`mesh`, vertices in the
/// part frame [m]) or the parameters of a T, Y or K joint (`joint`, generated in the part frame).
/// A mesh workpiece has seams when the tubes found in it are stored (`foundJoint`).
struct Workpiece {
  std::string name = "workpiece";
  std::filesystem::path mesh;                              ///< mesh source; empty when `joint` is set
  std::optional<geometry::TubularJointParameters> joint;   ///< parametric source
  /// The tubes found in the mesh (geometry::findJointSeams, or a STEP reader), in the part frame;
  /// stored so that a reload does not refit. Only with `mesh`; the collision object stays the mesh.
  std::optional<geometry::FoundJoint> foundJoint;
  /// How the seams of a parametric joint are cut into weld sections, and the torch's approach
  /// (stand-off, work and travel angles) at each section start: the goals computed from it.
  geometry::WeldSectionSettings sections;
  /// The weld procedure of every section (travel speed, stand-off, angles, weave, approach and
  /// retract, passes) unless overridden below.
  weld::WeldProcedure procedure;
  /// Per-section overrides, keyed by the section's id ("b0_crown_heel", see sectionId()).
  std::map<std::string, weld::WeldProcedure> sectionProcedures;
  /// The operator's rotation curves (weld/RotationCurve.hpp), keyed by section id, followed by
  /// every pass of that section instead of the optimiser's choice; absent: optimised.
  std::map<std::string, weld::RotationCurve> rotationCurves;
  /// The weld program's section order (ids); empty: the sections' own order. Sections it does
  /// not name follow in their own order (project::programSections).
  std::vector<std::string> programOrder;
  /// Sections left out of the weld program (ids).
  std::set<std::string> skippedSections;
  geometry::Pose T_world_part = geometry::Pose::Identity();

  [[nodiscard]] bool isParametric() const { return joint.has_value(); }
  /// @brief Parametric, or a mesh with its found tubes: it has seams and weld sections.
  [[nodiscard]] bool hasSeams() const { return joint.has_value() || foundJoint.has_value(); }
  /// @brief The procedure section `id` is welded by: its override, else `procedure`.
  [[nodiscard]] const weld::WeldProcedure& procedureFor(const std::string& id) const {
    const auto it = sectionProcedures.find(id);
    return it == sectionProcedures.end() ? procedure : it->second;
  }
};

/// @brief A weld section's id: "b<brace>_<name>" with spaces as '_' ("b0_crown_heel", "b1_saddle_+y"),
/// the name of the goal made from it.
[[nodiscard]] std::string sectionId(const geometry::WeldSection& section);

/// @brief The joint the workpiece's seams are on: its parameters', or its found tubes'.
/// Errors: a mesh workpiece without found tubes; invalid parameters or tubes.
[[nodiscard]] Result<geometry::JointGeometry> workpieceJoint(const Workpiece& workpiece);

/// @brief The workpiece's weld sections (geometry::makeWeldSections of its joint and `sections`).
[[nodiscard]] Result<std::vector<geometry::WeldSection>> workpieceSections(const Workpiece& workpiece);

}  // namespace weldcell::project
