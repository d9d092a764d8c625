// COLLADA checks before assimp 5.2 sees a file: each refuses a defect on which assimp was
// found (by fuzz_mesh) to loop, crash or leak.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include <iomanip>

#include "common/DecimalNumber.hpp"
#include "geometry/detail/MeshReaders.hpp"

namespace weldcell::geometry::detail {
namespace {

/// True when `<tag` found at `at` opens that element itself, not a longer name (<p> vs <param>).
bool opensElement(const std::string& text, std::size_t at, const std::string& tag) {
  const std::size_t after = at + tag.size() + 1;
  const char next = after < text.size() ? text[after] : '\0';
  return next == '>' || next == ' ' || next == '\t' || next == '\n' || next == '\r';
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
  // every <instance_...> names what it instantiates (assimp 5.2 throws on a missing url and leaks)
  for (auto at = text.find("<instance_"); at != std::string::npos; at = text.find("<instance_", at + 1)) {
    const auto nameEnd = text.find_first_of(" \t\r\n/>", at + 1);
    const auto tagEnd = text.find('>', at);
    if (nameEnd == std::string::npos || tagEnd == std::string::npos) break;
    const std::string tag = text.substr(at + 1, nameEnd - at - 1);
    // the instances assimp resolves (physics ones such as <instance_rigid_body> have no url)
    static const std::set<std::string> resolved{"instance_geometry", "instance_node",   "instance_visual_scene",
                                                "instance_controller", "instance_camera", "instance_light",
                                                "instance_effect",   "instance_material"};
    if (resolved.count(tag) == 0) continue;
    const std::string need = tag == "instance_material" ? "target" : "url";
    bool found = false;
    for (auto k = text.find(need + "=\"", at); k != std::string::npos && k < tagEnd; k = text.find(need + "=\"", k + 1))
      found = found || std::string_view(" \t\r\n").find(text[k - 1]) != std::string_view::npos;
    if (!found)
      return Error::parse(path.string() + ": malformed COLLADA: <" + tag.substr(0, 40) + "> at offset " + std::to_string(at) +
                          " has no " + need + " attribute");
  }
  const auto idList = attributeValues(text, "id");
  const std::set<std::string> ids(idList.begin(), idList.end());
  for (const std::string attribute : {"url", "source"})
    for (const auto& ref : attributeValues(text, attribute)) {
      // assimp 5.2 knows references into the file only and throws (and leaks) on any other
      if (ref.empty() || ref[0] != '#')
        return Error::parse(path.string() + ": malformed COLLADA: " + attribute + "=\"" + ref.substr(0, 60) +
                            "\" is not a reference into the file ('#id')");
      if (ids.count(ref.substr(1)) == 0)
        return Error::parse(path.string() + ": malformed COLLADA: " + attribute + "=\"" + ref.substr(0, 60) +
                            "\" names no element of the file (no id=\"" + ref.substr(1, 59) + "\")");
    }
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

/// The index list of a COLLADA <triangles>, <lines>, <polylist> or <polygons> holds exactly the
/// indices its count (or <vcount>) and its inputs announce: (vertices per primitive) x (largest
/// input offset + 1). assimp 5.2 throws on any other number of indices and leaks the mesh it had
/// read (found by fuzz_mesh).
Status checkColladaPrimitiveCounts(const std::filesystem::path& path, const std::string& text) {
  // the number of whole numbers in [from, to) and their sum; none when one is not a whole number
  // or is beyond the file's size (assimp's strtoul10 wraps such a count or index around)
  auto tokens = [&text](std::size_t from, std::size_t to) -> std::optional<std::pair<std::uint64_t, std::uint64_t>> {
    std::uint64_t n = 0, sum = 0;
    std::istringstream in(text.substr(from, to - from));
    for (std::string v; in >> v; ++n) {
      std::uint64_t x = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
      if (ec != std::errc() || end != v.data() + v.size() || x > text.size()) return std::nullopt;
      sum += x;  // at most (words) x (file size): no overflow for a file under 4 GB
    }
    return std::pair{n, sum};
  };
  // the content of the first <tag> inside [from, to), or nothing
  auto content = [&text](const std::string& tag, std::size_t from, std::size_t to) -> std::optional<std::pair<std::size_t, std::size_t>> {
    for (auto at = text.find("<" + tag, from); at != std::string::npos && at < to; at = text.find("<" + tag, at + 1)) {
      if (!opensElement(text, at, tag)) continue;
      const auto body = text.find('>', at);
      if (body == std::string::npos || body >= to) return std::nullopt;
      if (text[body - 1] == '/') return std::pair{body + 1, body + 1};
      const auto end = text.find("</" + tag + ">", body);
      if (end == std::string::npos || end > to) return std::nullopt;
      return std::pair{body + 1, end};
    }
    return std::nullopt;
  };
  // items each input can index: a <source> by its accessor's count, <vertices> by the fewest of
  // its inputs' sources
  std::map<std::string, std::uint64_t> items;
  for (auto at = text.find("<source"); at != std::string::npos; at = text.find("<source", at + 1)) {
    const auto id = tagAttribute(text, at, "id");
    const auto end = text.find("</source>", at);
    const auto acc = text.find("<accessor", at);
    if (!id || end == std::string::npos || acc == std::string::npos || acc > end) continue;
    if (const auto n = wholeNumber(tagAttribute(text, acc, "count"), 0)) items[*id] = *n;
  }
  for (auto at = text.find("<vertices"); at != std::string::npos; at = text.find("<vertices", at + 1)) {
    const auto id = tagAttribute(text, at, "id");
    const auto end = text.find("</vertices>", at);
    if (!id || end == std::string::npos) continue;
    for (auto in = text.find("<input", at); in != std::string::npos && in < end; in = text.find("<input", in + 1)) {
      const auto src = tagAttribute(text, in, "source");
      if (!src || src->size() < 2) continue;
      const auto it = items.find(src->substr(1));
      if (it == items.end()) continue;
      const auto mine = items.find(*id);
      items[*id] = mine == items.end() ? it->second : std::min(mine->second, it->second);
    }
  }
  // the <p> index lists of [from, to)
  auto indexLists = [&](std::size_t from, std::size_t to) {
    std::vector<std::pair<std::size_t, std::size_t>> lists;
    for (auto at = from; at < to;) {
      const auto p = content("p", at, to);
      if (!p) break;
      lists.push_back(*p);
      at = p->second + 1;
    }
    return lists;
  };
  for (const std::string tag : {"triangles", "lines", "polylist", "polygons"}) {
    for (auto at = text.find("<" + tag); at != std::string::npos; at = text.find("<" + tag, at + 1)) {
      if (!opensElement(text, at, tag)) continue;
      const auto end = text.find("</" + tag + ">", at);
      if (end == std::string::npos) break;  // assimp reports the truncated element
      const auto count = wholeNumber(tagAttribute(text, at, "count"), 0);
      if (!count) return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> at offset " + std::to_string(at) + " has a count that is not a whole number");
      std::uint64_t offsets = 1;
      struct Input {
        std::uint64_t offset, items;
        std::string semantic;
      };
      std::vector<Input> inputs;
      for (auto in = text.find("<input", at); in != std::string::npos && in < end; in = text.find("<input", in + 1)) {
        const auto offset = wholeNumber(tagAttribute(text, in, "offset"), 0);
        if (!offset || *offset > 1000) return Error::parse(path.string() + ": malformed COLLADA: <input> at offset " + std::to_string(in) + " has an unusable offset");
        offsets = std::max(offsets, *offset + 1);
        const auto src = tagAttribute(text, in, "source");
        if (!src || src->size() < 2) continue;
        if (const auto it = items.find(src->substr(1)); it != items.end())
          inputs.push_back({*offset, it->second, tagAttribute(text, in, "semantic").value_or("?")});
      }
      const auto lists = indexLists(at, end);
      const std::string where = path.string() + ": malformed COLLADA: <" + tag + "> at offset " + std::to_string(at);
      if (*count > text.size())
        return Error::parse(where + " announces " + std::to_string(*count) + " primitives, more than the file's bytes");
      if (tag == "polygons") {
        // assimp 5.2 reads a <ph>'s <p> as a polygon, then throws on its <h> and leaks the mesh
        for (auto ph = text.find("<ph", at); ph != std::string::npos && ph < end; ph = text.find("<ph", ph + 1))
          if (opensElement(text, ph, "ph"))
            return Error::unsupported(where + ": polygons with holes (<ph>) are not supported");
      }
      // assimp 5.2 (built with its debug checks) aborts unless the primitives its <p> lists make
      // are the count (lines excepted): one list for triangles and polylist, one per polygon
      // (fuzz_mesh: <triangles count="4"> without a <p>)
      const std::uint64_t listCount = lists.size();
      if (tag == "polygons" && listCount != *count)
        return Error::parse(where + " announces " + std::to_string(*count) + " polygons, it holds " + std::to_string(listCount) +
                            " <p> lists (one per polygon)");
      if ((tag == "triangles" || tag == "polylist") && (listCount > 1 || (*count > 0 && listCount == 0)))
        return Error::parse(where + " announces " + std::to_string(*count) + " primitives, it holds " + std::to_string(listCount) +
                            " <p> index lists (one expected)");
      std::uint64_t points = tag == "triangles" ? 3 * *count : 2 * *count;
      if (tag == "polylist") {
        const auto v = content("vcount", at, end);
        const auto vcount = v ? tokens(v->first, v->second) : std::pair<std::uint64_t, std::uint64_t>{0, 0};
        if (!vcount) return Error::parse(where + ": its <vcount> holds a value that is not a usable whole number");
        if (vcount->first != *count)
          return Error::parse(where + " announces " + std::to_string(*count) + " polygons, its <vcount> holds " +
                              std::to_string(vcount->first));
        points = vcount->second;
      }
      for (const auto& p : lists) {
        const auto list = tokens(p.first, p.second);
        if (!list) return Error::parse(where + ": its <p> holds an index that is not a usable whole number");
        const std::uint64_t indices = list->first;
        if (tag == "polygons" && indices % offsets != 0)
          return Error::parse(where + ": a <p> holds " + std::to_string(indices) + " indices, not a whole number of points of " +
                              std::to_string(offsets) + " inputs");
        if (tag != "polygons" && (tag != "lines" || points > 0) && indices != points * offsets)
          return Error::parse(where + " needs " + std::to_string(points * offsets) + " indices (" + std::to_string(points) +
                              " points x " + std::to_string(offsets) + " inputs), its <p> holds " + std::to_string(indices));
        // every index within the items of its input's source (assimp 5.2 throws "Invalid data
        // index" and leaks the mesh: fuzz_mesh)
        std::istringstream values(text.substr(p.first, p.second - p.first));
        std::uint64_t k = 0;
        for (std::string v; values >> v; ++k) {
          std::uint64_t index = 0;
          std::from_chars(v.data(), v.data() + v.size(), index);
          for (const Input& input : inputs)
            if (input.offset == k % offsets && index >= input.items)
              return Error::parse(where + ": index " + v.substr(0, 20) + " of input " + input.semantic + " is beyond its " +
                                  std::to_string(input.items) + " items");
        }
      }
      at = end;
    }
  }
  return Status::success();
}

/// The number of white-space separated words in text[begin, end).
std::size_t wordCount(const std::string& text, std::size_t begin, std::size_t end) {
  std::size_t words = 0;
  bool inWord = false;
  for (std::size_t i = begin; i < end; ++i) {
    const bool space = text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r';
    if (!space && !inWord) ++words;
    inWord = !space;
  }
  return words;
}

/// True when offset `at` lies inside a <light> element (whose colours have three values).
bool insideLight(const std::string& text, std::size_t at) {
  const auto open = text.rfind("<light", at);
  if (open == std::string::npos || !opensElement(text, open, "light")) return false;
  const auto close = text.rfind("</light>", at);
  return close == std::string::npos || close < open;
}

/// COLLADA elements whose content assimp reads as numbers hold numbers only: index lists (<p>,
/// <vcount>, <h>) digits and white space, transforms, colours and floats also signs, points and
/// exponents. assimp 5.2 loops without end (growing memory) on another character in an index
/// list, and throws and leaks what it had read on one in a <matrix> (both found by fuzz_mesh).
/// Transforms, colours and floats also hold as many values as assimp reads from them: it throws
/// on the missing one ("Cannot parse string \"\" as a real number") and leaks (fuzz_mesh: a
/// <matrix> of 15 values).
Status checkColladaNumberLists(const std::filesystem::path& path, const std::string& text) {
  static const char* const kIndex = "0123456789 \t\r\n";
  static const char* const kReal = "0123456789+-.eE \t\r\n";
  struct Kind {
    const char* tag;
    const char* allowed;
    const char* what;
    std::size_t values;  // at least this many (0: any number)
  };
  static const Kind kinds[] = {
      {"p", kIndex, "a digit", 0},           {"vcount", kIndex, "a digit", 0},     {"h", kIndex, "a digit", 0},
      {"matrix", kReal, "part of a number", 16}, {"translate", kReal, "part of a number", 3},
      {"rotate", kReal, "part of a number", 4},  {"scale", kReal, "part of a number", 3},
      {"lookat", kReal, "part of a number", 9},  {"skew", kReal, "part of a number", 7},
      {"bind_shape_matrix", kReal, "part of a number", 16}, {"color", kReal, "part of a number", 4},
      {"float", kReal, "part of a number", 1}};
  for (const Kind& k : kinds) {
    const std::string tag = k.tag, open = "<" + tag, close = "</" + tag + ">";
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      if (!opensElement(text, at, tag)) continue;  // <param>, <float_array> ...
      const auto body = text.find('>', at);
      if (body == std::string::npos) break;
      const bool empty = text[body - 1] == '/';  // <p/>
      const auto end = empty ? body : text.find(close, body);
      if (end == std::string::npos) break;  // assimp reports the truncated element
      const auto bad = empty ? std::string::npos : text.find_first_not_of(k.allowed, body + 1);
      if (bad < end)
        return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> holds a character that is not " + k.what +
                            " at offset " + std::to_string(bad));
      if (k.allowed == kReal && !empty) {
        // each value a number, not only its characters (fuzz_mesh: "..903862" in a <matrix>
        // made assimp 5.2 throw and leak)
        std::size_t w = body + 1;
        while (w < end) {
          while (w < end && std::strchr(" \t\r\n", text[w]) != nullptr) ++w;
          const std::size_t wEnd = std::min(end, text.find_first_of(" \t\r\n", w));
          double value = 0;
          if (w < wEnd && !parseDecimal(std::string_view(text).substr(w, wEnd - w), value))
            return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> holds '" + text.substr(w, std::min<std::size_t>(wEnd - w, 20)) +
                                "', which is not a number, at offset " + std::to_string(w));
          w = wEnd;
        }
      }
      std::size_t needed = k.values;
      if (tag == "color" && insideLight(text, at)) needed = 3;
      if (needed > 0) {
        const std::size_t have = empty ? 0 : wordCount(text, body + 1, end);
        if (have < needed)
          return Error::parse(path.string() + ": malformed COLLADA: <" + tag + "> at offset " + std::to_string(at) +
                              " holds " + std::to_string(have) + " values, " + std::to_string(needed) + " needed");
      }
      at = end;
    }
  }
  return Status::success();
}

/// XML 1.0 allows no C0 control character but tab, line feed and carriage return (assimp 5.2's
/// COLLADA reader loops without end, growing memory, on one inside a <p> index list).
Status checkColladaControlCharacters(const std::filesystem::path& path, const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      std::ostringstream m;
      m << path.string() << ": not well-formed XML (a control character): byte 0x" << std::hex << std::setw(2)
        << std::setfill('0') << static_cast<int>(c) << std::dec << " at offset " << i;
      return Error::parse(m.str());
    }
  }
  return Status::success();
}

}  // namespace

Status checkColladaContent(const std::filesystem::path& path, const std::string& text) {
  if (text.substr(0, 64u << 10).find("<COLLADA") == std::string::npos)
    return Error::parse(path.string() + ": not a COLLADA file (no <COLLADA> element)");
  if (auto st = checkColladaControlCharacters(path, text); !st) return st;
  if (auto st = checkColladaReferences(path, text); !st) return st;
  if (auto st = checkColladaAccessors(path, text); !st) return st;
  if (auto st = checkColladaNumberLists(path, text); !st) return st;
  return checkColladaPrimitiveCounts(path, text);
}

}  // namespace weldcell::geometry::detail
