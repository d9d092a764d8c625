// WeldCell's COLLADA reader, part one: a <geometry>'s sources, vertices and primitives.
#include "geometry/detail/ColladaGeometry.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <memory>
#include <cstring>
#include <limits>
#include <optional>

#include "common/DecimalNumber.hpp"

namespace weldcell::geometry::detail {
namespace ColladaGeometry {

using tinyxml2::XMLElement;

bool isXmlSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Calls `word` for every white-space separated word of the element's text children; stops
/// when it returns false.
template <class F>
bool forEachWord(const XMLElement* e, F&& word) {
  for (const tinyxml2::XMLNode* n = e->FirstChild(); n != nullptr; n = n->NextSibling()) {
    const tinyxml2::XMLText* t = n->ToText();
    if (t == nullptr || t->Value() == nullptr) continue;
    const std::string_view text(t->Value());
    std::size_t at = 0;
    while (at < text.size()) {
      while (at < text.size() && isXmlSpace(text[at])) ++at;
      const std::size_t b = at;
      while (at < text.size() && !isXmlSpace(text[at])) ++at;
      if (at > b && !word(text.substr(b, at - b))) return false;
    }
  }
  return true;
}

}  // namespace ColladaGeometry

std::string printable(std::string_view w, std::size_t limit) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < w.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(w[i]);
    if (c >= 0x20 && c < 0x7f) {
      s.push_back(static_cast<char>(c));
    } else {
      s += "\\x";
      s.push_back(hex[c >> 4]);
      s.push_back(hex[c & 15]);
    }
  }
  return w.size() > limit ? s + "..." : s;
}

namespace ColladaGeometry {

std::string quoted(std::string_view w) { return "'" + printable(w) + "'"; }

const char* attr(const XMLElement* e, const char* name) { return e->Attribute(name); }

bool named(const XMLElement* e, const char* tag) { return std::strcmp(e->Name(), tag) == 0; }

/// A position <source> read through its accessor, nothing copied: a position is fetched when a
/// triangle uses it (many sources may read one large array).
struct PositionView {
  std::shared_ptr<const std::vector<double>> values;
  const XMLElement* source = nullptr;
  std::uint64_t count = 0, offset = 0, stride = 3;
  std::array<std::uint64_t, 3> sub{0, 1, 2};

