#include "common/PlyBody.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

namespace weldcell {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/// A PLY value type, decoded once per property.
struct ValueType {
  enum class Kind { Signed, Unsigned, Float } kind = Kind::Unsigned;
  std::size_t bytes = 0;
  explicit ValueType(const std::string& name) : bytes(static_cast<std::size_t>(plyTypeBytes(name))) {
    if (name == "float" || name == "float32" || name == "double" || name == "float64") kind = Kind::Float;
    else if (name == "char" || name == "int8" || name == "short" || name == "int16" || name == "int" || name == "int32") kind = Kind::Signed;
  }
};

/// Reads the values of a body in order: tokens of an ASCII body, typed values of a binary one.
class ValueReader {
 public:
  ValueReader(const PlyHeader& h, std::string_view body) : format_(h.format), body_(body) {}

  /// The next value as double, or nothing at the end of the body (or an unreadable token).
  std::optional<double> next(const ValueType& type) {
    return format_ == PlyHeader::Format::Ascii ? nextToken() : nextBinary(type);
  }
  [[nodiscard]] std::size_t offset() const { return at_; }

 private:
  std::optional<double> nextToken() {
    while (at_ < body_.size() && isSpace(body_[at_])) ++at_;
    const std::size_t begin = at_;
    while (at_ < body_.size() && !isSpace(body_[at_])) ++at_;
    if (begin == at_) return std::nullopt;
    double v = 0;
    const auto [p, ec] = std::from_chars(body_.data() + begin, body_.data() + at_, v);
    if (ec != std::errc() || p != body_.data() + at_) return std::nullopt;
    return v;
  }

  std::optional<double> nextBinary(const ValueType& type) {
    const std::size_t n = type.bytes;
    if (n == 0 || body_.size() - at_ < n) return std::nullopt;
    unsigned char b[8];
    std::memcpy(b, body_.data() + at_, n);
    at_ += n;
    const bool bigEndian = format_ == PlyHeader::Format::BinaryBigEndian;
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i) u |= std::uint64_t{b[bigEndian ? n - 1 - i : i]} << (8 * i);
    if (type.kind == ValueType::Kind::Float) {
      if (n == 4) {
        float f;
        const auto u32 = static_cast<std::uint32_t>(u);
        std::memcpy(&f, &u32, 4);
        return f;
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (type.kind == ValueType::Kind::Signed && (u >> (8 * n - 1)) != 0)
      return static_cast<double>(static_cast<std::int64_t>(u - (std::uint64_t{1} << (8 * n))));
    return static_cast<double>(u);
  }

  PlyHeader::Format format_;
  std::string_view body_;
  std::size_t at_ = 0;
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

Status checkPlyMeshFaces(const PlyHeader& header, std::string_view body, std::uint64_t bodyOffset, const std::string& file) {
  const PlyElement* faces = header.element("face");
  // Walk while there are faces to check or lists, whose counts assimp trusts: a negative count
  // in a vertex element's list made it allocate 32 GB (fuzz_mesh).
  bool lists = false;
  for (const PlyElement& e : header.elements)
    for (const PlyProperty& p : e.properties) lists = lists || (p.isList() && e.count > 0);
  if ((faces == nullptr || faces->count == 0) && !lists) return Status::success();
  const double vertices = static_cast<double>(header.count("vertex"));
  ValueReader in(header, body);
  auto ended = [&](const PlyElement& e, std::uint64_t item) {
    return Error::parse(file + ": truncated PLY: the body ends in " + e.name + " " + std::to_string(item) + " of " +
                        std::to_string(e.count) + " (offset " + std::to_string(bodyOffset + in.offset()) + ")");
  };
  struct Layout {
    ValueType type, count;
    bool list, indices;
  };
  for (const PlyElement& e : header.elements) {
    const bool isFace = &e == faces;
    std::vector<Layout> layout;
    for (const PlyProperty& p : e.properties)
      layout.push_back({ValueType(p.type), ValueType(p.isList() ? p.countType : p.type), p.isList(),
                        isFace && (p.name == "vertex_indices" || p.name == "vertex_index")});
    for (std::uint64_t item = 0; item < e.count; ++item) {
      for (const Layout& p : layout) {
        const bool indices = p.indices;
        std::uint64_t n = 1;
        if (p.list) {
          const auto c = in.next(p.count);
          if (!c) return ended(e, item);
          if (*c < 0 || *c != std::floor(*c) || *c > 1e9)
            return Error::parse(file + ": malformed PLY: " + e.name + " " + std::to_string(item) + " has a list count of " +
                                number(*c));
          n = static_cast<std::uint64_t>(*c);
          if (indices && n < 3)
            return Error::parse(file + ": malformed PLY mesh: face " + std::to_string(item) + " has " + std::to_string(n) +
                                " vertex indices (a face needs at least 3)");
        }
        for (std::uint64_t k = 0; k < n; ++k) {
          const auto v = in.next(p.type);
          if (!v) return ended(e, item);
          if (indices && !(*v >= 0 && *v < vertices && *v == std::floor(*v)))
            return Error::parse(file + ": malformed PLY mesh: face " + std::to_string(item) + " names vertex " +
                                number(*v) + ", the file has " + std::to_string(header.count("vertex")));
        }
      }
    }
    if (isFace) return Status::success();  // elements after the faces do not concern assimp's mesh
  }
  return Status::success();
}

}  // namespace weldcell
