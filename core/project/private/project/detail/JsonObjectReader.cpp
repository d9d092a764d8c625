#include "project/detail/JsonObjectReader.hpp"

#include <algorithm>
#include <cmath>

#include "common/Units.hpp"

namespace weldcell::project::detail {

void fail(const std::string& field, const std::string& message) { throw FieldError{field, message}; }

std::string typeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

JsonObjectReader::JsonObjectReader(const Json& j, std::string path) : j_(j), path_(std::move(path)) {
  if (!j_.is_object()) fail(path_.empty() ? "(top level)" : path_, "expected an object, found " + typeName(j_));
}

std::string JsonObjectReader::field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

const Json* JsonObjectReader::get(const std::string& key) {
  known_.insert(key);
  const auto it = j_.find(key);
  return it == j_.end() ? nullptr : &*it;
}

std::string JsonObjectReader::string(const std::string& key, const std::string& fallback) {
  const Json* v = get(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(field(key), "expected a string, found " + typeName(*v));
  return v->get<std::string>();
}

std::string JsonObjectReader::requiredString(const std::string& key) {
  if (!has(key)) fail(field(key), "missing (required)");
  std::string s = string(key);
  if (s.empty()) fail(field(key), "must not be empty");
  return s;
}

namespace {
double toFinite(const Json& v, const std::string& where) {
  if (!v.is_number()) fail(where, "expected a number, found " + typeName(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(where, "must be finite");
  if (std::abs(d) > 1e9) fail(where, v.dump() + " is absurd (magnitude above 1e9)");
  return d;
}
}  // namespace

double JsonObjectReader::number(const std::string& key, double fallback) {
  const Json* v = get(key);
  return v ? toFinite(*v, field(key)) : fallback;
}

double JsonObjectReader::requiredNumber(const std::string& key) {
  if (!has(key)) fail(field(key), "missing (required)");
  return number(key, 0.0);
}

long long JsonObjectReader::integer(const std::string& key, long long fallback) {
  const Json* v = get(key);
  if (!v) return fallback;
  if (v->is_number_integer()) return v->get<long long>();
  if (v->is_number_float()) {
    const double d = v->get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15) return static_cast<long long>(d);
  }
  fail(field(key), "expected an integer, found " + (v->is_number() ? v->dump() : typeName(*v)));
}

bool JsonObjectReader::boolean(const std::string& key, bool fallback) {
  const Json* v = get(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(field(key), "expected true or false, found " + typeName(*v));
  return v->get<bool>();
}

std::optional<std::vector<double>> JsonObjectReader::numbers(const std::string& key, std::size_t count) {
  const Json* v = get(key);
  if (!v) return std::nullopt;
  const std::string what = count ? "an array of " + std::to_string(count) + " numbers" : "an array of numbers";
  if (!v->is_array()) fail(field(key), "expected " + what + ", found " + typeName(*v));
  if (count && v->size() != count)
    fail(field(key), "expected " + what + ", found " + std::to_string(v->size()) + " values");
  std::vector<double> out;
  out.reserve(v->size());
  for (std::size_t i = 0; i < v->size(); ++i) out.push_back(toFinite((*v)[i], field(key) + "[" + std::to_string(i) + "]"));
  return out;
}

std::optional<Eigen::Vector3d> JsonObjectReader::vector3(const std::string& key) {
  const auto n = numbers(key, 3);
  if (!n) return std::nullopt;
  return Eigen::Vector3d((*n)[0], (*n)[1], (*n)[2]);
}

std::vector<std::string> JsonObjectReader::strings(const std::string& key) {
  const Json* v = get(key);
  std::vector<std::string> out;
  if (!v) return out;
  if (!v->is_array()) fail(field(key), "expected an array of strings, found " + typeName(*v));
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string())
      fail(field(key) + "[" + std::to_string(i) + "]", "expected a string, found " + typeName((*v)[i]));
    out.push_back((*v)[i].get<std::string>());
  }
  return out;
}

std::filesystem::path JsonObjectReader::path(const std::string& key, const std::filesystem::path& base) {
  const std::string s = string(key);
  if (s.empty()) return {};
  const std::filesystem::path p(s);
  return (p.is_absolute() ? p : base / p).lexically_normal();
}

geometry::Pose JsonObjectReader::pose(const std::string& key, const geometry::Pose& fallback) {
  geometry::Pose T = fallback;
  object(key, [&](JsonObjectReader& r) {
    const Eigen::Vector3d xyz = r.vector3("xyz").value_or(Eigen::Vector3d::Zero());
    if (r.has("rpy_deg") && r.has("quaternion"))
      fail(r.path(), "give either rpy_deg or quaternion, not both");
    T = geometry::Pose::Identity();
    if (const auto rpy = r.vector3("rpy_deg")) {
      T = geometry::poseFromXyzRpy(xyz, *rpy * (units::kPi / 180.0));
    } else if (const auto q = r.numbers("quaternion", 4)) {
      const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
      if (quat.norm() < 1e-9) fail(r.field("quaternion"), "must not be zero ([w, x, y, z], normalised on load)");
      T = geometry::poseFromPositionQuaternion(xyz, quat);
    } else {
      T.translation() = xyz;
    }
  });
  return T;
}

bool JsonObjectReader::object(const std::string& key, const std::function<void(JsonObjectReader&)>& fn) {
  const Json* v = get(key);
  if (!v) return false;
  JsonObjectReader child(*v, field(key));
  fn(child);
  Json o = child.overlay();
  if (!o.empty()) childOverlays_[key] = std::move(o);
  return true;
}

void JsonObjectReader::objects(const std::string& key, const std::function<void(JsonObjectReader&, std::size_t)>& fn,
                               bool keepOverlays) {
  const Json* v = get(key);
  if (!v) return;
  if (!v->is_array()) fail(field(key), "expected an array, found " + typeName(*v));
  Json overlays = Json::array();
  bool any = false;
  for (std::size_t i = 0; i < v->size(); ++i) {
    JsonObjectReader child((*v)[i], field(key) + "[" + std::to_string(i) + "]");
    fn(child, i);
    if (keepOverlays) {
      overlays.push_back(child.overlay());
      any = any || !overlays.back().empty();
    }
  }
  if (any) childOverlays_[key] = std::move(overlays);
}

Json JsonObjectReader::overlay() const {
  Json o = Json::object();
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!known_.count(it.key())) o[it.key()] = it.value();
  for (auto it = childOverlays_.begin(); it != childOverlays_.end(); ++it) o[it.key()] = it.value();
  return o;
}

UnknownFields JsonObjectReader::unknownFields() const {
  const Json o = overlay();
  return o.empty() ? UnknownFields{} : UnknownFields::fromSerialized(o.dump());
}

void mergeOverlay(Json& target, const Json& overlay) {
  if (!target.is_object() || !overlay.is_object()) return;
  for (auto it = overlay.begin(); it != overlay.end(); ++it) {
    auto t = target.find(it.key());
    if (t == target.end())
      target[it.key()] = it.value();
    else if (t->is_object() && it.value().is_object())
      mergeOverlay(*t, it.value());
    else if (t->is_array() && it.value().is_array())
      for (std::size_t i = 0; i < std::min(t->size(), it.value().size()); ++i) mergeOverlay((*t)[i], it.value()[i]);
  }
}

void mergeOverlay(Json& target, const UnknownFields& overlay) {
  if (overlay.empty()) return;
  const Json o = Json::parse(overlay.serialized(), nullptr, /*allow_exceptions=*/false);
  mergeOverlay(target, o);
}

double tidy(double v) {
  if (!std::isfinite(v) || std::abs(v) > 1e6) return v;
  return std::round(v * 1e9) / 1e9 + 0.0;
}

}  // namespace weldcell::project::detail
