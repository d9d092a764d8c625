// WeldCell's STL reader: binary (84-byte header, 50 bytes per triangle) and ASCII ("solid").
#include <cmath>
#include <cstring>
#include <string>

#include "common/DecimalNumber.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// The words of one line of an ASCII STL, read in place.
class StlLine {
 public:
  explicit StlLine(std::string_view line) : line_(line) {}
  std::string_view word() {
    while (at_ < line_.size() && isBlank(line_[at_])) ++at_;
    const std::size_t b = at_;
    while (at_ < line_.size() && !isBlank(line_[at_])) ++at_;
    return line_.substr(b, at_ - b);
  }

 private:
  std::string_view line_;
  std::size_t at_ = 0;
};

Result<TriangleMesh> readBinaryStl(const std::string& file, std::string_view bytes, std::uint32_t n) {
  TriangleMesh mesh;
  mesh.vertices.reserve(3u * n);
  mesh.triangles.reserve(n);
  const char* at = bytes.data() + 84;
  for (std::uint32_t i = 0; i < n; ++i, at += 50) {
    float f[9];
    std::memcpy(f, at + 12, sizeof f);  // the stored normal is ignored: it is recomputed from the corners
    for (int k = 0; k < 9; ++k)
      if (!std::isfinite(f[k]))
        return Error::parse(file + ": binary STL triangle " + std::to_string(i) + " has a corner that is not finite (NaN or Inf) at offset " +
                            std::to_string(84 + 50ull * i + 12 + 4ull * static_cast<unsigned>(k)));
    const int base = static_cast<int>(mesh.vertices.size());
    for (int k = 0; k < 3; ++k)
      mesh.vertices.emplace_back(static_cast<double>(f[3 * k]), static_cast<double>(f[3 * k + 1]), static_cast<double>(f[3 * k + 2]));
    mesh.triangles.emplace_back(base, base + 1, base + 2);
  }
  return mesh;
}

Result<TriangleMesh> readAsciiStl(const std::string& file, std::string_view text, const MeshLoadOptions& options) {
  TriangleMesh mesh;
  enum class State { Outside, InSolid, InFacet, InLoop } state = State::Outside;
  int corners = 0;
  std::size_t lineNo = 0;
  std::size_t begin = 0;
  auto bad = [&](const std::string& why) { return Error::parse(file + ": malformed ASCII STL: line " + std::to_string(lineNo) + ": " + why); };
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++lineNo;
    StlLine words(line);
    const std::string_view w = words.word();
    if (w.empty()) continue;
    if (w == "solid") {
      if (state != State::Outside) return bad("'solid' inside a solid");
      state = State::InSolid;
    } else if (w == "endsolid") {
      if (state != State::InSolid) return bad("'endsolid' inside a facet");
      state = State::Outside;
    } else if (w == "facet") {
      if (state != State::InSolid) return bad("'facet' outside a solid or inside a facet");
      state = State::InFacet;  // its normal is ignored: recomputed from the corners
    } else if (w == "outer") {
      if (state != State::InFacet || words.word() != "loop") return bad("'outer loop' expected inside a facet");
      state = State::InLoop;
      corners = 0;
    } else if (w == "vertex") {
      if (state != State::InLoop) return bad("'vertex' outside an 'outer loop'");
      if (++corners > 3) return bad("a facet with more than 3 vertices");
      double v[3];
      for (double& c : v) {
        const std::string_view number = words.word();
        if (number.empty()) return bad("'vertex' with fewer than 3 coordinates");
        if (!parseDecimal(number, c)) return bad("'" + std::string(number.substr(0, 20)) + "' is not a number");
      }
      if (!words.word().empty()) return bad("'vertex' with more than 3 coordinates");
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) return bad("a vertex that is not finite (NaN or Inf)");
      mesh.vertices.emplace_back(v[0], v[1], v[2]);
    } else if (w == "endloop") {
      if (state != State::InLoop) return bad("'endloop' outside a loop");
      if (corners != 3) return bad("a facet with " + std::to_string(corners) + " vertices (STL facets have 3)");
      const int base = static_cast<int>(mesh.vertices.size()) - 3;
      mesh.triangles.emplace_back(base, base + 1, base + 2);
      if (mesh.triangles.size() > options.maxTriangles)
        return Error::invalid(file + ": ASCII STL has more than " + std::to_string(options.maxTriangles) + " triangles, over the limit");
      state = State::InFacet;
    } else if (w == "endfacet") {
      if (state != State::InFacet) return bad("'endfacet' without its loop");
      state = State::InSolid;
    } else {
      return bad("unknown keyword '" + std::string(w.substr(0, 20)) + "'");
    }
  }
  if (state != State::Outside && state != State::InSolid)
    return Error::parse(file + ": truncated ASCII STL: the file ends inside a facet (line " + std::to_string(lineNo) + ")");
  return mesh;
}

}  // namespace

Result<TriangleMesh> readStl(const std::string& file, std::string_view bytes, const MeshLoadOptions& options) {
  std::uint32_t n = 0;
  if (bytes.size() >= 84) std::memcpy(&n, bytes.data() + 80, 4);
  const bool binaryExact = bytes.size() >= 84 && 84 + 50ull * n == bytes.size();
  const auto first = bytes.find_first_not_of(" \t\r\n");
  const bool ascii = !binaryExact && first != std::string_view::npos && bytes.substr(first, 5) == "solid";
  if (ascii) {
    const auto nul = bytes.find('\0');
    if (nul == std::string_view::npos) return readAsciiStl(file, bytes, options);
    // binary data: a binary STL whose header begins with "solid" and more bytes after its
    // triangles (read as any binary STL with trailing bytes), or a corrupt file
    if (!(n > 0 && 84 + 50ull * n <= bytes.size()))
      return Error::parse(file + ": ASCII STL (starts with 'solid') holds binary data at offset " + std::to_string(nul) +
                          ": truncated or corrupt binary STL?");
  }
  if (bytes.size() < 84)
    return Error::parse(file + ": truncated STL: " + std::to_string(bytes.size()) +
                        " bytes, neither ASCII ('solid') nor a binary STL (84-byte header)");
  if (n > options.maxTriangles)
    return Error::invalid(file + ": binary STL announces " + std::to_string(n) + " triangles, more than the limit of " +
                          std::to_string(options.maxTriangles));
  if (84 + 50ull * n > bytes.size())
    return Error::parse(file + ": truncated binary STL: the header announces " + std::to_string(n) + " triangles (" +
                        std::to_string(84 + 50ull * n) + " bytes), the file has " + std::to_string(bytes.size()));
  return readBinaryStl(file, bytes, n);
}

}  // namespace weldcell::geometry::detail
