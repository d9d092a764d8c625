#pragma once
/// @file
/// @brief The entity references of a STEP file checked before OpenCASCADE parses it.
///
/// OCCT 7.6 crashes on, or leaks, files whose references are broken (found by fuzz_step): a
/// reference to an entity that is not there or of the wrong type is left null and dereferenced
/// by the translator; entities referencing each other in a cycle are never freed (its entities are
/// reference counted). Real files have none of these: every entity defined once, every reference
/// to a defined entity, the reference graph without a cycle.

#include <string>
#include <string_view>

namespace weldcell::geometry::detail {

/// @brief Empty when `text` is an exchange structure (ISO-10303-21; HEADER; header entities
/// ENDSEC; DATA sections of `#n = ...;` instances, each closed by ENDSEC; END-ISO-10303-21; and
/// nothing after it; strings, comments and parentheses balanced; every string ending where
/// OCCT 7.6's lexer ends it too, before a ',' or ')'; entity numbers up to 2147483647, OCCT's int)
/// whose every instance is defined once, references only defined instances and does not reach
/// itself through references; otherwise what is wrong ("entity #12 is defined twice", "entity #3
/// references #99, which is not defined", "entity #7 references itself (through #8): a reference
/// cycle", "entity #4: a string that does not end", ...). Fuzzing found OCCT leaking on garbage
/// between sections.
[[nodiscard]] std::string checkStepReferences(std::string_view text);

}  // namespace weldcell::geometry::detail
