#pragma once
/// @file
/// @brief What every file of geometry that calls OpenCASCADE shares (no OCCT header here).

#include <mutex>
#include <string>

namespace weldcell::geometry::detail {

/// @brief Once per process: OCCT's default messenger loses its stdout printer and gains one that
/// forwards warnings and failures to the diagnostics sink (source "occt"). Call before any OCCT use.
void silenceOcct();

/// @brief Held around every use of OCCT's data exchange (STEP/IGES readers and writers): their
/// settings, such as the session length unit, are process-wide statics.
std::mutex& occtDataExchangeMutex();

/// @brief The first failure OCCT reported since the last call (empty if none), then forgets it.
std::string takeOcctFailure();

}  // namespace weldcell::geometry::detail
