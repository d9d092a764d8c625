#pragma once
/// @file
/// @brief Internal (not a public header): the Cell <-> JSON mapping of the current format
/// version, and the migration of older versions. See doc/PROJECT_FORMAT.md.

#include <filesystem>

#include "project/Cell.hpp"
#include "project/detail/JsonObjectReader.hpp"

namespace weldcell::project::detail {

inline constexpr int kCurrentVersion = 6;
inline constexpr const char* kFormatName = "weldcell-project";

/// @brief Reads a current-version document; relative paths resolve against `baseDir`.
/// Throws FieldError naming the field.
Cell cellFromJson(const Json& doc, const std::filesystem::path& baseDir);

/// @brief Writes the current version; paths relative to `baseDir` where possible; unknown
/// fields merged back.
Json cellToJson(const Cell& cell, const std::filesystem::path& baseDir);

/// @brief Rewrites a version-1 document into version 2 in place (documented in PROJECT_FORMAT.md).
/// Throws FieldError naming the version-1 field.
void migrateV1ToV2(Json& doc);

/// @brief Rewrites a version-2 document into version 3 in place: `workpiece.weld_sections.standoff`
/// becomes the weld procedure's stand-off when it is a valid one (documented in PROJECT_FORMAT.md).
/// Never throws: what is wrong in the document is left for cellFromJson to report.
void migrateV2ToV3(Json& doc);

/// @brief Rewrites a version-3 document into version 4 in place: version 4 adds the workpiece's
/// optional `rotation_curves`, `program_order` and `skipped_sections`, absent meaning what
/// version 3 did (the optimiser's rotation, every section in its own order), so only the
/// version number changes. Never throws.
void migrateV3ToV4(Json& doc);

/// @brief Rewrites a version-4 document into version 5 in place: version 5 adds a mesh
/// workpiece's optional `found_tubes` (the tubes found in it), absent meaning what version 4
/// did (no seams), so only the version number changes. Never throws.
void migrateV4ToV5(Json& doc);
/// Version 6 adds rectangular sections to found tubes: a version-5 file has round ones only.
void migrateV5ToV6(Json& doc);

/// @brief A weld procedure ("weld_procedure", or a section override): members absent take
/// `base`'s values; unknown members are kept in `r`'s overlay. Not validated (see below).
weld::WeldProcedure weldProcedureFromJson(JsonObjectReader& r, const weld::WeldProcedure& base);
/// @brief Every member of the procedure.
Json weldProcedureToJson(const weld::WeldProcedure& p);
/// @brief Only the members of `p` whose written value differs from `base`'s (a section override).
Json weldProcedureOverrideToJson(const weld::WeldProcedure& p, const weld::WeldProcedure& base);
/// @brief weld::validate; a failure is a FieldError at `context` + the member's name.
void requireValidProcedure(const weld::WeldProcedure& p, const std::string& context);

/// @brief Tubular joint parameters <-> JSON (the "tubular_joint" member).
geometry::TubularJointParameters tubularJointFromJson(JsonObjectReader& r);
Json tubularJointToJson(const geometry::TubularJointParameters& p);

/// @brief The tubes found in a mesh workpiece <-> JSON (the "found_tubes" member). Reading
/// checks every field (FieldError naming it) and that the tubes make a joint.
geometry::FoundJoint foundJointFromJson(JsonObjectReader& r);
Json foundJointToJson(const geometry::FoundJoint& joint);

/// @brief "a/b.stl" relative to `baseDir` when `p` is absolute and below a common root; "" for empty.
std::string relativePathString(const std::filesystem::path& p, const std::filesystem::path& baseDir);

/// @brief {"xyz": [m], "rpy_deg": [deg]}, tidied to 1e-9.
Json poseToJson(const geometry::Pose& T);

}  // namespace weldcell::project::detail
