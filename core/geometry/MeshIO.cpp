#include "geometry/MeshIO.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <charconv>
#include <set>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <vector>
#include <sstream>
#include <string_view>

#include "common/AtomicFile.hpp"
#include "common/InputFile.hpp"
#include "common/PlyBody.hpp"
#include "common/PlyHeader.hpp"

namespace weldcell::geometry {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d M;
  M << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return M;
}

/// Walks the node tree; indices are checked against the scene (assimp validates too, this is
/// the second line of defence). Returns false when the scene is inconsistent.
bool collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent, TriangleMesh& out, int depth) {
  if (node == nullptr || depth > 256) return false;
  const Eigen::Matrix4d T = parent * toEigen(node->mTransformation);
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    if (node->mMeshes[i] >= scene->mNumMeshes) return false;
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const Eigen::Vector4d p = T * Eigen::Vector4d(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z, 1.0);
      out.vertices.emplace_back(p.head<3>());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines after triangulation
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= m->mNumVertices) return false;
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    if (!collect(scene, node->mChildren[c], T, out, depth + 1)) return false;
  return true;
}

/// Triangles (after instancing) the node tree would produce; stops counting above `limit`.
std::uint64_t countFaces(const aiScene* scene, const aiNode* node, std::uint64_t limit, int depth) {
  if (node == nullptr || depth > 256) return 0;
  std::uint64_t n = 0;
  for (unsigned i = 0; i < node->mNumMeshes && n <= limit; ++i)
    if (node->mMeshes[i] < scene->mNumMeshes) n += scene->mMeshes[node->mMeshes[i]]->mNumFaces;
  for (unsigned c = 0; c < node->mNumChildren && n <= limit; ++c) n += countFaces(scene, node->mChildren[c], limit, depth + 1);
  return n;
}

/// Only the importers of the formats we accept stay registered: assimp otherwise tries every
/// reader it has (dozens, some rarely fuzzed) on a file its own reader refused.
void restrictImporters(Assimp::Importer& importer) {
  std::vector<Assimp::BaseImporter*> drop;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    Assimp::BaseImporter* imp = importer.GetImporter(i);
    std::set<std::string> exts;
    imp->GetExtensionList(exts);
    const bool ours = std::any_of(exts.begin(), exts.end(), [](const std::string& e) {
      return e == "stl" || e == "obj" || e == "ply" || e == "dae";
    });
    if (!ours) drop.push_back(imp);
  }
  for (auto* imp : drop) {
    importer.UnregisterLoader(imp);  // does not delete: the importer is ours now
    delete imp;
  }
}

/// The file's bytes from offset `from` on (the checks below look at one in-memory copy).
Result<std::string> readFrom(const std::filesystem::path& path, std::uint64_t from, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(bytes > from ? bytes - from : 0), '\0');
  in.seekg(static_cast<std::streamoff>(from));
  if (!in || !in.read(text.data(), static_cast<std::streamsize>(text.size())))
    return Error::io(path.string() + ": cannot read the file");
  return text;
}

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

