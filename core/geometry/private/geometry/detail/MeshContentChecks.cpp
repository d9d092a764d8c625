// The checks of a mesh file's bytes before assimp 5.2 sees them: STL and PLY here, OBJ and
// COLLADA in their own files.
#include <cstring>
#include <iomanip>
#include <sstream>

#include "common/InputFile.hpp"
#include "common/PlyBody.hpp"
#include "common/PlyHeader.hpp"
#include "geometry/detail/MeshContentChecks.hpp"

namespace weldcell::geometry::detail {
namespace {

/// Looks in `text` (the file from byte `base` on) for a byte a text format cannot hold: a C0
/// control character but tab, line feed and carriage return, and with `asciiOnly` any byte >=
/// 0x80. XML 1.0 allows no such control character (assimp 5.2's COLLADA reader loops without
/// end, growing memory, on one inside a <p> index list); an ASCII PLY body is numbers (a
/// non-ASCII byte in a coordinate made assimp 5.2 leak).
Status checkTextBytes(const std::filesystem::path& path, std::string_view text, std::uint64_t base, bool asciiOnly,
                      const char* what) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || (asciiOnly && c >= 0x80)) {
      std::ostringstream m;
      m << path.string() << ": " << what << ": byte 0x" << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(c)
        << std::dec << " at offset " << base + i;
      return Error::parse(m.str());
    }
  }
  return Status::success();
}

/// An ASCII PLY body is numbers, at least one per property of every announced item (a list
/// gives at least its count). assimp 5.2 leaks on a body that ends early (found by fuzz_mesh).
Status checkAsciiPlyBody(const std::filesystem::path& path, const PlyHeader& ply, const std::string& body) {
  std::istringstream in(body);
  long double need = 0;
  for (const auto& e : ply.elements) need += static_cast<long double>(e.count) * static_cast<long double>(e.properties.size());
  std::uint64_t tokens = 0;
  std::string token;
  while (in >> token) {
    if (token.find_first_not_of("0123456789+-.eE") != std::string::npos)
      return Error::parse(path.string() + ": ASCII PLY body holds '" + token.substr(0, 20) + "', which is not a number");
    ++tokens;
  }
  if (static_cast<long double>(tokens) < need)
    return Error::parse(path.string() + ": truncated ASCII PLY: " + std::to_string(tokens) + " values, the header needs at least " +
                        std::to_string(static_cast<std::uint64_t>(need)));
  return Status::success();
}

}  // namespace

/// Checks the bytes of the file for its format before assimp sees them.
Status checkMeshContent(const std::filesystem::path& path, const std::string& ext, std::uint64_t bytes,
                        const MeshLoadOptions& options) {
  const std::string name = path.string();
  auto head = readFileHead(path, 64u << 10);
  if (!head) return head.error();
  const std::string& h = *head;
  if (ext == ".stl") {
    std::uint32_t n = 0;
    if (h.size() >= 84) std::memcpy(&n, h.data() + 80, 4);
    const bool binaryExact = h.size() >= 84 && 84 + 50ull * n == bytes;
    const auto first = h.find_first_not_of(" \t\r\n");
    const bool ascii = first != std::string::npos && h.compare(first, 5, "solid") == 0;
    if (binaryExact || ascii) {
      if (binaryExact && n > options.maxTriangles)
        return Error::invalid(name + ": binary STL announces " + std::to_string(n) + " triangles, more than the limit of " +
                              std::to_string(options.maxTriangles));
      if (!binaryExact && h.find('\0') != std::string::npos)
        return Error::parse(name + ": ASCII STL (starts with 'solid') holds binary data: truncated or corrupt binary STL?");
      return Status::success();
    }
    if (bytes < 84)
      return Error::parse(name + ": truncated STL: " + std::to_string(bytes) +
                          " bytes, neither ASCII ('solid') nor a binary STL (84-byte header)");
    if (n > options.maxTriangles)
      return Error::invalid(name + ": binary STL announces " + std::to_string(n) + " triangles, more than the limit of " +
                            std::to_string(options.maxTriangles));
    if (84 + 50ull * n > bytes)
      return Error::parse(name + ": truncated binary STL: the header announces " + std::to_string(n) + " triangles (" +
                          std::to_string(84 + 50ull * n) + " bytes), the file has " + std::to_string(bytes));
    return Status::success();
  }
  if (ext == ".ply") {
    auto ply = parsePlyHeader(h, bytes, 3ull * options.maxTriangles, name);
    if (!ply) return ply.error();
    // assimp 5.2 aborts (a failed ai_assert in its triangulation) on faces over vertices without z
    if (const PlyElement* v = ply->element("vertex"); ply->count("face") > 0 && v != nullptr)
      for (const char* axis : {"x", "y", "z"})
        if (!v->hasProperty(axis))
          return Error::parse(name + ": PLY vertices have no property '" + axis + "' (a mesh needs x, y and z)");
    for (const PlyElement& e : ply->elements)
      if (e.commentAmidPropertiesLine != 0)
        return Error::parse(name + ": PLY header line " + std::to_string(e.commentAmidPropertiesLine) +
                            ": a comment amid the properties of element '" + e.name +
                            "' (the mesh reader would drop the properties after it; move it above the element)");
    if (ply->count("face") > options.maxTriangles)
      return Error::invalid(name + ": PLY announces " + std::to_string(ply->count("face")) +
                            " faces, more than the limit of " + std::to_string(options.maxTriangles));
    auto body = readFileFrom(path, ply->headerBytes);
    if (!body) return body.error();
    if (ply->format == PlyHeader::Format::Ascii) {
      if (auto st = checkTextBytes(path, *body, ply->headerBytes, true, "ASCII PLY body is not text"); !st) return st;
      if (auto st = checkAsciiPlyBody(path, *ply, *body); !st) return st;
    }
    return checkPlyMeshFaces(*ply, *body, ply->headerBytes, name);
  }
  if (ext == ".obj") {
    if (h.find('\0') != std::string::npos) return Error::parse(name + ": not a text OBJ file (binary data)");
    auto text = readFileFrom(path, 0);
    if (!text) return text.error();
    return checkObjContent(path, *text);
  }
  if (h.find("<COLLADA") == std::string::npos) return Error::parse(name + ": not a COLLADA file (no <COLLADA> element)");
  auto text = readFileFrom(path, 0);
  if (!text) return text.error();
  if (auto st = checkTextBytes(path, *text, 0, false, "not well-formed XML (a control character)"); !st) return st;
  return checkColladaContent(path, *text);
}

}  // namespace weldcell::geometry::detail
