// OBJ checks before assimp 5.2 sees a file (each found by fuzz_mesh).
#include <array>
#include <charconv>
#include <sstream>
#include <string_view>

#include "geometry/detail/MeshContentChecks.hpp"

namespace weldcell::geometry::detail {

/// Every index of an OBJ face, line or point element names an existing vertex (texture
/// coordinate, normal): 1..count of the file, or a negative index relative to those defined so far.
/// assimp 5.2 throws on an index out of range and, once the file has several objects, leaks the
/// meshes it had built (found by fuzz_mesh).
Status checkObjContent(const std::filesystem::path& path, const std::string& text) {
  std::array<long long, 3> total{0, 0, 0};  // v, vt, vn
  auto kind = [](std::string_view w) { return w == "v" ? 0 : w == "vt" ? 1 : w == "vn" ? 2 : -1; };
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    return Error::parse(path.string() + ": not a text OBJ file (a NUL byte at offset " + std::to_string(nul) + ")");
  // assimp 5.2 reads a statement only at the start of a line: an indented one is skipped (and
  // must not count here, or an index this check passes would be out of range for assimp)
  auto indented = [](const std::string& line) { return !line.empty() && (line[0] == ' ' || line[0] == '\t'); };
  std::istringstream first(text);
  for (std::string line; std::getline(first, line);) {
    if (indented(line)) continue;
    std::istringstream l(line);
    std::string w;
    if (l >> w && kind(w) >= 0) ++total[static_cast<std::size_t>(kind(w))];
  }
  static const char* names[3] = {"vertex", "texture coordinate", "normal"};
  std::array<long long, 3> soFar{0, 0, 0};
  std::istringstream in(text);
  long long lineNo = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    if (indented(line)) continue;
    std::istringstream l(line);
    std::string w;
    if (!(l >> w)) continue;
    if (const int k = kind(w); k >= 0) {
      ++soFar[static_cast<std::size_t>(k)];
      // v x y z [w] or v x y z r g b; vt u [v [w]]; vn x y z — numbers (assimp 5.2 mis-parses a
      // short vertex line, then leaks when the shifted indices fall out of range: fuzz_mesh)
      std::size_t n = 0;
      for (std::string value; l >> value; ++n)
        if (value.find_first_not_of("0123456789+-.eE") != std::string::npos)
          return Error::parse(path.string() + ": malformed OBJ: line " + std::to_string(lineNo) + ": '" + value.substr(0, 20) +
                              "' is not a number");
      const bool ok = k == 0 ? (n == 3 || n == 4 || n == 6 || n == 7) : k == 1 ? (n >= 1 && n <= 3) : n == 3;
      if (!ok)
        return Error::parse(path.string() + ": malformed OBJ: line " + std::to_string(lineNo) + ": '" + w + "' with " +
                            std::to_string(n) + " values");
      continue;
    }
    if (w == "vp") continue;
    // assimp 5.2 takes any statement starting with f, l or p for a face, line or point element
    // (and a v... one by its second letter), so one like "f2" must not slip past this check
    if (std::string_view("vflp").find(w[0]) != std::string_view::npos && w != "f" && w != "l" && w != "p")
      return Error::parse(path.string() + ": malformed OBJ: line " + std::to_string(lineNo) + ": unknown statement '" +
                          w.substr(0, 20) + "'");
    if (w != "f" && w != "l" && w != "p") continue;
    for (std::string token; l >> token;) {
      std::size_t part = 0, begin = 0;
      while (part < 3 && begin <= token.size()) {
        const auto slash = std::min(token.find('/', begin), token.size());
        const std::string_view field(token.data() + begin, slash - begin);
        if (!field.empty()) {
          long long index = 0;
          const auto [p, ec] = std::from_chars(field.data(), field.data() + field.size(), index);
          const bool number = ec == std::errc() && p == field.data() + field.size();
          const bool inRange = number && index != 0 && (index > 0 ? index <= total[part] : -index <= soFar[part]);
          if (!inRange)
            return Error::parse(path.string() + ": malformed OBJ: line " + std::to_string(lineNo) + " names " + names[part] + " '" +
                                std::string(field.substr(0, 20)) + "', the file has " + std::to_string(total[part]));
        }
        ++part;
        begin = slash + 1;
      }
    }
  }
  return Status::success();
}

}  // namespace weldcell::geometry::detail
