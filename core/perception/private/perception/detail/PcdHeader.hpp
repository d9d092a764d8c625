#pragma once
/// @file
/// @brief Internal: a strict reader of PCD headers, checked before PCL sees the file (PCL 1.13
/// crashes on empty files and trusts the header's sizes).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/Result.hpp"

namespace weldcell::perception::detail {

/// @brief One field of a PCD point: name, SIZE, TYPE (I, U or F), COUNT, byte offset in a point.
struct PcdField {
  std::string name;
  std::uint64_t size = 4;
  char type = 'F';
  std::uint64_t count = 1;
  std::uint64_t offset = 0;
};

struct PcdHeader {
  enum class Data { Ascii, Binary, BinaryCompressed } data = Data::Ascii;
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  std::uint64_t pointBytes = 0;  ///< bytes of one point (sum of SIZE * COUNT)
  std::size_t headerBytes = 0;   ///< offset of the first data byte
  bool hasXyz = false;
};

/// @brief Parses and checks the header at the start of `head` against the file size: fields
/// consistent, POINTS = WIDTH * HEIGHT <= maxPoints, binary data long enough, compressed sizes
/// that fit. Errors start with `file`.
Result<PcdHeader> parsePcdHeader(std::string_view head, std::uint64_t fileBytes, std::uint64_t maxPoints,
                                 const std::string& file);

}  // namespace weldcell::perception::detail
