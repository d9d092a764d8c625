#pragma once
/// @file
/// @brief A walk through a PLY body (ASCII or binary) item by item as its header describes it,
/// checking the faces of a mesh before assimp sees them.

#include <cstdint>
#include <string>
#include <string_view>

#include "common/PlyHeader.hpp"
#include "common/Result.hpp"

namespace weldcell {

/// @brief Checks the faces of a PLY mesh body: every `vertex_indices` / `vertex_index` list of
/// the `face` element holds at least 3 indices, each a whole number in [0, vertex count), and the
/// body holds every announced item (ASCII: whole numbers of tokens, binary: every list).
/// `body` is the file from `bodyOffset` on; errors start with `file` and give the face.
/// Every list of every element (up to the faces) has a whole, non-negative count.
/// assimp 5.2 aborts (an ai_assert in its triangulation) on a face with no index, and
/// allocates without bound on a negative list count (fuzz_mesh).
Status checkPlyMeshFaces(const PlyHeader& header, std::string_view body, std::uint64_t bodyOffset, const std::string& file);

}  // namespace weldcell
