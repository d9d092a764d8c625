#pragma once
/// @file
/// @brief Reading and writing point clouds: PCD (ASCII, binary, binary-compressed) and PLY.

#include <cstdint>
#include <filesystem>

#include "common/Result.hpp"
#include "perception/PointCloud.hpp"

namespace weldcell::perception {

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

struct CloudLoadLimits {
  std::uintmax_t maxFileBytes = 2048ull << 20;  ///< [bytes]
  std::uint64_t maxPoints = 100'000'000;
};

/// @brief Loads a .pcd or .ply cloud (organized or not); points with NaN coordinates are
/// dropped; normals (normal_x/y/z) and colours (rgb/rgba) are kept when present.
///
/// `frame` is what the points are taken to be in (files do not say). Errors name the file:
/// missing, empty, not a PCD/PLY, malformed or truncated header or data (checked before PCL
/// sees the file), over the limits, no valid point, an infinite or absurd (> 1e6) coordinate.
Result<PointCloud> loadCloud(const std::filesystem::path& path, const std::string& frame = "world",
                             const CloudLoadLimits& limits = {});

/// @brief Writes a cloud; format by extension (.pcd with `encoding`, .ply binary).
Status saveCloud(const std::filesystem::path& path, const PointCloud& cloud,
                 PcdEncoding encoding = PcdEncoding::Binary);

}  // namespace weldcell::perception
