#pragma once
/// @file
/// @brief The planning results as the GUI shows them, in the user's language: the core keeps
/// its English messages (log, CLI, exports); the widgets map the status values — the leg's
/// PlanStatus, the dense check's verdict, the sequence's outcome — to translated words.

#include <QString>

#include "planning/PlanningTypes.hpp"
#include "widgets/planning/PlannedPath.hpp"

namespace weldcell::widgets {

/// @brief "success", "no solution", "check failed", ... translated (context "PlanStatusText").
[[nodiscard]] QString planStatusText(planning::PlanStatus status);
/// @brief The kind of a dense-check issue: "collision", "velocity limit", ... translated.
[[nodiscard]] QString checkIssueText(planning::CheckIssue::Kind kind);
/// @brief The dense check's verdict: "passed (15741 states checked)", the first issue ("collision at
/// t = 1.23 s: " and the core's detail), or why nothing was checked — PlannedPath::verdict() translated.
[[nodiscard]] QString checkVerdictText(const PlannedPath& path);
/// @brief The outcome of a plan: "all 9 transitions planned and checked", "transition planned and
/// checked", or else the verdict (checkVerdictText).
[[nodiscard]] QString planOutcomeText(const PlannedPath& path);

}  // namespace weldcell::widgets
