#pragma once
/// @file
/// @brief Parsers shared by subcommands: comma lists of numbers in the CLI's units (m, deg) and of names.

#include <string>
#include <vector>

#include "common/Result.hpp"

namespace weldcell::cli {

/// @brief "1,2.5,-3" -> {1, 2.5, -3}. `what` names the flag in the error ("--joints").
Result<std::vector<double>> parseNumberList(const std::string& text, const std::string& what,
                                            std::size_t expectedCount = 0);

/// @brief "a,b,,c" -> {"a", "b", "c"}: the names of a comma list, empty items dropped.
std::vector<std::string> splitList(const std::string& text);

}  // namespace weldcell::cli
