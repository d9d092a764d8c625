#pragma once
/// @file
/// @brief A strict reader of PLY headers (meshes and clouds): checked before the mesh reader or PCL see
/// the file, so that absurd counts and truncated binary bodies get a clear error.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/Result.hpp"

namespace weldcell {

/// @brief One property of an element: a scalar of `type`, or (countType set) a list of `type`.
struct PlyProperty {
  std::string name;
  std::string type;       ///< PLY type name of the value (of the list items for a list)
  std::string countType;  ///< PLY type name of a list's count; empty for a scalar
  [[nodiscard]] bool isList() const { return !countType.empty(); }
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t fixedBytes = 0;  ///< bytes of the scalar properties of one item (binary)
  std::uint64_t listCountBytes = 0;  ///< bytes of the count fields of list properties of one item
  std::vector<PlyProperty> properties;  ///< in order
  /// Line of a comment or obj_info that some property of this element follows (0: none):
  /// assimp 5.2 ends an element's properties at such a line and drops the rest.
  int commentAmidPropertiesLine = 0;
  [[nodiscard]] bool hasProperty(std::string_view property) const;
};

struct PlyHeader {
  enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian } format = Format::Ascii;
  std::vector<PlyElement> elements;
  std::size_t headerBytes = 0;  ///< offset of the first body byte
  /// @brief Count of the element `name`, 0 when absent.
  [[nodiscard]] std::uint64_t count(std::string_view name) const;
  /// @brief The element `name`, or nullptr when absent.
  [[nodiscard]] const PlyElement* element(std::string_view name) const;
};

/// @brief Parses the header at the start of `head` (the first bytes of the file) and checks it
/// against the file size: every element count <= maxCount, and for binary files a body at least
/// as long as its fixed-size part, and no element with items but no property (nothing would
/// say what an item holds; assimp 5.2 leaks on such a face element). Errors start with `file`.
Result<PlyHeader> parsePlyHeader(std::string_view head, std::uint64_t fileBytes, std::uint64_t maxCount,
                                 const std::string& file);

/// @brief Size in bytes of a PLY type name (char, uchar, int8 ... float64), 0 when unknown.
[[nodiscard]] int plyTypeBytes(std::string_view type);

}  // namespace weldcell
