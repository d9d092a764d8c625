// WeldCell's Wavefront OBJ reader: positions and faces; everything else is read past.
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/DecimalNumber.hpp"
#include "common/Diagnostics.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view nextWord(std::string_view line, std::size_t& at) {
  while (at < line.size() && isBlank(line[at])) ++at;
  const std::size_t b = at;
  while (at < line.size() && !isBlank(line[at])) ++at;
  return line.substr(b, at - b);
}

}  // namespace

Result<TriangleMesh> readObj(const std::string& file, std::string_view text, const MeshLoadOptions& options) {
  static const char* names[3] = {"vertex", "texture coordinate", "normal"};
  TriangleMesh mesh;
  std::array<long long, 3> soFar{0, 0, 0};  // v, vt, vn read so far
  // faces are resolved at the end: a positive index may name a vertex defined further down
  std::vector<std::uint32_t> sizes;
  std::vector<long long> corners;        // 1-based positive indices after resolving negative ones
  std::vector<std::size_t> faceLines;    // for an error naming the line
  std::array<std::vector<std::pair<long long, std::size_t>>, 2> otherRefs;  // (vt or vn index, line)
  std::map<std::string, std::size_t> ignored;  // statement → lines
  std::uint64_t triangles = 0;
  std::size_t lineNo = 0, begin = 0;
  std::string joined;  // a line continued with '\'
  auto bad = [&](const std::string& why) { return Error::parse(file + ": malformed OBJ: line " + std::to_string(lineNo) + ": " + why); };
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++lineNo;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    while (!line.empty() && isBlank(line.back())) line.remove_suffix(1);
    if (!line.empty() && line.back() == '\\') {
      line.remove_suffix(1);
      if (begin < text.size()) {  // continues on the next line
        joined.append(line).push_back(' ');
        continue;
      }  // the file's last line: its statement ends here
    }
    if (!joined.empty()) {
      joined.append(line);
      line = joined;
    }
    std::size_t at = 0;
    const std::string_view w = nextWord(line, at);
    const int kind = w == "v" ? 0 : w == "vt" ? 1 : w == "vn" ? 2 : -1;
    if (w.empty()) {
      joined.clear();
      continue;
    }
    if (kind >= 0) {
      double values[7];
      std::size_t n = 0;
      for (std::string_view value = nextWord(line, at); !value.empty(); value = nextWord(line, at), ++n) {
        if (n == 7) return bad("'" + std::string(w) + "' with more than 7 values");
        if (!parseDecimal(value, values[n])) return bad("'" + std::string(value.substr(0, 20)) + "' is not a number");
      }
      // v x y z [w] or v x y z r g b; vt u [v [w]]; vn x y z
      const bool ok = kind == 0 ? (n == 3 || n == 4 || n == 6 || n == 7) : kind == 1 ? (n >= 1 && n <= 3) : n == 3;
      if (!ok) return bad("'" + std::string(w) + "' with " + std::to_string(n) + " values");
      if (kind == 0) {
        if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]))
          return bad("a vertex that is not finite (NaN or Inf)");
        mesh.vertices.emplace_back(values[0], values[1], values[2]);
      }
      ++soFar[static_cast<std::size_t>(kind)];
    } else if (w == "f") {
      std::uint32_t n = 0;
      for (std::string_view token = nextWord(line, at); !token.empty(); token = nextWord(line, at), ++n) {
        std::size_t part = 0, from = 0;
        bool hasVertex = false;
        while (from <= token.size()) {
          if (part == 3) return bad("'" + std::string(token.substr(0, 20)) + "' has more than 3 indices");
          const auto slash = std::min(token.find('/', from), token.size());
          const std::string_view field = token.substr(from, slash - from);
          if (!field.empty()) {
            long long index = 0;
            const auto [p, ec] = std::from_chars(field.data(), field.data() + field.size(), index);
            const long long have = soFar[part];
            if (ec != std::errc() || p != field.data() + field.size() || index == 0 || (index < 0 && index < -have))
              return Error::parse(file + ": malformed OBJ: line " + std::to_string(lineNo) + " names " + names[part] + " '" +
                                  std::string(field.substr(0, 20)) + "', the file has " + std::to_string(have) +
                                  (index < 0 ? " before it" : " so far"));
            const long long resolved = index < 0 ? have + index + 1 : index;
            if (part == 0) {
              corners.push_back(resolved);
              hasVertex = true;
            } else {
              otherRefs[part - 1].emplace_back(resolved, lineNo);
            }
          } else if (part == 0) {
            return bad("a face corner '" + std::string(token.substr(0, 20)) + "' without a vertex index");
          }
          ++part;
          from = slash + 1;
        }
        if (!hasVertex) return bad("a face corner without a vertex index");
      }
      if (n < 3) return bad("a face with " + std::to_string(n) + " vertices (a face needs at least 3)");
      triangles += n - 2;
      if (triangles > options.maxTriangles)
        return Error::invalid(file + ": OBJ faces make more than " + std::to_string(options.maxTriangles) + " triangles, over the limit");
      sizes.push_back(n);
      faceLines.push_back(lineNo);
    } else if (w == "g" || w == "o" || w == "s" || w == "usemtl" || w == "mtllib" || w == "l" || w == "p" || w == "vp" ||
               w == "mg" || w == "lod" || w == "usemap" || w == "maplib" || w == "shadow_obj" || w == "trace_obj" ||
               w == "bevel" || w == "c_interp" || w == "d_interp") {
      ++ignored[std::string(w)];
    } else if (w == "cstype" || w == "curv" || w == "curv2" || w == "surf" || w == "deg" || w == "bmat" || w == "step" ||
               w == "parm" || w == "trim" || w == "hole" || w == "scrv" || w == "sp" || w == "end" || w == "con") {
      return bad("free-form geometry ('" + std::string(w) + "') is not supported: export the part as polygons");
    } else {
      return bad("unknown statement '" + std::string(w.substr(0, 20)) + "'");
    }
    joined.clear();
  }
  // every index in range of the whole file (forward references are allowed)
  std::size_t at = 0;
  for (std::size_t f = 0; f < sizes.size(); ++f)
    for (std::uint32_t k = 0; k < sizes[f]; ++k, ++at)
      if (corners[at] > soFar[0])
        return Error::parse(file + ": malformed OBJ: line " + std::to_string(faceLines[f]) + " names vertex '" + std::to_string(corners[at]) +
                            "', the file has " + std::to_string(soFar[0]));
  for (std::size_t part = 0; part < 2; ++part)
    for (const auto& [index, line] : otherRefs[part])
      if (index > soFar[part + 1])
        return Error::parse(file + ": malformed OBJ: line " + std::to_string(line) + " names " + names[part + 1] + " '" +
                            std::to_string(index) + "', the file has " + std::to_string(soFar[part + 1]));
  mesh.triangles.reserve(static_cast<std::size_t>(triangles));
  std::vector<int> polygon;
  EarClipBudget budget;
  at = 0;
  for (std::size_t f = 0; f < sizes.size(); ++f) {
    const std::uint32_t n = sizes[f];
    polygon.clear();
    for (std::uint32_t k = 0; k < n; ++k) polygon.push_back(static_cast<int>(corners[at + k] - 1));
    if (n == 3) mesh.triangles.emplace_back(polygon[0], polygon[1], polygon[2]);
    else if (const auto t = triangulatePolygon(mesh.vertices, polygon, mesh.triangles, budget); t != Triangulation::Done)
      return Error::invalid(triangulationError(t, file + ": OBJ line " + std::to_string(faceLines[f]), n));
    at += n;
  }
  if (!ignored.empty()) {
    std::string what;
    for (const auto& [statement, lines] : ignored) what += (what.empty() ? "" : ", ") + std::to_string(lines) + " '" + statement + "'";
    diagnostics::info("mesh", file + ": ignored (a mesh needs only vertices and faces): " + what);
  }
  return mesh;
}

}  // namespace weldcell::geometry::detail
