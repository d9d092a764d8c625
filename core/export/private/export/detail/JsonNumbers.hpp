#pragma once
/// @file
/// @brief Internal to core/export (its .cpp files only: nlohmann stays out of public headers):
/// numbers as the JSON writers store them, rounded to 1e-9 without "-0".

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>

namespace weldcell::exporting::detail {

[[nodiscard]] inline double round9(double v) {
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no -0
}

[[nodiscard]] inline nlohmann::ordered_json round9Array(const Eigen::VectorXd& v) {
  auto a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(round9(v[i]));
  return a;
}

}  // namespace weldcell::exporting::detail
