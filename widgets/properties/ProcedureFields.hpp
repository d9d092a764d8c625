#pragma once
/// @file
/// @brief The weld procedure in the properties form: travel speed, stand-off, work-angle rule
/// and offset, travel angle, weave, approach and retract, and the passes (add, remove, their
/// offsets) — of the workpiece, or of one weld section, whose first edit makes it an override
/// of the workpiece's procedure (marked as such, with a button back to the workpiece's).

#include <QString>
#include <string>

namespace weldcell::widgets {

class CellDocument;
class FieldForm;

/// @brief Adds the procedure's rows to `form`; `section` empty: the workpiece's procedure.
void addProcedureFields(FieldForm* form, CellDocument* doc, const std::string& section);

/// @brief What identifies the layout of those rows (pass count, override): the panel
/// rebuilds the form when it changes.
[[nodiscard]] QString procedureStructureKey(const CellDocument& doc, const std::string& section);

}  // namespace weldcell::widgets
