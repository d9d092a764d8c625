#include "geometry/detail/StepReferences.hpp"

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace weldcell::geometry::detail {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/// Reads digits at text[i]; false on none or overflow.
bool readNumber(std::string_view text, std::size_t& i, std::uint64_t& value) {
  const std::size_t start = i;
  value = 0;
  while (i < text.size() && isDigit(text[i])) {
    if (value > (UINT64_MAX - 9) / 10) return false;
    value = value * 10 + static_cast<std::uint64_t>(text[i] - '0');
    ++i;
  }
  return i > start;
}

/// OCCT 7.6 reads entity numbers with atoi into an int: #2147483648 crashed it (in
/// Interface_InterfaceModel::AddEntity), #4294967298 is #2 there.
constexpr std::uint64_t kMaxEntityNumber = std::numeric_limits<std::int32_t>::max();
constexpr const char* kTooLarge = ": number too large (OpenCASCADE reads entity numbers as 32-bit integers)";

/// Whether OCCT 7.6's lexer ends a string at an apostrophe followed by text[i...]: by spaces, CR
/// and LF, then a ',' or ')' (step.lex: [']/[" "\n\r]*[\)\,]); at any other apostrophe it reads on.
bool occtEndsString(std::string_view text, std::size_t i) {
  while (i < text.size() && (text[i] == ' ' || text[i] == '\r' || text[i] == '\n')) ++i;
  return i < text.size() && (text[i] == ',' || text[i] == ')');
}

struct Instance {
  std::uint64_t id = 0;
  std::vector<std::uint64_t> references;
};

/// Skips white space and comments; false on a comment that does not end.
bool skipBlank(std::string_view text, std::size_t& i) {
  while (i < text.size()) {
    if (isSpace(text[i])) {
      ++i;
    } else if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      const auto end = text.find("*/", i + 2);
      if (end == std::string_view::npos) return false;
      i = end + 2;
    } else {
      break;
    }
  }
  return true;
}

bool isKeywordChar(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || isDigit(c) || c == '_' || c == '-'; }

/// A keyword at text[i] (letters, digits, '_', '-'); empty if none.
std::string_view keyword(std::string_view text, std::size_t& i) {
  const std::size_t start = i;
  while (i < text.size() && isKeywordChar(text[i])) ++i;
  return text.substr(start, i - start);
}

/// The rest of a statement up to its ';' (strings and comments skipped), collecting the
/// references into `refs` when given. Empty on success, else what is wrong.
std::string statementBody(std::string_view text, std::size_t& i, std::vector<std::uint64_t>* refs,
                          const std::string& what) {
  int depth = 0;
  // a parameter (a string, a list, a reference) just ended: the next one needs a ',' before it
  // (OCCT 7.6 crashed on a header record "N(()'',...)" with none: fuzz_step). A keyword may
  // follow: the records of a complex instance, "(A(1) B(2))", are not comma-separated.
  bool ended = false;
  auto startsValue = [](char c) {
    return c == '\'' || c == '(' || c == '#' || c == '$' || c == '*' || c == '.' || c == '-' || c == '+' || isDigit(c);
  };
  while (i < text.size()) {
    const char b = text[i];
    if (ended && depth > 0 && startsValue(b)) return what + ": two parameters without a ',' between them";
    if (b == '\'') {
      // A string ends at its first single apostrophe ('' is one inside it), OCCT's at the first
      // apostrophe before a ',' or ')' (occtEndsString). Where the two differ OCCT reads other
      // entities than this check does (fuzz_step: entities defined twice and references to none,
      // which made SetEntityNumbers read uninitialised memory and spin), so they must agree.
      ++i;
      for (;;) {
        if (i >= text.size()) return what + ": a string that does not end";
        if (text[i] != '\'') {
          ++i;
          continue;
        }
        const bool doubled = i + 1 < text.size() && text[i + 1] == '\'';
        const bool occtEnds = occtEndsString(text, doubled ? i + 2 : i + 1);
        if (!doubled) {
          if (!occtEnds) return what + ": a string not followed by ',' or ')' (OpenCASCADE would read on past its end)";
          ++i;
          break;
        }
        if (occtEnds) return what + ": a string with '' before a ',' or ')' (OpenCASCADE would end the string there)";
        i += 2;
      }
      ended = true;
    } else if (b == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      if (!skipBlank(text, i)) return what + ": a comment that does not end";
    } else if (b == '#') {
      ++i;
      std::uint64_t ref = 0;
      if (!readNumber(text, i, ref)) return what + ": a '#' without an entity number";
      if (refs == nullptr) return what + ": a reference outside the DATA section";
      if (ref > kMaxEntityNumber) return what + " references #" + std::to_string(ref) + kTooLarge;
      refs->push_back(ref);
      ended = true;
    } else if (b == '(') {
      ++depth;
      ++i;
      ended = false;
    } else if (b == ')') {
      if (--depth < 0) return what + ": a ')' without its '('";
      ++i;
      ended = true;
    } else if (b == ';') {
      if (depth != 0) return what + ": a ';' inside parentheses";
      ++i;
      return {};
    } else if ((static_cast<unsigned char>(b) < 32 && !isSpace(b)) || static_cast<unsigned char>(b) > 126) {
      return what + ": a byte that is not text outside a string (" + std::to_string(static_cast<unsigned char>(b)) + ")";
    } else {
      if (!isSpace(b)) ended = false;  // ',', a keyword, a number's or an enumeration's text
      ++i;
    }
  }
  return what + " does not end with ';'";
}

}  // namespace