  [[nodiscard]] Eigen::Vector3d at(std::uint64_t i) const {
    const std::uint64_t base = offset + i * stride;
    return {(*values)[static_cast<std::size_t>(base + sub[0])], (*values)[static_cast<std::size_t>(base + sub[1])],
            (*values)[static_cast<std::size_t>(base + sub[2])]};
  }
};

/// The values of a <float_array>, read once per file.
Result<std::shared_ptr<const std::vector<double>>> arrayValues(ColladaFile& file, const XMLElement* array) {
  if (const auto it = file.arrays.find(array); it != file.arrays.end()) return it->second;
  auto values = readNumbers(file, array);
  if (!values) return values.error();
  auto announced = wholeAttribute(file, array, "count", values->size(), std::numeric_limits<std::uint32_t>::max());
  if (!announced) return announced.error();
  if (*announced > values->size())
    return file.malformed(array, "announces " + std::to_string(*announced) + " values and holds " + std::to_string(values->size()));
  values->resize(static_cast<std::size_t>(*announced));
  auto shared = std::make_shared<const std::vector<double>>(std::move(*values));
  file.arrays.emplace(array, shared);
  return shared;
}

/// The positions a <source> holds through its accessor (3 values each).
Result<PositionView> positionsOf(ColladaFile& file, const XMLElement* source) {
  const XMLElement* common = source->FirstChildElement("technique_common");
  const XMLElement* accessor = common != nullptr ? common->FirstChildElement("accessor") : nullptr;
  if (accessor == nullptr) return file.malformed(source, "a position source without <technique_common><accessor>");
  auto array = file.resolve(accessor, "source", "float_array");
  if (!array) return array.error();
  PositionView view;
  view.source = source;
  auto values = arrayValues(file, *array);
  if (!values) return values.error();
  view.values = *values;
  // the accessor's params say which of the stride's values are X, Y and Z
  std::vector<std::string> params;
  for (const XMLElement* p = accessor->FirstChildElement("param"); p != nullptr; p = p->NextSiblingElement("param"))
    params.emplace_back(attr(p, "name") != nullptr ? attr(p, "name") : "");
  bool byName = true;
  for (std::size_t k = 0; k < 3; ++k) {
    const char* want = k == 0 ? "X" : k == 1 ? "Y" : "Z";
    const auto it = std::find(params.begin(), params.end(), want);
    if (it == params.end()) byName = false;
    else view.sub[k] = static_cast<std::uint64_t>(it - params.begin());
  }
  if (!byName) {
    if (!params.empty() && params.size() < 3)
      return file.malformed(accessor, "positions need 3 parameters, the accessor has " + std::to_string(params.size()));
    view.sub = {0, 1, 2};
  }
  auto count = wholeAttribute(file, accessor, "count", 0, std::numeric_limits<std::uint32_t>::max());
  if (!count) return count.error();
  auto stride = wholeAttribute(file, accessor, "stride", 1, 1u << 16);
  if (!stride) return stride.error();
  auto offset = wholeAttribute(file, accessor, "offset", 0, std::numeric_limits<std::uint32_t>::max());
  if (!offset) return offset.error();
  const std::uint64_t width = std::max<std::uint64_t>(*std::max_element(view.sub.begin(), view.sub.end()) + 1, params.size());
  if (*stride < width)
    return file.malformed(accessor, "a stride of " + std::to_string(*stride) + " for " + std::to_string(width) + " values per position");
  view.count = *count;
  view.offset = *offset;
  view.stride = *stride;
  if (view.count == 0) return view;
  const std::uint64_t last = view.offset + (view.count - 1) * view.stride + width;  // < 2^32 + 2^48 + 2^16: no overflow
  if (last > view.values->size())
    return file.malformed(accessor, "reads " + std::to_string(last) + " values of '#" + printable(attr(*array, "id"), 40) +
                                        "', which holds " + std::to_string(view.values->size()));
  return view;
}

/// A primitive element's inputs: how many indices one corner takes and which is the vertex's.
struct Corners {
  std::uint64_t stride = 1;
  std::uint64_t vertexOffset = 0;
};

Result<Corners> cornersOf(const ColladaFile& file, const XMLElement* primitive, const XMLElement* vertices) {
  Corners c;
  bool vertex = false;
  std::uint64_t maxOffset = 0;
  for (const XMLElement* in = primitive->FirstChildElement("input"); in != nullptr; in = in->NextSiblingElement("input")) {
    auto offset = wholeAttribute(file, in, "offset", 0, 1024);
    if (!offset) return offset.error();
    maxOffset = std::max(maxOffset, *offset);
    const char* semantic = attr(in, "semantic");
    if (semantic == nullptr || std::strcmp(semantic, "VERTEX") != 0) continue;
    auto target = file.resolve(in, "source", "vertices");
    if (!target) return target.error();
    if (*target != vertices) return file.malformed(in, "the VERTEX input names another mesh's <vertices>");
    vertex = true;
    c.vertexOffset = *offset;
  }
  if (!vertex) return file.malformed(primitive, "no VERTEX input (which corner is where)");
  c.stride = maxOffset + 1;
  return c;
}

/// Reads a mesh's primitives into triangles over `positions`.
class PrimitiveReader {
 public:
  PrimitiveReader(ColladaFile& file, const PositionView& positions, std::vector<Eigen::Vector3i>& out)
      : file_(file), positions_(positions), out_(out) {}

  Status read(const XMLElement* primitive, const XMLElement* vertices) {
    const std::string_view tag = primitive->Name();
    auto corners = cornersOf(file_, primitive, vertices);
    if (!corners) return corners.error();
    corners_ = *corners;
    auto count = wholeAttribute(file_, primitive, "count", std::numeric_limits<std::uint64_t>::max(),
                                std::numeric_limits<std::uint32_t>::max());
    if (!count) return count.error();
    if (*count == std::numeric_limits<std::uint64_t>::max()) return file_.malformed(primitive, "no count attribute");
    if (*count == 0) return Status::success();
    if (tag == "triangles") return triangles(primitive, *count);
    if (tag == "polylist") return polylist(primitive, *count);
    return polygonLists(primitive, *count, tag == "trifans" ? Kind::Fan : tag == "tristrips" ? Kind::Strip : Kind::Polygon);
  }

 private:
  enum class Kind { Polygon, Fan, Strip };