/// Every index of an OBJ face, line or point element names an existing vertex (texture
/// coordinate, normal): 1..count of the file, or a negative index relative to those defined so far.
/// assimp 5.2 throws on an index out of range and, once the file has several objects, leaks the
/// meshes it had built (found by fuzz_mesh).
Status checkObjIndices(const std::filesystem::path& path, const std::string& text) {
  std::array<long long, 3> total{0, 0, 0};  // v, vt, vn
  auto kind = [](std::string_view w) { return w == "v" ? 0 : w == "vt" ? 1 : w == "vn" ? 2 : -1; };
  std::istringstream first(text);
  for (std::string line; std::getline(first, line);) {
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

/// The value of attribute `name` in the tag starting at `at`, or nothing.
std::optional<std::string> tagAttribute(const std::string& text, std::size_t at, const std::string& name) {
  const auto end = text.find('>', at);
  const auto key = text.find(" " + name + "=\"", at);
  if (key == std::string::npos || key > end) return std::nullopt;
  const auto begin = key + name.size() + 3;
  const auto close = text.find('"', begin);
  if (close == std::string::npos || close > end) return std::nullopt;
  return text.substr(begin, close - begin);
}

/// The values of attribute `name` (preceded by white space) anywhere in the text.
std::vector<std::string> attributeValues(const std::string& text, const std::string& name) {
  std::vector<std::string> values;
  const std::string key = name + "=\"";
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    if (at == 0 || (text[at - 1] != ' ' && text[at - 1] != '\t' && text[at - 1] != '\n' && text[at - 1] != '\r')) continue;
    const auto begin = at + key.size();
    const auto close = text.find('"', begin);
    if (close == std::string::npos) break;
    values.push_back(text.substr(begin, close - begin));
  }
  return values;
}

/// Every reference inside a COLLADA file must resolve: the scene <instance_visual_scene url="#x">
/// names a <visual_scene id="x">, and every url="#x" / source="#x" (geometries, nodes, inputs,
/// accessors ...) names an element with id="x". assimp 5.2 throws on an unresolved reference and
/// leaks what it had read (found by fuzz_mesh, twice).
Status checkColladaReferences(const std::filesystem::path& path, const std::string& text) {
  std::set<std::string> scenes;
  for (auto at = text.find("<visual_scene"); at != std::string::npos; at = text.find("<visual_scene", at + 1))
    if (const auto id = tagAttribute(text, at, "id")) scenes.insert(*id);
  for (auto at = text.find("<instance_visual_scene"); at != std::string::npos; at = text.find("<instance_visual_scene", at + 1)) {
    const auto url = tagAttribute(text, at, "url");
    if (url && url->size() > 1 && (*url)[0] == '#' && scenes.count(url->substr(1)) == 0)
      return Error::parse(path.string() + ": malformed COLLADA: <instance_visual_scene> names '" + *url +
                          "', which is no <visual_scene> of the file");
  }
  const auto idList = attributeValues(text, "id");
  const std::set<std::string> ids(idList.begin(), idList.end());
  for (const std::string attribute : {"url", "source"})
    for (const auto& ref : attributeValues(text, attribute))
      if (ref.size() > 1 && ref[0] == '#' && ids.count(ref.substr(1)) == 0)
        return Error::parse(path.string() + ": malformed COLLADA: " + attribute + "=\"" + ref.substr(0, 60) +
                            "\" names no element of the file (no id=\"" + ref.substr(1, 59) + "\")");
  return Status::success();
}

/// A whole number in a COLLADA attribute (counts, strides, offsets), or nothing.
std::optional<std::uint64_t> wholeNumber(const std::optional<std::string>& text, std::uint64_t fallback) {
  if (!text) return fallback;
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
  if (ec != std::errc() || p != text->data() + text->size()) return std::nullopt;
  return v;
}

/// COLLADA data arrays hold the values their count announces (numbers in float and int arrays:
/// assimp 5.2 throws on a word there and leaks what it had read), and every <accessor> stays
/// inside the array it reads. assimp 5.2 reads past the end (a segmentation fault) when an accessor
/// needs more values than its array's count (found by fuzz_mesh: count="00" on a float_array).
Status checkColladaAccessors(const std::filesystem::path& path, const std::string& text) {
  const std::string file = path.string() + ": malformed COLLADA: ";
  std::map<std::string, std::uint64_t> arrays;  // id -> count
  for (const std::string kind : {"float_array", "int_array", "Name_array", "bool_array", "IDREF_array", "SIDREF_array"}) {
    const std::string open = "<" + kind;
    for (auto at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      const auto count = wholeNumber(tagAttribute(text, at, "count"), 0);
      if (!count) return Error::parse(file + "<" + kind + "> at offset " + std::to_string(at) + " has a count that is not a whole number");
      const auto body = text.find('>', at);
      if (body == std::string::npos) break;
      std::uint64_t values = 0;
      if (text[body - 1] != '/') {
        const auto end = text.find("</" + kind + ">", body);
        if (end == std::string::npos) break;  // assimp reports the truncated element
        std::istringstream in(text.substr(body + 1, end - body - 1));
        const bool numbers = kind == "float_array" || kind == "int_array";
        for (std::string v; in >> v; ++values)
          if (numbers && v.find_first_not_of(kind == "int_array" ? "0123456789+-" : "0123456789+-.eE") != std::string::npos)
            return Error::parse(file + "<" + kind + "> at offset " + std::to_string(at) + " holds '" + v.substr(0, 20) +
                                "', which is not a number");
      }
      if (values < *count)
        return Error::parse(file + "<" + kind + "> at offset " + std::to_string(at) + " announces " + std::to_string(*count) +
                            " values and holds " + std::to_string(values));
      if (const auto id = tagAttribute(text, at, "id")) arrays[*id] = *count;
    }
  }
  for (auto at = text.find("<accessor"); at != std::string::npos; at = text.find("<accessor", at + 1)) {
    const auto source = tagAttribute(text, at, "source");
    if (!source || source->size() < 2 || (*source)[0] != '#') continue;
    const auto array = arrays.find(source->substr(1));
    if (array == arrays.end()) continue;  // a reference to no array is refused by checkColladaReferences
    const auto count = wholeNumber(tagAttribute(text, at, "count"), 0);
    const auto stride = wholeNumber(tagAttribute(text, at, "stride"), 1);
    const auto offset = wholeNumber(tagAttribute(text, at, "offset"), 0);
    if (!count || !stride || !offset || *stride == 0 || *stride > (1u << 20) || *count > (std::uint64_t{1} << 40))
      return Error::parse(file + "<accessor> at offset " + std::to_string(at) + " has a count, stride or offset that is not a usable whole number");
    const auto end = text.find("</accessor>", at);
    std::uint64_t params = 0;
    for (auto q = text.find("<param", at); q != std::string::npos && q < end; q = text.find("<param", q + 1)) ++params;
    const std::uint64_t need = *count == 0 ? 0 : *offset + (*count - 1) * *stride + std::max<std::uint64_t>(1, std::min(params, *stride));
    if (need > array->second)
      return Error::parse(file + "<accessor> at offset " + std::to_string(at) + " reads " + std::to_string(need) + " values of '" +
                          *source + "', which has " + std::to_string(array->second));
  }
  return Status::success();
}

/// The index list of a COLLADA <triangles>, <lines> or <polylist> holds exactly the indices its
/// count (or <vcount>) and its inputs announce: (vertices per primitive) x (largest input offset
/// + 1). assimp 5.2 throws on any other number of indices and leaks the mesh it had read
/// (found by fuzz_mesh).
Status checkColladaPrimitiveCounts(const std::filesystem::path& path, const std::string& text) {
  auto tokens = [&text](std::size_t from, std::size_t to) {
    std::uint64_t n = 0, sum = 0;
    std::istringstream in(text.substr(from, to - from));
    for (std::string v; in >> v; ++n) {
      std::uint64_t x = 0;
      std::from_chars(v.data(), v.data() + v.size(), x);
      sum += x;
    }
    return std::pair{n, sum};
  };
  // the content of the first <tag> inside [from, to), or nothing
  auto content = [&text](const std::string& tag, std::size_t from, std::size_t to) -> std::optional<std::pair<std::size_t, std::size_t>> {
    for (auto at = text.find("<" + tag, from); at != std::string::npos && at < to; at = text.find("<" + tag, at + 1)) {
      const char next = text[at + tag.size() + 1];
      if (next != '>' && next != ' ' && next != '\t' && next != '\n' && next != '\r') continue;
      const auto body = text.find('>', at);
      if (body == std::string::npos || body >= to) return std::nullopt;
      if (text[body - 1] == '/') return std::pair{body + 1, body + 1};
      const auto end = text.find("</" + tag + ">", body);
      if (end == std::string::npos || end > to) return std::nullopt;
      return std::pair{body + 1, end};
    }
    return std::nullopt;
  };
  for (const std::string tag : {"triangles", "lines", "polylist"}) {
    for (auto at = text.find("<" + tag); at != std::string::npos; at = text.find("<" + tag, at + 1)) {
      const char next = at + tag.size() + 1 < text.size() ? text[at + tag.size() + 1] : '\0';
      if (next != '>' && next != ' ' && next != '\t' && next != '\n' && next != '\r') continue;
      const auto end = text.find("</" + tag + ">", at);
      if (end == std::string::npos) break;  // assimp reports the truncated element
      const auto count = wholeNumber(tagAttribute(text, at, "count"), 0);
      if (!count) return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> at offset " + std::to_string(at) + " has a count that is not a whole number");
      std::uint64_t offsets = 1;
      for (auto in = text.find("<input", at); in != std::string::npos && in < end; in = text.find("<input", in + 1)) {
        const auto offset = wholeNumber(tagAttribute(text, in, "offset"), 0);
        if (!offset || *offset > 1000) return Error::parse(path.string() + ": malformed COLLADA: <input> at offset " + std::to_string(in) + " has an unusable offset");
        offsets = std::max(offsets, *offset + 1);
      }
      const auto p = content("p", at, end);
      if (!p) continue;  // no index list: assimp reads no faces
      std::uint64_t points = tag == "triangles" ? 3 * *count : 2 * *count;
      if (tag == "polylist") {
        const auto v = content("vcount", at, end);
        points = v ? tokens(v->first, v->second).second : 0;
      }
      const auto indices = tokens(p->first, p->second).first;
      if (points > 0 && indices != points * offsets)
        return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> at offset " + std::to_string(at) + " needs " +
                            std::to_string(points * offsets) + " indices (" + std::to_string(points) + " points x " +
                            std::to_string(offsets) + " inputs), its <p> holds " + std::to_string(indices));
      at = end;
    }
  }
  return Status::success();
}

