#pragma once
/// @file
/// @brief The core's verdict on a section's weld ("welded whole", ...) in the user's language
/// where it is one of the usual ones; the others, naming seam positions and causes, stay as the
/// core writes them (as in the log).

#include <QString>
#include <string>

namespace weldcell::widgets {

[[nodiscard]] QString weldSolutionText(const std::string& message);

}  // namespace weldcell::widgets