  Result<std::vector<std::uint32_t>> indexList(const XMLElement* p, std::uint64_t need, const XMLElement* primitive,
                                               const std::string& what) {
    if (p == nullptr) return file_.malformed(primitive, "announces " + what + ", it has no <p> index list");
    auto idx = readIndices(file_, p);
    if (!idx) return idx.error();
    if (idx->size() < need)
      return file_.malformed(primitive, "needs " + std::to_string(need) + " indices (" + what + " x " +
                                            std::to_string(corners_.stride) + " inputs), its <p> holds " + std::to_string(idx->size()));
    return idx;
  }

  /// The vertex of corner `k` of a <p>, checked against the positions.
  Result<int> vertexAt(const std::vector<std::uint32_t>& idx, std::uint64_t k, const XMLElement* p) const {
    const std::uint32_t v = idx[static_cast<std::size_t>(k * corners_.stride + corners_.vertexOffset)];
    if (v >= positions_.count)
      return file_.malformed(p, "corner " + std::to_string(k) + " names vertex " + std::to_string(v) + ", beyond the " +
                                    std::to_string(positions_.count) + " positions of the mesh");
    return static_cast<int>(v);
  }

  Status charge(std::uint64_t triangles, const XMLElement* at) {
    file_.geometryTriangles += triangles;
    if (file_.geometryTriangles > file_.options->maxTriangles)
      return file_.malformed(at, "the file's geometries hold more than " + std::to_string(file_.options->maxTriangles) +
                                     " triangles, over the limit");
    return Status::success();
  }

  Status triangles(const XMLElement* primitive, std::uint64_t count) {
    if (auto st = charge(count, primitive); !st) return st;
    const XMLElement* p = primitive->FirstChildElement("p");
    auto idx = indexList(p, count * 3 * corners_.stride, primitive, std::to_string(count * 3) + " corners");
    if (!idx) return idx.error();
    out_.reserve(out_.size() + static_cast<std::size_t>(count));
    for (std::uint64_t t = 0; t < count; ++t) {
      Eigen::Vector3i tri;
      for (int k = 0; k < 3; ++k) {
        auto v = vertexAt(*idx, 3 * t + static_cast<std::uint64_t>(k), p);
        if (!v) return v.error();
        tri[k] = *v;
      }
      out_.push_back(tri);
    }
    return Status::success();
  }

