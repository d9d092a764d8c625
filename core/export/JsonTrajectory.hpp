#pragma once
/// @file
/// @brief The JSON trajectory file: {"format": "weldcell-trajectory", "version": 1, robot,
/// joint_names, frame "robot_base", tool, costs, check, override, waypoints, points:
/// [{t, q, qd (rad, rad/s), tcp [x,y,z,qw,qx,qy,qz] (m)}]}. Writer and reader.

#include <filesystem>
#include <string>

#include "common/Result.hpp"
#include "export/TrajectoryDocument.hpp"

namespace weldcell::exporting {

inline constexpr const char* kTrajectoryFormat = "weldcell-trajectory";
inline constexpr int kTrajectoryVersion = 1;
inline constexpr std::size_t kMaxTrajectoryJoints = 64;
inline constexpr std::size_t kMaxTrajectoryPoints = 10'000'000;

/// @brief The JSON text; refuses a trajectory that failed the dense check unless `force`
/// (then "override" records it). Values rounded to 1e-9 (rad, m, s).
[[nodiscard]] Result<std::string> writeJsonTrajectory(TrajectoryDocument doc, bool force = false);

/// @brief Parses the text; errors name `source` (the file) and the field. Numbers must be
/// finite and within 1e6 (1e7 s for times). The check verdict read is marked `fromFile`:
/// writers do not trust it (re-check with exporting::recheck, or override).
[[nodiscard]] Result<TrajectoryDocument> readJsonTrajectory(const std::string& text, const std::string& source);
[[nodiscard]] Result<TrajectoryDocument> loadJsonTrajectory(const std::filesystem::path& path);

}  // namespace weldcell::exporting