/// COLLADA elements whose content assimp reads as numbers hold numbers only: index lists (<p>,
/// <vcount>, <h>) digits and white space, transforms, colours and floats also signs, points and
/// exponents. assimp 5.2 loops without end (growing memory) on another character in an index
/// list, and throws and leaks what it had read on one in a <matrix> (both found by fuzz_mesh).
Status checkColladaNumberLists(const std::filesystem::path& path, const std::string& text) {
  struct Kind {
    const char* tag;
    const char* allowed;
    const char* what;
  };
  static const Kind kinds[] = {
      {"p", "0123456789 \t\r\n", "a digit"},         {"vcount", "0123456789 \t\r\n", "a digit"},
      {"h", "0123456789 \t\r\n", "a digit"},         {"matrix", "0123456789+-.eE \t\r\n", "part of a number"},
      {"translate", "0123456789+-.eE \t\r\n", "part of a number"}, {"rotate", "0123456789+-.eE \t\r\n", "part of a number"},
      {"scale", "0123456789+-.eE \t\r\n", "part of a number"},     {"lookat", "0123456789+-.eE \t\r\n", "part of a number"},
      {"skew", "0123456789+-.eE \t\r\n", "part of a number"},      {"bind_shape_matrix", "0123456789+-.eE \t\r\n", "part of a number"},
      {"color", "0123456789+-.eE \t\r\n", "part of a number"},     {"float", "0123456789+-.eE \t\r\n", "part of a number"}};
  for (const Kind& k : kinds) {
    const std::string tag = k.tag, open = "<" + tag, close = "</" + tag + ">";
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      const char next = at + open.size() < text.size() ? text[at + open.size()] : '\0';
      if (next != '>' && next != ' ' && next != '\t' && next != '\n' && next != '\r') continue;  // <param>, <float_array> ...
      const auto body = text.find('>', at);
      if (body == std::string::npos) break;
      if (text[body - 1] == '/') continue;  // <p/>
      const auto end = text.find(close, body);
      if (end == std::string::npos) break;  // assimp reports the truncated element
      const auto bad = text.find_first_not_of(k.allowed, body + 1);
      if (bad < end)
        return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> holds a character that is not " + k.what +
                            " at offset " + std::to_string(bad));
      at = end;
    }
  }
  return Status::success();
}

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
    if (ply->count("face") > options.maxTriangles)
      return Error::invalid(name + ": PLY announces " + std::to_string(ply->count("face")) +
                            " faces, more than the limit of " + std::to_string(options.maxTriangles));
    auto body = readFrom(path, ply->headerBytes, bytes);
    if (!body) return body.error();
    if (ply->format == PlyHeader::Format::Ascii) {
      if (auto st = checkTextBytes(path, *body, ply->headerBytes, true, "ASCII PLY body is not text"); !st) return st;
      if (auto st = checkAsciiPlyBody(path, *ply, *body); !st) return st;
    }
    return checkPlyMeshFaces(*ply, *body, ply->headerBytes, name);
  }
  if (ext == ".obj") {
    if (h.find('\0') != std::string::npos) return Error::parse(name + ": not a text OBJ file (binary data)");
    auto text = readFrom(path, 0, bytes);
    if (!text) return text.error();
    return checkObjIndices(path, *text);
  }
  if (h.find("<COLLADA") == std::string::npos) return Error::parse(name + ": not a COLLADA file (no <COLLADA> element)");
  auto text = readFrom(path, 0, bytes);
  if (!text) return text.error();
  if (auto st = checkTextBytes(path, *text, 0, false, "not well-formed XML (a control character)"); !st) return st;
  if (auto st = checkColladaReferences(path, *text); !st) return st;
  if (auto st = checkColladaAccessors(path, *text); !st) return st;
  if (auto st = checkColladaNumberLists(path, *text); !st) return st;
  if (auto st = checkColladaPrimitiveCounts(path, *text); !st) return st;
  return Status::success();
}

