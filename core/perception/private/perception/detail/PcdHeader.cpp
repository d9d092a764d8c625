#include "perception/detail/PcdHeader.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "common/HeaderLines.hpp"

namespace weldcell::perception::detail {
namespace {

using header_text::parseCount;

}  // namespace

Result<PcdHeader> parsePcdHeader(std::string_view head, std::uint64_t fileBytes, std::uint64_t maxPoints,
                                 const std::string& file) {
  auto bad = [&file](const std::string& why) { return Error::parse(file + ": malformed PCD header: " + why); };
  PcdHeader h;
  std::vector<std::string> fields, types;
  std::vector<std::uint64_t> sizes, counts;
  bool widthSeen = false, pointsSeen = false, dataSeen = false;
  header_text::HeaderLines lines(head);
  while (!dataSeen) {
    const auto next = lines.next();
    if (!next)
      return bad("no DATA line in the first " + std::to_string(head.size()) + " bytes (truncated, or not a PCD file)");
    const std::string& line = *next;
    const int lineNo = lines.lineNo();
    if (line.find('\0') != std::string::npos) return bad("binary data in header line " + std::to_string(lineNo));
    const auto w = header_text::words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string where = "line " + std::to_string(lineNo) + " (" + w[0] + ")";
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    if (w[0] == "VERSION" || w[0] == "VIEWPOINT") continue;
    if (w[0] == "FIELDS") {
      fields = rest;
    } else if (w[0] == "TYPE") {
      types = rest;
    } else if (w[0] == "SIZE" || w[0] == "COUNT") {
      auto& v = w[0] == "SIZE" ? sizes : counts;
      v.clear();
      for (const auto& x : rest) {
        std::uint64_t n = 0;
        if (!parseCount(x, n)) return bad(where + ": '" + x + "' is not a non-negative integer");
        v.push_back(n);
      }
    } else if (w[0] == "WIDTH" || w[0] == "HEIGHT" || w[0] == "POINTS") {
      std::uint64_t n = 0;
      if (rest.size() != 1 || !parseCount(rest[0], n)) return bad(where + ": expected one non-negative integer");
      if (n > maxPoints)
        return Error::invalid(file + ": PCD " + w[0] + " " + rest[0] + " is more than the limit of " +
                              std::to_string(maxPoints) + " points");
      if (w[0] == "WIDTH") h.width = n, widthSeen = true;
      else if (w[0] == "HEIGHT") h.height = n;
      else h.points = n, pointsSeen = true;
    } else if (w[0] == "DATA") {
      if (rest.size() != 1) return bad(where + ": expected ascii, binary or binary_compressed");
      if (rest[0] == "ascii") h.data = PcdHeader::Data::Ascii;
      else if (rest[0] == "binary") h.data = PcdHeader::Data::Binary;
      else if (rest[0] == "binary_compressed") h.data = PcdHeader::Data::BinaryCompressed;
      else return bad(where + ": unknown DATA '" + rest[0] + "'");
      dataSeen = true;
    } else {
      return bad(where + ": unknown keyword");
    }
  }
  h.headerBytes = lines.offset();
  if (fields.empty()) return bad("no FIELDS");
  if (!widthSeen) return bad("no WIDTH");
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (sizes.size() != fields.size() || types.size() != fields.size() || counts.size() != fields.size())
    return bad("FIELDS (" + std::to_string(fields.size()) + "), SIZE (" + std::to_string(sizes.size()) + "), TYPE (" +
               std::to_string(types.size()) + ") and COUNT (" + std::to_string(counts.size()) + ") differ in length");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::uint64_t s = sizes[i];
    const std::string& t = types[i];
    if (s != 1 && s != 2 && s != 4 && s != 8) return bad("field '" + fields[i] + "' has SIZE " + std::to_string(s));
    if (t != "I" && t != "U" && t != "F") return bad("field '" + fields[i] + "' has TYPE '" + t + "' (use I, U or F)");
    if (t == "F" && s != 4 && s != 8) return bad("float field '" + fields[i] + "' has SIZE " + std::to_string(s));
    if (counts[i] == 0 || counts[i] > 4096) return bad("field '" + fields[i] + "' has COUNT " + std::to_string(counts[i]));
    h.fields.push_back({fields[i], s, t[0], counts[i], h.pointBytes});
    h.pointBytes += s * counts[i];
  }
  for (const char* c : {"x", "y", "z"})
    if (std::find(fields.begin(), fields.end(), c) == fields.end()) return Error::parse(file + ": the cloud has no x, y, z fields");
  h.hasXyz = true;
  if (h.height == 0 || h.width == 0) return Error::parse(file + ": the file holds no points (WIDTH or HEIGHT 0)");
  if (h.width > maxPoints / h.height)
    return Error::invalid(file + ": PCD WIDTH x HEIGHT is more than the limit of " + std::to_string(maxPoints) + " points");
  const std::uint64_t n = h.width * h.height;
  if (pointsSeen && h.points != n)
    return bad("POINTS " + std::to_string(h.points) + " differs from WIDTH x HEIGHT = " + std::to_string(n));
  h.points = n;
  const std::uint64_t body = fileBytes - std::min<std::uint64_t>(fileBytes, h.headerBytes);
  const std::uint64_t need = n * h.pointBytes;
  if (h.data == PcdHeader::Data::Binary && body < need)
    return Error::parse(file + ": truncated binary PCD: " + std::to_string(n) + " points need " + std::to_string(need) +
                        " bytes of data, the file has " + std::to_string(body));
  if (h.data == PcdHeader::Data::BinaryCompressed) {
    if (body < 8 || head.size() < h.headerBytes + 8)
      return Error::parse(file + ": truncated compressed PCD: no size fields after the header");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, head.data() + h.headerBytes, 4);
    std::memcpy(&uncompressed, head.data() + h.headerBytes + 4, 4);
    if (uncompressed != need)
      return Error::parse(file + ": corrupt compressed PCD: uncompressed size " + std::to_string(uncompressed) +
                          " differs from " + std::to_string(n) + " points x " + std::to_string(h.pointBytes) + " bytes");
    if (compressed > body - 8)
      return Error::parse(file + ": truncated compressed PCD: " + std::to_string(compressed) +
                          " compressed bytes announced, the file has " + std::to_string(body - 8));
  }
  return h;
}

}  // namespace weldcell::perception::detail