  Status polylist(const XMLElement* primitive, std::uint64_t count) {
    const XMLElement* vc = primitive->FirstChildElement("vcount");
    if (vc == nullptr) return file_.malformed(primitive, "no <vcount> (the corners of each polygon)");
    auto vcount = readIndices(file_, vc);
    if (!vcount) return vcount.error();
    if (vcount->size() < count)
      return file_.malformed(primitive, "announces " + std::to_string(count) + " polygons, its <vcount> holds " +
                                            std::to_string(vcount->size()));
    std::uint64_t cornerCount = 0, triangleCount = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t n = (*vcount)[static_cast<std::size_t>(i)];
      cornerCount += n;
      if (n >= 3) triangleCount += n - 2;
    }
    if (auto st = charge(triangleCount, primitive); !st) return st;
    const XMLElement* p = primitive->FirstChildElement("p");
    auto idx = indexList(p, cornerCount * corners_.stride, primitive, std::to_string(cornerCount) + " corners");
    if (!idx) return idx.error();
    std::uint64_t at = 0;
    std::vector<int> polygon;
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t n = (*vcount)[static_cast<std::size_t>(i)];
      polygon.clear();
      for (std::uint64_t k = 0; k < n; ++k) {
        auto v = vertexAt(*idx, at + k, p);
        if (!v) return v.error();
        polygon.push_back(*v);
      }
      at += n;
      if (n >= 3)
        if (auto st = triangulate(polygon, p); !st) return st;
    }
    return Status::success();
  }

  Status polygonLists(const XMLElement* primitive, std::uint64_t count, Kind kind) {
    if (kind == Kind::Polygon && primitive->FirstChildElement("ph") != nullptr)
      return file_.malformed(primitive->FirstChildElement("ph"), "polygons with holes (<ph>) are not supported");
    std::uint64_t lists = 0;
    std::vector<int> polygon;
    for (const XMLElement* p = primitive->FirstChildElement("p"); p != nullptr && lists < count; p = p->NextSiblingElement("p"), ++lists) {
      auto idx = readIndices(file_, p);
      if (!idx) return idx.error();
      if (idx->size() % corners_.stride != 0)
        return file_.malformed(p, "holds " + std::to_string(idx->size()) + " indices, not a whole number of corners of " +
                                      std::to_string(corners_.stride) + " inputs");
      const std::uint64_t n = idx->size() / corners_.stride;
      if (n < 3) continue;  // a point or a line
      if (auto st = charge(n - 2, p); !st) return st;
      polygon.clear();
      for (std::uint64_t k = 0; k < n; ++k) {
        auto v = vertexAt(*idx, k, p);
        if (!v) return v.error();
        polygon.push_back(*v);
      }
      if (kind == Kind::Polygon) {
        if (auto st = triangulate(polygon, p); !st) return st;
      } else {
        for (std::size_t k = 2; k < polygon.size(); ++k) {
          if (kind == Kind::Fan)
            out_.emplace_back(polygon[0], polygon[k - 1], polygon[k]);
          else if (k % 2 == 0)
            out_.emplace_back(polygon[k - 2], polygon[k - 1], polygon[k]);
          else  // every other triangle of a strip turns the other way round
            out_.emplace_back(polygon[k - 1], polygon[k - 2], polygon[k]);
        }
      }
    }
    if (lists < count)
      return file_.malformed(primitive, "announces " + std::to_string(count) + " primitives, it holds " + std::to_string(lists) +
                                            " <p> lists (one each)");
    return Status::success();
  }

  /// Triangulates the polygon on its own corners' positions, then names the mesh's vertices.
  Status triangulate(const std::vector<int>& polygon, const XMLElement* p) {
    corners3d_.clear();
    local_.clear();
    for (const int v : polygon) {
      local_.push_back(static_cast<int>(corners3d_.size()));
      corners3d_.push_back(positions_.at(static_cast<std::uint64_t>(v)));
    }
    triangles_.clear();
    const auto why = triangulatePolygon(corners3d_, local_, triangles_, file_.earClipping);
    if (why != Triangulation::Done)
      return Error::invalid(file_.name + ": COLLADA: " + triangulationError(why, describe(p), polygon.size()));
    for (const auto& t : triangles_)
      out_.emplace_back(polygon[static_cast<std::size_t>(t[0])], polygon[static_cast<std::size_t>(t[1])],
                        polygon[static_cast<std::size_t>(t[2])]);
    return Status::success();
  }

  ColladaFile& file_;
  const PositionView& positions_;
  std::vector<Eigen::Vector3i>& out_;
  Corners corners_{};
  std::vector<Eigen::Vector3d> corners3d_;  // a polygon's corners, for its triangulation
  std::vector<int> local_;
  std::vector<Eigen::Vector3i> triangles_;
};

/// The positions the triangles use, in the source's order, the triangles renumbered onto them.
/// O(t log t) in the triangles, whatever the size of the source (many geometries may share one).
Result<std::vector<Eigen::Vector3d>> usedPositions(const ColladaFile& file, const PositionView& all,
                                                   std::vector<Eigen::Vector3i>& triangles) {
  std::vector<int> used;
  used.reserve(3 * triangles.size());
  for (const auto& t : triangles) used.insert(used.end(), t.data(), t.data() + 3);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(used.size());
  for (const int i : used) {
    kept.push_back(all.at(static_cast<std::uint64_t>(i)));
    if (!kept.back().allFinite())
      return file.malformed(all.source, "position " + std::to_string(i) + " is not finite (NaN or infinity)");
  }
  for (auto& t : triangles)
    for (int k = 0; k < 3; ++k) t[k] = static_cast<int>(std::lower_bound(used.begin(), used.end(), t[k]) - used.begin());
  return kept;
}

}  // namespace ColladaGeometry

using namespace ColladaGeometry;

std::string describe(const XMLElement* e) {
  std::string s = "line " + std::to_string(e->GetLineNum()) + ": <" + printable(e->Name(), 40);
  for (const char* key : {"id", "name", "sid"})
    if (const char* v = e->Attribute(key)) {
      s += std::string(" ") + key + "=\"" + printable(v, 40) + "\"";
      break;
    }
  return s + ">";
}

Error ColladaFile::malformed(const XMLElement* at, const std::string& problem) const {
  return Error::parse(name + ": malformed COLLADA: " + describe(at) + ": " + problem);
}

