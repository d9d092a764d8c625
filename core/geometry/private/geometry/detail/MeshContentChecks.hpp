#pragma once
/// @file
/// @brief Private to core/geometry: the checks of a mesh file's bytes before assimp 5.2 reads
/// it. Each refuses, with one error naming the file, a defect on which assimp loops, crashes
/// or leaks (most found by fuzz_mesh; see tests/data/fuzz/README.md).

#include <cstdint>
#include <filesystem>
#include <string>

#include "common/Result.hpp"
#include "geometry/MeshIO.hpp"

namespace weldcell::geometry::detail {

/// @brief The file's bytes for its format (`ext`: ".stl", ".obj", ".ply" or ".dae"; `bytes`: its size).
Status checkMeshContent(const std::filesystem::path& path, const std::string& ext, std::uint64_t bytes,
                        const MeshLoadOptions& options);

/// @brief OBJ text: numbers in v/vt/vn lines, no unknown element statements, every index in range.
Status checkObjContent(const std::filesystem::path& path, const std::string& text);

/// @brief COLLADA text: references resolve, data arrays and accessors agree, numbers where
/// assimp reads numbers, index lists as long as their counts and inputs say.
Status checkColladaContent(const std::filesystem::path& path, const std::string& text);

}  // namespace weldcell::geometry::detail
