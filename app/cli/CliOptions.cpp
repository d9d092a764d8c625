#include "CliOptions.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace weldcell::cli {

Result<std::vector<double>> parseNumberList(const std::string& text, const std::string& what,
                                            std::size_t expectedCount) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) return Error::invalid(what + ": empty value in '" + text + "'");
    const std::string t = item.substr(b, e - b + 1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v))
      return Error::invalid(what + ": '" + t + "' is not a finite number");
    values.push_back(v);
  }
  if (values.empty()) return Error::invalid(what + ": no values given");
  if (expectedCount != 0 && values.size() != expectedCount)
    return Error::invalid(what + ": expected " + std::to_string(expectedCount) + " comma-separated values, got " +
                          std::to_string(values.size()));
  return values;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace weldcell::cli
