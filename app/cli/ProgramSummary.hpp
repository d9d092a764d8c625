#pragma once
/// @file
/// @brief The weld program's summary as the `program` and `demo` commands print it.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "project/WeldProgramPlanner.hpp"

namespace weldcell::cli {

/// @brief Sections (length, pieces, weld time, `"operator_curve": true` where the operator's
/// rotation curve was followed, unwelded spans), transitions, durations, speed issues and the
/// dense check as JSON.
[[nodiscard]] nlohmann::ordered_json programSummaryJson(const project::WeldProgramPlan& plan);
/// @brief The same as text lines, each starting with `indent`.
void printProgramSummary(std::ostream& out, const project::WeldProgramPlan& plan, const std::string& indent);

}  // namespace weldcell::cli
