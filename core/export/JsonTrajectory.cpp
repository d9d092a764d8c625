#include "export/JsonTrajectory.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "common/AtomicFile.hpp"
#include "common/InputFile.hpp"
#include "export/detail/JsonNumbers.hpp"

namespace weldcell::exporting {

namespace {

using json = nlohmann::ordered_json;  // members in the order written: format and version first


double r9(double v) { return detail::round9(v); }
json vec(const Eigen::VectorXd& v) { return detail::round9Array(v); }

struct Reader {
  std::string source;
  Error error(const std::string& field, const std::string& problem) const {
    return Error::parse(source + ": " + field + ": " + problem);
  }
  Result<Eigen::VectorXd> vector(const json& j, const std::string& field, std::size_t n) const {
    if (!j.is_array() || (n && j.size() != n)) return error(field, "expected " + std::to_string(n) + " numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_number()) return error(field, "element " + std::to_string(i) + " is not a number");
      const double x = j[i].get<double>();
      if (!saneNumber(x)) return error(field, "element " + std::to_string(i) + " is not finite or absurd (limit 1e6)");
      v[static_cast<Eigen::Index>(i)] = x;
    }
    return v;
  }
};

}  // namespace

Result<std::string> writeJsonTrajectory(TrajectoryDocument doc, bool force) {
  if (doc.trajectory.points.empty()) return Error::invalid("JSON trajectory: no points");
  if (doc.tcp.size() != doc.trajectory.points.size()) return Error::invalid("JSON trajectory: TCP poses missing");
  if (auto st = exportAllowed(doc, force); !st) return st.error();
  const auto& tr = doc.trajectory;
  const auto T = geometry::toXyzQuat(doc.tool.T_flange_tcp);
  json j{{"format", kTrajectoryFormat},
         {"version", kTrajectoryVersion},
         {"robot", doc.robotName},
         {"frame", "robot_base"},
         {"joint_names", tr.jointNames},
         {"tool", {{"name", doc.tool.name}, {"T_flange_tcp", json::array()}, {"mass_kg", r9(doc.tool.mass)},
                   {"cog_m", {r9(doc.tool.cog.x()), r9(doc.tool.cog.y()), r9(doc.tool.cog.z())}}}},
         {"costs", {{"planner", doc.costs.planner}, {"objective", doc.costs.objective},
                    {"planning_time_s", r9(doc.costs.planningTime)}, {"ic_pos", r9(doc.costs.icPos)},
                    {"ic_orient", r9(doc.costs.icOrient)}, {"joint_path_length", r9(doc.costs.jointLength)},
                    {"tcp_path_length", r9(doc.costs.tcpLength)}, {"duration_s", r9(tr.duration())}}},
         {"check", {{"performed", doc.check.performed}, {"passed", doc.check.passed}, {"summary", doc.check.summary}}},
         {"override", doc.checkOverridden ? json(overrideNote(doc)) : json(nullptr)}};
  for (double v : T) j["tool"]["T_flange_tcp"].push_back(r9(v));
  json wps = json::array();
  for (const auto& w : tr.waypoints)
    wps.push_back({{"t", r9(w.t)}, {"q", vec(w.q)}, {"approach", w.approach}, {"label", w.label}});
  j["waypoints"] = std::move(wps);
  json pts = json::array();
  for (std::size_t k = 0; k < tr.points.size(); ++k) {
    const auto& p = tr.points[k];
    json tcp = json::array();
    for (double v : doc.tcp[k]) tcp.push_back(r9(v));
    pts.push_back({{"t", r9(p.t)}, {"q", vec(p.q)}, {"qd", vec(p.qd.size() ? p.qd : Eigen::VectorXd::Zero(p.q.size()))},
                   {"tcp", std::move(tcp)}});
  }
  j["points"] = std::move(pts);
  return j.dump(1) + "\n";
}

namespace {

Result<TrajectoryDocument> readUnguarded(const std::string& text, const std::string& source) {
  Reader rd{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e400
    return rd.error("file", std::string("not valid JSON (truncated or corrupt?): ") + e.what());
  }
  if (!j.is_object()) return rd.error("file", "not a JSON object");
  if (j.value("format", std::string{}) != kTrajectoryFormat)
    return rd.error("format", std::string("expected \"") + kTrajectoryFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() > kTrajectoryVersion)
    return rd.error("version", "unsupported (this build reads up to " + std::to_string(kTrajectoryVersion) + ")");
  TrajectoryDocument doc;
  doc.robotName = j.value("robot", std::string{});
  if (!j.contains("joint_names") || !j["joint_names"].is_array()) return rd.error("joint_names", "missing");
  for (const auto& n : j["joint_names"]) {
    if (!n.is_string()) return rd.error("joint_names", "not a list of strings");
    doc.trajectory.jointNames.push_back(n.get<std::string>());
  }
  const std::size_t dof = doc.trajectory.jointNames.size();
  if (dof == 0) return rd.error("joint_names", "empty");
  if (dof > kMaxTrajectoryJoints) return rd.error("joint_names", std::to_string(dof) + " joints, more than the limit of " + std::to_string(kMaxTrajectoryJoints));
  if (j.contains("tool") && j["tool"].is_object()) {
    const auto& t = j["tool"];
    doc.tool.name = t.value("name", doc.tool.name);
    doc.tool.mass = t.value("mass_kg", doc.tool.mass);
    if (t.contains("T_flange_tcp")) {
      auto v = rd.vector(t["T_flange_tcp"], "tool.T_flange_tcp", 7);
      if (!v) return v.error();
      doc.tool.T_flange_tcp = geometry::poseFromPositionQuaternion(v->head<3>(), Eigen::Quaterniond((*v)[3], (*v)[4], (*v)[5], (*v)[6]));
    }
    if (t.contains("cog_m")) {
      auto v = rd.vector(t["cog_m"], "tool.cog_m", 3);
      if (!v) return v.error();
      doc.tool.cog = v->head<3>();
    }
  }
  if (j.contains("costs") && j["costs"].is_object()) {
    const auto& c = j["costs"];
    doc.costs = {c.value("planner", std::string{}), c.value("objective", std::string{}), c.value("planning_time_s", 0.0),
                 c.value("ic_pos", 0.0), c.value("ic_orient", 0.0), c.value("joint_path_length", 0.0),
                 c.value("tcp_path_length", 0.0), c.value("duration_s", 0.0)};
  }
  if (j.contains("check") && j["check"].is_object()) {
    const auto& c = j["check"];
    doc.check = {c.value("performed", false), c.value("passed", false), c.value("summary", std::string{})};
  }
  doc.checkOverridden = j.contains("override") && j["override"].is_string();
  if (j.contains("waypoints") && j["waypoints"].is_array()) {
    for (std::size_t k = 0; k < j["waypoints"].size(); ++k) {
      const auto& w = j["waypoints"][k];
      const std::string f = "waypoints[" + std::to_string(k) + "]";
      if (!w.is_object()) return rd.error(f, "not an object");
      auto q = rd.vector(w.value("q", json()), f + ".q", dof);
      if (!q) return q.error();
      const double t = w.value("t", 0.0);
      if (!saneNumber(t, 1e7)) return rd.error(f + ".t", "not finite or absurd");
      doc.trajectory.waypoints.push_back({*q, t, w.value("approach", false), w.value("label", std::string{})});
    }
  }
  if (!j.contains("points") || !j["points"].is_array() || j["points"].empty()) return rd.error("points", "missing or empty");
  if (j["points"].size() > kMaxTrajectoryPoints)
    return rd.error("points", std::to_string(j["points"].size()) + " points, more than the limit of " + std::to_string(kMaxTrajectoryPoints));
  for (std::size_t k = 0; k < j["points"].size(); ++k) {
    const auto& p = j["points"][k];
    const std::string f = "points[" + std::to_string(k) + "]";
    if (!p.is_object() || !p.contains("t") || !p["t"].is_number()) return rd.error(f + ".t", "missing number");
    if (!saneNumber(p["t"].get<double>(), 1e7)) return rd.error(f + ".t", "not finite or absurd");
    auto q = rd.vector(p.value("q", json()), f + ".q", dof);
    if (!q) return q.error();
    planning::TrajectoryPoint tp{p["t"].get<double>(), *q, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dof)), {}};
    if (p.contains("qd")) {
      auto qd = rd.vector(p["qd"], f + ".qd", dof);
      if (!qd) return qd.error();
      tp.qd = *qd;
    }
    std::array<double, 7> tcp{};
    if (p.contains("tcp")) {
      auto c = rd.vector(p["tcp"], f + ".tcp", 7);
      if (!c) return c.error();
      for (int i = 0; i < 7; ++i) tcp[static_cast<std::size_t>(i)] = (*c)[i];
    }
    doc.trajectory.points.push_back(std::move(tp));
    doc.tcp.push_back(tcp);
  }
  return doc;
}

}  // namespace

Result<TrajectoryDocument> readJsonTrajectory(const std::string& text, const std::string& source) {
  try {
    auto doc = readUnguarded(text, source);
    if (doc) doc->check.fromFile = true;
    return doc;
  } catch (const json::exception& e) {  // a member of the wrong type read through value()
    return Error::parse(source + ": " + e.what());
  }
}

Result<TrajectoryDocument> loadJsonTrajectory(const std::filesystem::path& path) {
  auto text = readInputFile(path, "trajectory", 512u << 20);
  if (!text) return text.error();
  return readJsonTrajectory(*text, path.string());
}

}  // namespace weldcell::exporting
