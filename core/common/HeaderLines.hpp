#pragma once
/// @file
/// @brief What the strict readers of text file headers (PLY, PCD) share: the header
/// read line by line, its words and its counts.

#include <charconv>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace weldcell::header_text {

/// @brief The whitespace-separated words of a line.
[[nodiscard]] inline std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> w;
  for (std::string x; s >> x;) w.push_back(x);
  return w;
}

/// @brief s, the whole of it, as a non-negative decimal integer; false when it is not one.
[[nodiscard]] inline bool parseCount(std::string_view s, std::uint64_t& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

/// @brief The lines of a header, one after the other, without their "\n" or "\r\n".
class HeaderLines {
 public:
  explicit HeaderLines(std::string_view head) : head_(head) {}

  /// @brief The next line; none when no '\n' ends it (the header is truncated or runs on).
  [[nodiscard]] std::optional<std::string> next() {
    const std::size_t nl = head_.find('\n', pos_);
    if (nl == std::string_view::npos) return std::nullopt;
    std::string line(head_.substr(pos_, nl - pos_));
    pos_ = nl + 1;
    ++lineNo_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  }
  /// @brief The number of the line next() returned last, from 1.
  [[nodiscard]] int lineNo() const { return lineNo_; }
  /// @brief The offset of the byte after that line's '\n'.
  [[nodiscard]] std::size_t offset() const { return pos_; }

 private:
  std::string_view head_;
  std::size_t pos_ = 0;
  int lineNo_ = 0;
};

}  // namespace weldcell::header_text
