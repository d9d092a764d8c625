#pragma once
/// @file
/// @brief The door every input file passes: it exists, is a regular file, is not empty and is
/// not larger than the limit of its kind. Errors name the file and the kind ("mesh", "URDF").

#include <filesystem>
#include <string>
#include <string_view>

#include "common/Result.hpp"

namespace weldcell {

/// @brief Coordinates beyond this magnitude [m] are refused as absurd (a unit or corruption error).
inline constexpr double kAbsurdMagnitude = 1e6;

/// @brief Checks `path` before any reader sees it; returns its size in bytes.
///
/// Errors: "<file>: no such file (<kind> file not found)", "<file>: is a directory, not a <kind> file",
/// "<file>: empty file (0 bytes), not a <kind>", "<file>: <n> bytes, more than the limit of
/// <m> bytes for a <kind>".
Result<std::uintmax_t> checkInputFile(const std::filesystem::path& path, std::string_view kind,
                                      std::uintmax_t maxBytes);

/// @brief checkInputFile, then the whole content.
Result<std::string> readInputFile(const std::filesystem::path& path, std::string_view kind,
                                  std::uintmax_t maxBytes);

/// @brief At most `maxBytes` from the start of the file (for magic numbers and headers).
Result<std::string> readFileHead(const std::filesystem::path& path, std::size_t maxBytes);

/// @brief The file from byte `from` to its end (a body after a checked header; check the file's
/// size with checkInputFile first).
Result<std::string> readFileFrom(const std::filesystem::path& path, std::uint64_t from);

/// @brief True when `v` is finite and |v| <= limit.
[[nodiscard]] inline bool saneNumber(double v, double limit = kAbsurdMagnitude) {
  return v == v && v <= limit && v >= -limit;
}

}  // namespace weldcell
