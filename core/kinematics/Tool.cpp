#include "kinematics/Tool.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/InputFile.hpp"

#include "geometry/MeshIO.hpp"

namespace weldcell::kinematics {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

Result<Eigen::Vector3d> vec3(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) return Error::parse("field '" + field + "' must hold 3 numbers");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!j[i].is_number()) return Error::parse("field '" + field + "' must hold 3 numbers");
    v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  }
  return v;
}

Result<Pose> pose(const json& j, const std::string& field) {
  if (!j.is_object()) return Error::parse("field '" + field + "' must be an object with xyz and rpy or quaternion");
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  if (j.contains("xyz")) {
    auto v = vec3(j["xyz"], field + ".xyz");
    if (!v) return v.error();
    xyz = *v;
  }
  if (j.contains("quaternion")) {
    const auto& q = j["quaternion"];
    if (!q.is_array() || q.size() != 4 || !q[0].is_number() || !q[1].is_number() || !q[2].is_number() || !q[3].is_number())
      return Error::parse("field '" + field + ".quaternion' must hold 4 numbers [w, x, y, z]");
    const Eigen::Quaterniond quat(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
    if (!(quat.norm() > 1e-9)) return Error::parse("field '" + field + ".quaternion' is zero");
    return geometry::poseFromPositionQuaternion(xyz, quat);
  }
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (j.contains("rpy")) {
    auto v = vec3(j["rpy"], field + ".rpy");
    if (!v) return v.error();
    rpy = *v;
  }
  return geometry::poseFromXyzRpy(xyz, rpy);
}

Result<double> positive(const json& j, const std::string& key, const std::string& field) {
  if (!j.contains(key) || !j[key].is_number() || !(j[key].get<double>() > 0))
    return Error::parse("field '" + field + "." + key + "' must be a positive number [m]");
  return j[key].get<double>();
}

Result<Shape> shape(const json& j, const std::string& field, const fs::path& dir, bool loadMeshes) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    return Error::parse("field '" + field + ".type' is missing");
  Shape s;
  if (j.contains("origin")) {
    auto T = pose(j["origin"], field + ".origin");
    if (!T) return T.error();
    s.T_link_shape = *T;
  }
  if (j.contains("rgba")) {
    const auto& c = j["rgba"];
    if (!c.is_array() || c.size() != 4) return Error::parse("field '" + field + ".rgba' must hold 4 numbers");
    for (std::size_t i = 0; i < 4; ++i) s.rgba[static_cast<Eigen::Index>(i)] = c[i].get<double>();
  }
  const std::string type = j["type"].get<std::string>();
  if (type == "box") {
    auto v = vec3(j.value("size", json()), field + ".size");
    if (!v) return v.error();
    s.type = Shape::Type::Box;
    s.size = *v;
  } else if (type == "sphere" || type == "cylinder" || type == "capsule") {
    auto r = positive(j, "radius", field);
    if (!r) return r.error();
    s.radius = *r;
    s.type = type == "sphere" ? Shape::Type::Sphere : type == "cylinder" ? Shape::Type::Cylinder : Shape::Type::Capsule;
    if (type != "sphere") {
      auto l = positive(j, "length", field);
      if (!l) return l.error();
      s.length = *l;
    }
  } else if (type == "mesh") {
    if (!j.contains("file") || !j["file"].is_string()) return Error::parse("field '" + field + ".file' is missing");
    s.type = Shape::Type::Mesh;
    s.meshPath = fs::path(j["file"].get<std::string>());
    if (s.meshPath.is_relative()) s.meshPath = dir / s.meshPath;
    if (j.contains("scale")) {
      auto v = vec3(j["scale"], field + ".scale");
      if (!v) return v.error();
      s.meshScale = *v;
    }
    if (loadMeshes) {
      geometry::MeshLoadOptions mo;
      mo.scale = s.meshScale;
      auto m = geometry::loadMesh(s.meshPath, mo);
      if (!m) return Error{m.error().code, "field '" + field + ".file': " + m.error().message};
      s.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(*m));
    }
  } else {
    return Error::parse("field '" + field + ".type' is '" + type + "' (expected mesh, box, cylinder, capsule or sphere)");
  }
  return s;
}

}  // namespace

static Result<Tool> loadToolUnguarded(const fs::path& path, bool loadMeshes) {
  const std::string file = path.string();
  auto text = readInputFile(path, "tool", 16u << 20);
  if (!text) return text.error();
  json j = json::parse(*text, nullptr, false);
  if (j.is_discarded()) return Error::parse(file + ": malformed JSON (truncated or corrupt?)");
  if (!j.is_object() || j.value("format", "") != "weldcell-tool")
    return Error::parse(file + ": field 'format' must be \"weldcell-tool\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    return Error::unsupported(file + ": field 'version' must be 1 (this build reads tool version 1)");
  Tool t;
  t.sourcePath = fs::absolute(path);
  t.name = j.value("name", path.stem().string());
  if (!j.contains("T_flange_tcp")) return Error::parse(file + ": field 'T_flange_tcp' is missing");
  auto T = pose(j["T_flange_tcp"], "T_flange_tcp");
  if (!T) return T.error().withContext(file);
  t.T_flange_tcp = *T;
  const fs::path dir = t.sourcePath.parent_path();
  for (const char* key : {"visual", "collision"}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_array()) return Error::parse(file + ": field '" + key + "' must be an array of shapes");
    auto& dst = std::string(key) == "visual" ? t.visuals : t.collisions;
    for (std::size_t i = 0; i < j[key].size(); ++i) {
      auto s = shape(j[key][i], std::string(key) + "[" + std::to_string(i) + "]", dir, loadMeshes);
      if (!s) return s.error().withContext(file);
      dst.push_back(std::move(*s));
    }
  }
  return t;
}

Result<Tool> loadTool(const fs::path& path, bool loadMeshes) {
  try {
    return loadToolUnguarded(path, loadMeshes);
  } catch (const json::exception& e) {  // a member of the wrong type read through value()
    return Error::parse(path.string() + ": " + e.what());
  }
}

}  // namespace weldcell::kinematics