std::string checkStepReferences(std::string_view text) {
  std::vector<Instance> instances;
  std::size_t i = 0;
  const std::size_t n = text.size();
  // ISO-10303-21; HEADER; <header entities> ENDSEC; then DATA sections of '#n = ...;' instances,
  // each closed by ENDSEC;, then END-ISO-10303-21; and nothing after it.
  auto expect = [&](std::string_view word) {
    if (!skipBlank(text, i)) return false;
    std::size_t j = i;
    if (keyword(text, j) != word) return false;
    if (!skipBlank(text, j) || j >= n || text[j] != ';') return false;
    i = j + 1;
    return true;
  };
  if (n >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  if (!expect("ISO-10303-21")) return "no ISO-10303-21; at its start";
  if (!expect("HEADER")) return "no HEADER; after ISO-10303-21;";
  for (;;) {
    if (!skipBlank(text, i)) return "a comment that does not end";
    std::size_t j = i;
    const std::string_view word = keyword(text, j);
    if (word.empty()) return "the header holds something that is no entity";
    if (word == "ENDSEC") {
      if (!expect("ENDSEC")) return "ENDSEC without ';'";
      break;
    }
    i = j;
    if (auto e = statementBody(text, i, nullptr, "header entity " + std::string(word)); !e.empty()) return e;
  }
  int dataSections = 0;
  for (;;) {
    if (!skipBlank(text, i)) return "a comment that does not end";
    std::size_t j = i;
    const std::string_view word = keyword(text, j);
    if (word == "END-ISO-10303-21") {
      if (!expect("END-ISO-10303-21")) return "END-ISO-10303-21 without ';'";
      break;
    }
    if (word != "DATA") return "no DATA section (or something else between sections)";
    i = j;
    if (auto e = statementBody(text, i, nullptr, "DATA"); !e.empty()) return e;
    ++dataSections;
    for (;;) {
      if (!skipBlank(text, i)) return "a comment that does not end";
      if (i < n && text[i] == '#') {
        std::size_t k = i + 1;
        std::uint64_t id = 0;
        if (!readNumber(text, k, id)) return "a '#' without an entity number";
        if (!skipBlank(text, k) || k >= n || text[k] != '=') return "entity #" + std::to_string(id) + " without '='";
        if (id > kMaxEntityNumber) return "entity #" + std::to_string(id) + kTooLarge;
        i = k + 1;
        instances.push_back({id, {}});
        if (auto e = statementBody(text, i, &instances.back().references, "entity #" + std::to_string(id)); !e.empty())
          return e;
        continue;
      }
      if (!expect("ENDSEC")) return "the DATA section holds something that is no entity instance";
      break;
    }
  }
  if (dataSections == 0) return "no DATA section";
  if (!skipBlank(text, i)) return "a comment that does not end";
  if (i != n) return "text after END-ISO-10303-21;";

  std::unordered_map<std::uint64_t, std::size_t> index;
  index.reserve(instances.size());
  for (std::size_t k = 0; k < instances.size(); ++k)
    if (!index.emplace(instances[k].id, k).second)
      return "entity #" + std::to_string(instances[k].id) + " is defined twice";
  std::vector<std::vector<std::size_t>> edges(instances.size());
  for (std::size_t k = 0; k < instances.size(); ++k)
    for (const std::uint64_t ref : instances[k].references) {
      const auto it = index.find(ref);
      if (it == index.end())
        return "entity #" + std::to_string(instances[k].id) + " references #" + std::to_string(ref) +
               ", which is not defined";
      edges[k].push_back(it->second);
    }

  // Depth-first search without recursion: 0 unvisited, 1 on the path, 2 done.
  std::vector<unsigned char> state(instances.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> stack;  // (instance, next edge)
  for (std::size_t root = 0; root < instances.size(); ++root) {
    if (state[root] != 0) continue;
    stack.push_back({root, 0});
    state[root] = 1;
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next == edges[v].size()) {
        state[v] = 2;
        stack.pop_back();
        continue;
      }
      const std::size_t w = edges[v][next++];
      if (state[w] == 1) {
        const std::string through = w == v ? std::string() : " (through #" + std::to_string(instances[v].id) + ")";
        return "entity #" + std::to_string(instances[w].id) + " references itself" + through + ": a reference cycle";
      }
      if (state[w] == 0) {
        state[w] = 1;
        stack.push_back({w, 0});
      }
    }
  }
  return {};
}

}  // namespace weldcell::geometry::detail
