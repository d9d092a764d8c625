// Migration of older project versions to the current one, on the JSON level.
//
// Version 1 (WeldCell 0.1 drafts) wrote poses as flat arrays [x, y, z, roll, pitch, yaw] in
// millimetres and degrees, sizes in millimetres, the robot as a bare URDF path, sensor
// intrinsics as "resolution" + "K" + "range", and goals as "targets". doc/PROJECT_FORMAT.md
// lists the whole mapping. Members a version-1 file has that are not in this list stay where
// they are, so they survive as unknown fields.
//
// Version 2 had no weld procedure; version 3 adds `workpiece.weld_procedure` and
// `workpiece.section_procedures`. The migration gives the procedure the stand-off of
// `workpiece.weld_sections` (which stays: it places the goals); the rest takes its defaults.
//
// Version 4 adds the operator's program to the workpiece: `rotation_curves`, `program_order`
// and `skipped_sections`, each optional and absent in version 3, where absent means what
// version 3 did. The migration changes nothing but the version.
#include <cmath>

#include "project/detail/ProjectJson.hpp"

namespace weldcell::project::detail {
namespace {

std::vector<double> finiteNumbers(const Json& v, const std::string& field, std::size_t count, const std::string& what) {
  if (!v.is_array() || v.size() != count) fail(field, "version 1 expects " + what);
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) fail(field + "[" + std::to_string(i) + "]", "expected a finite number");
    out.push_back(v[i].get<double>());
  }
  return out;
}

/// [x, y, z, roll, pitch, yaw] (mm, deg) -> {"xyz": [m], "rpy_deg": [deg]}.
Json migratePose(const Json& v, const std::string& field) {
  const auto n = finiteNumbers(v, field, 6, "a pose [x, y, z, roll, pitch, yaw] in mm and degrees");
  return Json{{"xyz", Json::array({n[0] / 1000.0, n[1] / 1000.0, n[2] / 1000.0})},
              {"rpy_deg", Json::array({n[3], n[4], n[5]})}};
}

Json millimetresToMetres(const Json& v, const std::string& field) {
  const auto n = finiteNumbers(v, field, 3, "a size [x, y, z] in mm");
  return Json::array({n[0] / 1000.0, n[1] / 1000.0, n[2] / 1000.0});
}

/// Renames `from` to `to` in object j, converting the value with fn.
template <typename F>
void move(Json& j, const std::string& from, const std::string& to, const std::string& field, F fn) {
  const auto it = j.find(from);
  if (it == j.end()) return;
  Json converted = fn(*it, field.empty() ? from : field + "." + from);
  j.erase(from);
  j[to] = std::move(converted);
}

const auto keep = [](const Json& v, const std::string&) { return v; };

void requireObject(const Json& j, const std::string& field) {
  if (!j.is_object()) fail(field, "expected an object, found " + typeName(j));
}

template <typename F>
void forEachObject(Json& doc, const std::string& key, const std::string& v1Name, F fn) {
  const auto it = doc.find(key);
  if (it == doc.end()) return;
  if (!it->is_array()) fail(v1Name, "expected an array, found " + typeName(*it));
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string field = v1Name + "[" + std::to_string(i) + "]";
    requireObject((*it)[i], field);
    fn((*it)[i], field);
  }
}

}  // namespace