std::string binaryStl(const TriangleMesh& mesh) {
  std::string s(80, '\0');
  const std::string header = "WeldCell binary STL";
  std::memcpy(s.data(), header.data(), header.size());
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  auto put = [&s](const Eigen::Vector3d& v) {
    const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
    s.append(reinterpret_cast<const char*>(f), sizeof f);
  };
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    put(mesh.triangleNormal(i));
    for (int k = 0; k < 3; ++k) put(mesh.vertices[static_cast<std::size_t>(mesh.triangles[i][k])]);
    s.append(2, '\0');
  }
  return s;
}

std::string binaryPly(const TriangleMesh& mesh) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment WeldCell\nelement vertex " << mesh.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string s = h.str();
  for (const auto& v : mesh.vertices) s.append(reinterpret_cast<const char*>(v.data()), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) {
    s.push_back(static_cast<char>(3));
    const int idx[3] = {t[0], t[1], t[2]};
    s.append(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  return s;
}

void weld(TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto [it, inserted] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(v);
    remap[i] = it->second;
  }
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i u(remap[static_cast<std::size_t>(t[0])], remap[static_cast<std::size_t>(t[1])],
                            remap[static_cast<std::size_t>(t[2])]);
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) triangles.push_back(u);
  }
  mesh.vertices = std::move(kept);
  mesh.triangles = std::move(triangles);
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> e{".stl", ".obj", ".ply", ".dae"};
  return e;
}

