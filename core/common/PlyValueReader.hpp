#pragma once
/// @file
/// @brief The values of a PLY body in order, as its header types them: the tokens of an ASCII
/// body, the typed values of a binary one (either byte order). Bounded: it never reads past the
/// body, and says where it is (for errors that give the byte offset).

#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

#include "common/DecimalNumber.hpp"
#include "common/PlyHeader.hpp"

namespace weldcell {

/// @brief A PLY value type (char ... float64), decoded once per property.
struct PlyValueType {
  enum class Kind { Signed, Unsigned, Float } kind = Kind::Unsigned;
  std::size_t bytes = 0;  ///< 0 for an unknown type name
  explicit PlyValueType(std::string_view name) : bytes(static_cast<std::size_t>(plyTypeBytes(name))) {
    if (name == "float" || name == "float32" || name == "double" || name == "float64") kind = Kind::Float;
    else if (name == "char" || name == "int8" || name == "short" || name == "int16" || name == "int" || name == "int32")
      kind = Kind::Signed;
  }
};

/// @brief Reads the values of a body one by one.
class PlyValueReader {
 public:
  PlyValueReader(PlyHeader::Format format, std::string_view body) : format_(format), body_(body) {}

  /// @brief The next value as a double; nothing at the end of the body or for a token that is
  /// not a number (ASCII).
  std::optional<double> next(const PlyValueType& type) {
    return format_ == PlyHeader::Format::Ascii ? nextToken() : nextBinary(type);
  }
  /// @brief Bytes of the body read so far.
  [[nodiscard]] std::size_t offset() const { return at_; }
  /// @brief The token at the current position (ASCII), for an error message; at most 20 bytes.
  [[nodiscard]] std::string_view peekToken() const {
    std::size_t b = at_;
    while (b < body_.size() && isSpace(body_[b])) ++b;
    std::size_t e = b;
    while (e < body_.size() && !isSpace(body_[e]) && e - b < 20) ++e;
    return body_.substr(b, e - b);
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  std::optional<double> nextToken() {
    while (at_ < body_.size() && isSpace(body_[at_])) ++at_;
    const std::size_t begin = at_;
    std::size_t end = begin;
    while (end < body_.size() && !isSpace(body_[end])) ++end;
    if (begin == end) return std::nullopt;
    double v = 0;
    if (!parseDecimal(body_.substr(begin, end - begin), v)) return std::nullopt;  // stays at the token
    at_ = end;
    return v;
  }

  std::optional<double> nextBinary(const PlyValueType& type) {
    const std::size_t n = type.bytes;
    if (n == 0 || body_.size() - at_ < n) return std::nullopt;
    unsigned char b[8];
    std::memcpy(b, body_.data() + at_, n);
    at_ += n;
    const bool bigEndian = format_ == PlyHeader::Format::BinaryBigEndian;
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i) u |= std::uint64_t{b[bigEndian ? n - 1 - i : i]} << (8 * i);
    if (type.kind == PlyValueType::Kind::Float) {
      if (n == 4) {
        float f;
        const auto u32 = static_cast<std::uint32_t>(u);
        std::memcpy(&f, &u32, 4);
        return static_cast<double>(f);
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (type.kind == PlyValueType::Kind::Signed && (u >> (8 * n - 1)) != 0)
      return static_cast<double>(static_cast<std::int64_t>(u - (std::uint64_t{1} << (8 * n))));
    return static_cast<double>(u);
  }

  PlyHeader::Format format_;
  std::string_view body_;
  std::size_t at_ = 0;
};

}  // namespace weldcell