Result<const XMLElement*> ColladaFile::resolve(const XMLElement* at, const char* attribute, const char* expectedTag) const {
  const char* ref = at->Attribute(attribute);
  if (ref == nullptr) return malformed(at, std::string("no ") + attribute + " attribute (what it refers to)");
  if (ref[0] != '#')
    return malformed(at, std::string(attribute) + "=" + quoted(ref) + " is not a reference into the file ('#id')");
  const XMLElement* target = byId(ref + 1);
  if (target == nullptr) return malformed(at, std::string(attribute) + "=" + quoted(ref) + " names no element of the file");
  if (!named(target, expectedTag))
    return malformed(at, std::string(attribute) + "=" + quoted(ref) + " names a <" + printable(target->Name(), 40) + ">, not a <" +
                             expectedTag + ">");
  return target;
}

const XMLElement* ColladaFile::byId(std::string_view id) const {
  const auto it = std::lower_bound(ids.begin(), ids.end(), id, [](const auto& e, std::string_view k) { return e.first < k; });
  return it != ids.end() && it->first == id ? it->second : nullptr;
}

Result<std::vector<double>> readNumbers(const ColladaFile& file, const XMLElement* e) {
  std::vector<double> values;
  std::string bad;
  forEachWord(e, [&](std::string_view w) {
    double v = 0;
    if (!parseDecimal(w, v)) {
      bad = quoted(w);
      return false;
    }
    values.push_back(v);
    return true;
  });
  if (!bad.empty()) return file.malformed(e, "value " + std::to_string(values.size()) + ", " + bad + ", is not a number");
  return values;
}

Result<std::vector<std::uint32_t>> readIndices(const ColladaFile& file, const XMLElement* e) {
  std::vector<std::uint32_t> values;
  std::string bad;
  forEachWord(e, [&](std::string_view w) {
    std::uint32_t v = 0;
    const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) {
      bad = quoted(w);
      return false;
    }
    values.push_back(v);
    return true;
  });
  if (!bad.empty())
    return file.malformed(e, "value " + std::to_string(values.size()) + ", " + bad + ", is not a whole number below 2^32");
  return values;
}

Result<std::uint64_t> wholeAttribute(const ColladaFile& file, const XMLElement* e, const char* name, std::uint64_t fallback,
                                     std::uint64_t limit) {
  const char* text = e->Attribute(name);
  if (text == nullptr) return fallback;
  const std::string_view w(text);
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || p != w.data() + w.size() || w.empty())
    return file.malformed(e, std::string(name) + "=" + quoted(w) + " is not a whole number");
  if (v > limit) return file.malformed(e, std::string(name) + "=" + quoted(w) + " is over " + std::to_string(limit));
  return v;
}

Result<ColladaMesh> readColladaGeometry(ColladaFile& file, const XMLElement* geometry) {
  ColladaMesh mesh;
  const XMLElement* m = geometry->FirstChildElement("mesh");
  if (m == nullptr) return mesh;  // <convex_mesh>, <spline>, <brep>: no triangles
  const XMLElement* vertices = m->FirstChildElement("vertices");
  const XMLElement* firstPrimitive = nullptr;
  for (const XMLElement* e = m->FirstChildElement(); e != nullptr && firstPrimitive == nullptr; e = e->NextSiblingElement())
    if (!named(e, "source") && !named(e, "vertices") && !named(e, "extra")) firstPrimitive = e;
  if (vertices == nullptr) {
    if (firstPrimitive == nullptr) return mesh;  // an empty mesh
    return file.malformed(m, "primitives without <vertices> (no positions)");
  }
  const XMLElement* position = nullptr;
  for (const XMLElement* in = vertices->FirstChildElement("input"); in != nullptr && position == nullptr;
       in = in->NextSiblingElement("input"))
    if (const char* s = in->Attribute("semantic"); s != nullptr && std::strcmp(s, "POSITION") == 0) position = in;
  if (position == nullptr) return file.malformed(vertices, "no POSITION input");
  auto source = file.resolve(position, "source", "source");
  if (!source) return source.error();
  auto positions = positionsOf(file, *source);
  if (!positions) return positions.error();
  PrimitiveReader reader(file, *positions, mesh.triangles);
  for (const XMLElement* e = m->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string_view tag = e->Name();
    if (tag == "triangles" || tag == "polylist" || tag == "polygons" || tag == "trifans" || tag == "tristrips")
      if (auto st = reader.read(e, vertices); !st) return st.error();
    // <lines>, <linestrips>, <source>, <vertices>, <extra>: no triangles
  }
  auto used = usedPositions(file, *positions, mesh.triangles);
  if (!used) return used.error();
  mesh.positions = std::move(*used);
  return mesh;
}

}  // namespace weldcell::geometry::detail
