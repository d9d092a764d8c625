#include "common/PlyHeader.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "common/HeaderLines.hpp"

namespace weldcell {

int plyTypeBytes(std::string_view t) {
  static const std::map<std::string, int, std::less<>> sizes{
      {"char", 1},   {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},     {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

std::uint64_t PlyHeader::count(std::string_view name) const {
  const PlyElement* e = element(name);
  return e != nullptr ? e->count : 0;
}

const PlyElement* PlyHeader::element(std::string_view name) const {
  for (const auto& e : elements)
    if (e.name == name) return &e;
  return nullptr;
}

bool PlyElement::hasProperty(std::string_view property) const {
  return std::any_of(properties.begin(), properties.end(), [&](const PlyProperty& p) { return p.name == property; });
}

Result<PlyHeader> parsePlyHeader(std::string_view head, std::uint64_t fileBytes, std::uint64_t maxCount,
                                 const std::string& file) {
  auto bad = [&file](const std::string& why) { return Error::parse(file + ": malformed PLY header: " + why); };
  if (head.substr(0, 3) != "ply") return Error::parse(file + ": not a PLY file (no 'ply' magic line)");
  PlyHeader h;
  header_text::HeaderLines lines(head);
  bool formatSeen = false;
  int commentLine = 0;  // a comment or obj_info since the last element line
  while (true) {
    const auto next = lines.next();
    if (!next) return bad("no 'end_header' in the first " + std::to_string(head.size()) + " bytes (truncated?)");
    const std::string& line = *next;
    const int lineNo = lines.lineNo();
    if (line.find('\0') != std::string::npos) return bad("NUL byte in line " + std::to_string(lineNo));
    const auto w = header_text::words(line);
    const std::string where = "line " + std::to_string(lineNo) + " '" + line.substr(0, 60) + "'";
    if (lineNo == 1) {
      if (w.size() != 1 || w[0] != "ply") return bad(where + ": the first line must be 'ply'");
      continue;
    }
    if (w.empty()) continue;
    if (w[0] == "comment" || w[0] == "obj_info") {
      if (!h.elements.empty() && commentLine == 0) commentLine = lineNo;
      continue;
    }
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3) return bad(where + ": expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (w[1] == "ascii") h.format = PlyHeader::Format::Ascii;
      else if (w[1] == "binary_little_endian") h.format = PlyHeader::Format::BinaryLittleEndian;
      else if (w[1] == "binary_big_endian") h.format = PlyHeader::Format::BinaryBigEndian;
      else return bad(where + ": unknown format '" + w[1] + "'");
      formatSeen = true;
      continue;
    }
    if (w[0] == "element") {
      if (w.size() != 3) return bad(where + ": expected 'element <name> <count>'");
      std::uint64_t n = 0;
      if (!header_text::parseCount(w[2], n)) return bad(where + ": the count is not a non-negative integer");
      if (n > maxCount)
        return Error::invalid(file + ": PLY element '" + w[1] + "' has " + w[2] + " items, more than the limit of " +
                              std::to_string(maxCount));
      h.elements.push_back({w[1], n, 0, 0, {}, 0});
      commentLine = 0;
      continue;
    }
    if (w[0] == "property") {
      if (h.elements.empty()) return bad(where + ": property before any element");
      auto& e = h.elements.back();
      if (commentLine != 0 && e.commentAmidPropertiesLine == 0) e.commentAmidPropertiesLine = commentLine;
      if (w.size() == 5 && w[1] == "list") {
        const int c = plyTypeBytes(w[2]);
        if (c == 0 || plyTypeBytes(w[3]) == 0) return bad(where + ": unknown list type");
        e.listCountBytes += static_cast<std::uint64_t>(c);
        e.properties.push_back({w[4], w[3], w[2]});
        continue;
      }
      if (w.size() != 3 || plyTypeBytes(w[1]) == 0) return bad(where + ": expected 'property <type> <name>'");
      e.fixedBytes += static_cast<std::uint64_t>(plyTypeBytes(w[1]));
      e.properties.push_back({w[2], w[1], ""});
      continue;
    }
    return bad(where + ": unknown keyword '" + w[0] + "'");
  }
  if (!formatSeen) return bad("no 'format' line");
  for (const auto& e : h.elements)
    if (e.count > 0 && e.properties.empty())
      return bad("element '" + e.name + "' announces " + std::to_string(e.count) + (e.count == 1 ? " item" : " items") +
                 " but has no property");
  h.headerBytes = lines.offset();
  if (h.format != PlyHeader::Format::Ascii) {
    // lower bound of the body: every item's scalars and list counts (lists may be empty)
    long double need = 0;
    for (const auto& e : h.elements) need += static_cast<long double>(e.count) * static_cast<long double>(e.fixedBytes + e.listCountBytes);
    const long double have = static_cast<long double>(fileBytes) - static_cast<long double>(h.headerBytes);
    if (need > have) {
      std::ostringstream m;
      m << file << ": truncated binary PLY: the header announces at least " << static_cast<double>(need)
        << " bytes of data, the file has " << static_cast<double>(have < 0 ? 0 : have);
      return Error::parse(m.str());
    }
  }
  return h;
}

}  // namespace weldcell
