#include "collision/AllowedCollisionMatrix.hpp"

#include <nlohmann/json.hpp>

namespace weldcell::collision {

const char* toString(AllowedCollisionMatrix::Reason r) {
  switch (r) {
    case AllowedCollisionMatrix::Reason::Adjacent: return "adjacent";
    case AllowedCollisionMatrix::Reason::Never: return "never";
    case AllowedCollisionMatrix::Reason::Always: return "always";
    case AllowedCollisionMatrix::Reason::User: return "user";
  }
  return "user";
}

void AllowedCollisionMatrix::allow(const std::string& a, const std::string& b, Reason r) { entries_[key(a, b)] = r; }
void AllowedCollisionMatrix::disallow(const std::string& a, const std::string& b) { entries_.erase(key(a, b)); }
bool AllowedCollisionMatrix::isAllowed(const std::string& a, const std::string& b) const {
  return entries_.count(key(a, b)) != 0;
}
const AllowedCollisionMatrix::Reason* AllowedCollisionMatrix::reason(const std::string& a, const std::string& b) const {
  const auto it = entries_.find(key(a, b));
  return it == entries_.end() ? nullptr : &it->second;
}
std::vector<std::pair<std::string, std::string>> AllowedCollisionMatrix::pairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(entries_.size());
  for (const auto& [k, r] : entries_) out.push_back(k);
  return out;
}

std::string AllowedCollisionMatrix::toJson() const {
  nlohmann::ordered_json j{{"format", "weldcell-acm"}, {"version", 1}, {"robot", robot}, {"robot_fingerprint", robotFingerprint},
                           {"samples", samples}, {"seed", seed}};
  auto arr = nlohmann::ordered_json::array();
  for (const auto& [k, r] : entries_) arr.push_back({k.first, k.second, toString(r)});
  j["pairs"] = std::move(arr);
  return j.dump(1);
}

Result<AllowedCollisionMatrix> AllowedCollisionMatrix::fromJson(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error::parse("allowed-collision matrix: not a JSON object");
  if (j.value("format", std::string{}) != "weldcell-acm")
    return Error::parse("allowed-collision matrix: field 'format' is not \"weldcell-acm\"");
  if (j.value("version", 0) != 1) return Error::unsupported("allowed-collision matrix: only version 1 is known");
  AllowedCollisionMatrix acm;
  acm.samples = j.value("samples", 0);
  acm.seed = j.value("seed", std::uint64_t{0});
  if (j.contains("robot") && j["robot"].is_string()) acm.robot = j["robot"].get<std::string>();
  if (j.contains("robot_fingerprint") && j["robot_fingerprint"].is_string())
    acm.robotFingerprint = j["robot_fingerprint"].get<std::string>();
  if (!j.contains("pairs") || !j["pairs"].is_array()) return Error::parse("allowed-collision matrix: 'pairs' missing");
  for (const auto& p : j["pairs"]) {
    if (!p.is_array() || p.size() != 3 || !p[0].is_string() || !p[1].is_string() || !p[2].is_string())
      return Error::parse("allowed-collision matrix: each pair must be [name, name, reason]");
    const std::string r = p[2].get<std::string>();
    Reason reason = Reason::User;
    if (r == "adjacent") reason = Reason::Adjacent;
    else if (r == "never") reason = Reason::Never;
    else if (r == "always") reason = Reason::Always;
    else if (r != "user") return Error::parse("allowed-collision matrix: unknown reason '" + r + "'");
    acm.allow(p[0].get<std::string>(), p[1].get<std::string>(), reason);
  }
  return acm;
}

}  // namespace weldcell::collision