void migrateV1ToV2(Json& doc) {
  // robot: "path.urdf" + top-level package_paths and robot_base -> robot object.
  if (doc.contains("robot")) {
    if (!doc["robot"].is_string()) fail("robot", "version 1 expects the URDF path as a string");
    Json robot = Json::object();
    robot["urdf"] = doc["robot"];
    if (doc.contains("package_paths")) robot["package_paths"] = doc["package_paths"];
    if (doc.contains("robot_base")) robot["pose"] = migratePose(doc["robot_base"], "robot_base");
    doc.erase("package_paths");
    doc.erase("robot_base");
    doc["robot"] = std::move(robot);
  }
  if (doc.contains("tool")) {
    requireObject(doc["tool"], "tool");
    move(doc["tool"], "tcp", "tcp", "tool", migratePose);
  }
  if (doc.contains("workbench")) {
    requireObject(doc["workbench"], "workbench");
    move(doc["workbench"], "size_mm", "size", "workbench", millimetresToMetres);
    move(doc["workbench"], "pose", "pose", "workbench", migratePose);
  }
  move(doc, "work_frame", "work_frame", "", migratePose);
  if (doc.contains("workpiece")) {
    requireObject(doc["workpiece"], "workpiece");
    move(doc["workpiece"], "pose", "pose", "workpiece", migratePose);
  }
  forEachObject(doc, "fixtures", "fixtures", [](Json& f, const std::string& field) {
    move(f, "box_mm", "box", field, millimetresToMetres);
    move(f, "pose", "pose", field, migratePose);
  });
  forEachObject(doc, "sensors", "sensors", [](Json& s, const std::string& field) {
    move(s, "pose", "pose", field, migratePose);
    Json intrinsics = Json::object();
    if (s.contains("resolution")) {
      const auto wh = finiteNumbers(s["resolution"], field + ".resolution", 2, "[width, height] in pixels");
      intrinsics["width"] = static_cast<long long>(std::lround(wh[0]));
      intrinsics["height"] = static_cast<long long>(std::lround(wh[1]));
      s.erase("resolution");
    }
    if (s.contains("K")) {
      const auto k = finiteNumbers(s["K"], field + ".K", 4, "[fx, fy, cx, cy] in pixels");
      intrinsics["fx"] = k[0];
      intrinsics["fy"] = k[1];
      intrinsics["cx"] = k[2];
      intrinsics["cy"] = k[3];
      s.erase("K");
    }
    if (s.contains("range")) {
      const auto r = finiteNumbers(s["range"], field + ".range", 2, "[min, max] in metres");
      intrinsics["min_range"] = r[0];
      intrinsics["max_range"] = r[1];
      s.erase("range");
    }
    if (!intrinsics.empty()) s["intrinsics"] = std::move(intrinsics);
    if (s.contains("noise")) {
      if (!s["noise"].is_string()) fail(field + ".noise", "version 1 expects \"kinect\" or \"none\"");
      s["noise"] = Json{{"type", s["noise"]}};
    }
  });
  move(doc, "home", "home_deg", "", keep);
  move(doc, "targets", "goals", "", keep);
  forEachObject(doc, "goals", "targets", [](Json& g, const std::string& field) {
    move(g, "pose", "pose", field, migratePose);
  });
  if (doc.contains("planner")) {
    requireObject(doc["planner"], "planner");
    move(doc["planner"], "name", "planner", "planner", keep);
    move(doc["planner"], "time", "time_limit_s", "planner", keep);
  }
  doc["version"] = 2;
}

void migrateV2ToV3(Json& doc) {
  const auto wp = doc.find("workpiece");
  if (wp != doc.end() && wp->is_object() && !wp->contains("weld_procedure")) {
    const auto ws = wp->find("weld_sections");
    if (ws != wp->end() && ws->is_object()) {
      const auto s = ws->find("standoff");
      if (s != ws->end() && s->is_number()) {
        // Only a stand-off the procedure accepts moves over (version 2 allowed 0 for the goals).
        weld::WeldProcedure p;
        p.standoff = s->get<double>();
        if (weld::validate(p)) (*wp)["weld_procedure"] = Json{{"standoff", *s}};
      }
    }
  }
  doc["version"] = 3;
}

void migrateV3ToV4(Json& doc) { doc["version"] = 4; }

void migrateV4ToV5(Json& doc) { doc["version"] = 5; }

void migrateV5ToV6(Json& doc) { doc["version"] = 6; }

}  // namespace weldcell::project::detail
