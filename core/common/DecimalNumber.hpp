#pragma once
/// @file
/// @brief One decimal number of a text file (STL, OBJ, PLY and PCD bodies), read in place and
/// locale-independent.

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string_view>
#include <system_error>

namespace weldcell {

/// @brief The decimal exponent of the leading digit of the mantissa-and-exponent text `w`
/// (e.g. 2 for "123.4", -3 for "0.0012", -400 for "1.5e-400"), its written exponent saturated
/// to ±10^9 (only the sign of the result is used). Only called on text from_chars has read whole.
[[nodiscard]] inline long long decimalMagnitude(std::string_view w) {
  std::size_t i = (!w.empty() && (w[0] == '-' || w[0] == '+')) ? 1 : 0;
  long long lead = 0;  // position of the first non-zero digit, relative to the decimal point
  bool seen = false, point = false;
  long long beforePoint = 0, zerosAfterPoint = 0;
  for (; i < w.size() && w[i] != 'e' && w[i] != 'E'; ++i) {
    if (w[i] == '.') {
      point = true;
    } else if (!seen && w[i] != '0') {
      seen = true;
      if (point) lead = -(zerosAfterPoint + 1);
    } else if (!point && seen) {
      ++beforePoint;
    } else if (point && !seen) {
      ++zerosAfterPoint;
    }
  }
  if (seen && lead == 0) lead = beforePoint;
  long long exponent = 0;
  if (i < w.size()) {  // 'e' or 'E', then an optionally signed integer
    ++i;
    const bool negative = i < w.size() && w[i] == '-';
    if (i < w.size() && (w[i] == '-' || w[i] == '+')) ++i;
    for (; i < w.size(); ++i) exponent = std::min<long long>(exponent * 10 + (w[i] - '0'), 1'000'000'000);
    if (negative) exponent = -exponent;
  }
  return lead + exponent;
}

/// @brief Reads the whole of `w` as a number as std::from_chars does (decimal, "inf", "nan"),
/// with one optional leading '+' (not before another sign). A value beyond double's range reads
/// as ±infinity, one below its smallest as ±0 (libstdc++'s from_chars reports both as out of
/// range and leaves the value unset). False when `w` is not a number, whole.
[[nodiscard]] inline bool parseDecimal(std::string_view w, double& v) {
  if (w.size() > 1 && w[0] == '+') {
    if (w[1] == '-' || w[1] == '+') return false;
    w.remove_prefix(1);
  }
  if (w.empty()) return false;
  const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (p != w.data() + w.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    const bool negative = w[0] == '-';
    if (decimalMagnitude(w) < 0)
      v = negative ? -0.0 : 0.0;
    else
      v = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  return ec == std::errc();
}

}  // namespace weldcell
