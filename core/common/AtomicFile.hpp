#pragma once
/// @file
/// @brief Atomic file writes: temporary file, fsync, rename. A failed save leaves the old file.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string_view>

#include "common/Result.hpp"

namespace weldcell {

/// @brief Writes `content` to `path` atomically.
///
/// The bytes go to a temporary file next to `path`, are flushed with fsync, and the
/// temporary is renamed over `path` (and the directory fsynced). If anything fails the
/// temporary is removed and `path` is untouched. With `keepBackup`, the previous file is
/// kept as `path` + ".bak".
Status writeFileAtomically(const std::filesystem::path& path, std::string_view content,
                           bool keepBackup = false);

/// @brief For writers that open the file themselves (PCL's): a fresh temporary path next to
/// `path` to write to, then commitTemporaryFile to put it in place as writeFileAtomically does.
[[nodiscard]] std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

/// @brief fsyncs the written temporary `tmp`, renames it over `path` and fsyncs the folder;
/// on failure removes `tmp` and leaves `path` untouched. The error names `path`.
Status commitTemporaryFile(const std::filesystem::path& tmp, const std::filesystem::path& path);

/// @brief Test seam: called before each chunk (at most 64 KiB) is written to the temporary
/// file, with the bytes written so far; returning false fails that write as a full disk would
/// (ENOSPC). Pass an empty function to remove. Process-wide: for tests only.
void setAtomicWriteHookForTesting(std::function<bool(std::size_t written)> hook);

/// @brief Reads a whole file; the error names the file.
Result<std::string> readFile(const std::filesystem::path& path, std::size_t maxBytes = 512u << 20);

}  // namespace weldcell