Result<TriangleMesh> loadMesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string name = path.string();
  const std::string ext = lowerExtension(path);
  const auto& ok = supportedMeshExtensions();
  if (std::find(ok.begin(), ok.end(), ext) == ok.end())
    return Error::unsupported(name + ": unsupported mesh format '" + ext + "' (use STL, OBJ, PLY or DAE)");
  auto bytes = checkInputFile(path, "mesh", options.maxFileBytes);
  if (!bytes) return bytes.error();
  if (auto st = checkMeshContent(path, ext, *bytes, options); !st) return st.error();

  Assimp::Importer importer;
  restrictImporters(importer);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, options.ignoreColladaUpAxis);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(name, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                        aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  } catch (const std::exception& e) {
    return Error::parse(name + ": cannot read mesh: " + e.what());
  } catch (...) {
    return Error::parse(name + ": cannot read mesh: the reader failed");
  }
  if (scene == nullptr || scene->mRootNode == nullptr)
    return Error::parse(name + ": cannot read mesh: " + std::string(importer.GetErrorString()));
  if (const auto faces = countFaces(scene, scene->mRootNode, options.maxTriangles, 0); faces > options.maxTriangles)
    return Error::invalid(name + ": mesh has more than " + std::to_string(options.maxTriangles) + " triangles, over the limit");

  TriangleMesh mesh;
  if (!collect(scene, scene->mRootNode, Eigen::Matrix4d::Identity(), mesh, 0))
    return Error::parse(name + ": inconsistent mesh (bad index or node tree too deep)");
  if (mesh.triangles.empty()) return Error::parse(name + ": mesh has no triangles");
  if (mesh.triangles.size() > options.maxTriangles)
    return Error::invalid(name + ": mesh has " + std::to_string(mesh.triangles.size()) + " triangles, over the limit");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    auto& v = mesh.vertices[i];
    v = v.cwiseProduct(options.scale);
    if (!v.allFinite()) return Error::parse(name + ": mesh vertex " + std::to_string(i) + " is not finite (NaN or Inf)");
    if (v.cwiseAbs().maxCoeff() > kAbsurdMagnitude)
      return Error::invalid(name + ": mesh vertex " + std::to_string(i) + " lies " + std::to_string(v.cwiseAbs().maxCoeff()) +
                            " from the origin: absurd magnitude (limit 1e6)");
  }
  if (!mesh.isValid()) return Error::parse(name + ": mesh has non-finite vertices or bad indices");
  if (options.weldIdenticalVertices) weld(mesh);
  if (mesh.triangles.empty()) return Error::parse(name + ": mesh has only degenerate triangles");
  if (!mesh.isValid()) return Error::parse(name + ": mesh has non-finite vertices or bad indices");
  return mesh;
}

Status saveMesh(const std::filesystem::path& path, const TriangleMesh& mesh) {
  if (mesh.empty()) return Error::invalid(path.string() + ": refusing to write an empty mesh");
  const std::string ext = lowerExtension(path);
  if (ext == ".stl") return writeFileAtomically(path, binaryStl(mesh));
  if (ext == ".ply") return writeFileAtomically(path, binaryPly(mesh));
  return Error::unsupported(path.string() + ": cannot write mesh format '" + ext + "' (use .stl or .ply)");
}

}  // namespace weldcell::geometry
