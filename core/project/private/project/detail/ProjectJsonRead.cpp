// Reading a current-version project document into a Cell, checking every field.
#include <algorithm>
#include <cmath>
#include <set>

#include "common/Units.hpp"
#include "project/detail/ProjectJson.hpp"

namespace weldcell::project::detail {
namespace {

using std::filesystem::path;

void requirePositive(const std::string& field, double v) {
  if (!(v > 0.0)) fail(field, "must be positive");
}

void requireIn(const std::string& field, double v, double lo, double hi) {
  if (v < lo || v > hi) fail(field, "must be in [" + Json(lo).dump() + ", " + Json(hi).dump() + "]");
}

Eigen::VectorXd degreesToRadians(const std::vector<double>& deg) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(deg.size()));
  for (std::size_t i = 0; i < deg.size(); ++i) q[static_cast<Eigen::Index>(i)] = units::degToRad(deg[i]);
  return q;
}

std::string checkedName(JsonObjectReader& r, std::set<std::string>& seen, const char* what) {
  const std::string name = r.requiredString("name");
  if (!seen.insert(name).second) fail(r.field("name"), std::string("another ") + what + " is already called \"" + name + "\"");
  return name;
}

RobotSetup readRobot(JsonObjectReader& r, const path& base) {
  RobotSetup robot;
  if (!r.has("urdf")) fail(r.field("urdf"), "missing (required)");
  robot.urdf = r.path("urdf", base);
  if (robot.urdf.empty()) fail(r.field("urdf"), "must not be empty");
  for (const auto& p : r.strings("package_paths")) {
    const path pp(p);
    robot.packagePaths.push_back((pp.is_absolute() ? pp : base / pp).lexically_normal());
  }
  robot.baseLink = r.string("base_link");
  robot.tipLink = r.string("tip_link");
  robot.T_world_base = r.pose("pose");
  if (const auto pedestal = r.vector3("pedestal")) {
    for (int i = 0; i < 3; ++i) requirePositive(r.field("pedestal") + "[" + std::to_string(i) + "]", (*pedestal)[i]);
    robot.pedestal = *pedestal;
  }
  return robot;
}

ToolSetup readTool(JsonObjectReader& r, const path& base) {
  ToolSetup tool;
  tool.name = r.string("name");
  tool.file = r.path("file", base);
  tool.mesh = r.path("mesh", base);
  if (!tool.file.empty() && (r.has("mesh") || r.has("tcp")))
    fail(r.field(r.has("mesh") ? "mesh" : "tcp"), "give either a tool \"file\" or an inline \"mesh\"/\"tcp\", not both");
  tool.T_flange_tcp = r.pose("tcp");
  return tool;
}

Workbench readWorkbench(JsonObjectReader& r) {
  Workbench bench;
  if (const auto size = r.vector3("size")) {
    for (int i = 0; i < 3; ++i) requirePositive(r.field("size") + "[" + std::to_string(i) + "]", (*size)[i]);
    bench.size = *size;
  }
  bench.T_world_bench = r.pose("pose", bench.T_world_bench);
  return bench;
}

/// A list of section ids: each non-empty, none twice.
std::vector<std::string> sectionIds(JsonObjectReader& r, const std::string& key) {
  std::vector<std::string> ids = r.strings(key);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string at = r.field(key) + "[" + std::to_string(i) + "]";
    if (ids[i].empty()) fail(at, "a section id must not be empty (e.g. \"b0_crown_heel\")");
    if (!seen.insert(ids[i]).second) fail(at, "\"" + ids[i] + "\" is listed twice");
  }
  return ids;
}

/// The operator's program: rotation curves, the section order, the skipped sections (version 4).
void readProgram(JsonObjectReader& r, Workpiece& w) {
  if (const Json* curves = r.get("rotation_curves")) {
    r.object("rotation_curves", [&](JsonObjectReader& c) {  // an object: the reader checked it
      for (auto it = curves->begin(); it != curves->end(); ++it) {
        const std::string& id = it.key();
        if (id.empty()) fail(c.path(), "a section id must not be empty (e.g. \"b0_crown_heel\")");
        if (!it.value().is_array())
          fail(c.field(id), "expected an array of points {\"s\", \"rotation_deg\"}, found " + typeName(it.value()));
        if (it.value().empty()) fail(c.field(id), "needs at least one point {\"s\", \"rotation_deg\"}");
        weld::RotationCurve curve;
        c.objects(
            id,
            [&](JsonObjectReader& o, std::size_t i) {
              weld::CurvePoint p;
              p.arcLength = o.requiredNumber("s");
              if (p.arcLength < 0.0) fail(o.field("s"), "must not be negative (metres along the section's seam)");
              if (i > 0 && !(p.arcLength > curve.points.back().arcLength))
                fail(o.field("s"), "must be greater than the previous point's (" + Json(curve.points.back().arcLength).dump() + ")");
              const double deg = o.requiredNumber("rotation_deg");
              requireIn(o.field("rotation_deg"), deg, -360.0, 360.0);
              p.rotation = units::degToRad(deg);
              curve.points.push_back(p);
            },
            /*keepOverlays=*/true);
        if (const Status valid = weld::validate(curve, c.field(id)); !valid) {  // a backstop: checked above
          const std::string prefix = c.field(id) + ": ";
          const std::string& m = valid.error().message;
          fail(c.field(id), m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m);
        }
        w.rotationCurves[id] = std::move(curve);
      }
    });
  }
  w.programOrder = sectionIds(r, "program_order");
  const std::vector<std::string> skipped = sectionIds(r, "skipped_sections");
  w.skippedSections.insert(skipped.begin(), skipped.end());
}

Workpiece readWorkpiece(JsonObjectReader& r, const path& base) {
  Workpiece w;
  w.name = r.string("name", w.name);
  const bool hasMesh = r.has("mesh");
  const bool hasJoint = r.has("tubular_joint");
  if (hasMesh == hasJoint)
    fail(r.path(), hasMesh ? "give either \"mesh\" or \"tubular_joint\", not both" : "needs a \"mesh\" or a \"tubular_joint\"");
  if (hasMesh) {
    w.mesh = r.path("mesh", base);
    if (w.mesh.empty()) fail(r.field("mesh"), "must not be empty");
  } else {
    r.object("tubular_joint", [&](JsonObjectReader& j) { w.joint = tubularJointFromJson(j); });
  }
  if (r.has("found_tubes")) {
    if (hasJoint) fail(r.field("found_tubes"), "belongs to a mesh workpiece (the tubes found in it), not a tubular_joint");
    r.object("found_tubes", [&](JsonObjectReader& f) { w.foundJoint = foundJointFromJson(f); });
  }
  r.object("weld_sections", [&](JsonObjectReader& s) {
    const long long n = s.integer("per_brace", w.sections.sectionsPerBrace);
    if (n < 1 || n > 360) fail(s.field("per_brace"), "must be in [1, 360]");
    w.sections.sectionsPerBrace = static_cast<int>(n);
    w.sections.standoff = s.number("standoff", w.sections.standoff);
    if (w.sections.standoff < 0) fail(s.field("standoff"), "must not be negative");
    w.sections.workAngle = units::degToRad(s.number("work_angle_deg", units::radToDeg(w.sections.workAngle)));
    if (std::abs(w.sections.workAngle) >= units::kPi / 2) fail(s.field("work_angle_deg"), "must be in (-90, 90)");
    w.sections.travelAngle = units::degToRad(s.number("travel_angle_deg", units::radToDeg(w.sections.travelAngle)));
    if (std::abs(w.sections.travelAngle) >= units::kPi / 2) fail(s.field("travel_angle_deg"), "must be in (-90, 90)");
  });
  r.object("weld_procedure", [&](JsonObjectReader& p) { w.procedure = weldProcedureFromJson(p, w.procedure); });
  requireValidProcedure(w.procedure, r.field("weld_procedure"));
  if (const Json* overrides = r.get("section_procedures")) {
    r.object("section_procedures", [&](JsonObjectReader& s) {  // an object: the reader checked it
      for (auto it = overrides->begin(); it != overrides->end(); ++it) {
        const std::string& id = it.key();
        if (id.empty()) fail(s.path(), "a section id must not be empty (e.g. \"b0_crown_heel\")");
        s.object(id, [&](JsonObjectReader& o) { w.sectionProcedures[id] = weldProcedureFromJson(o, w.procedure); });
        requireValidProcedure(w.sectionProcedures[id], s.field(id));
      }
    });
  }
  readProgram(r, w);
  w.T_world_part = r.pose("pose");
  return w;
}

Fixture readFixture(JsonObjectReader& r, const path& base, std::set<std::string>& names) {
  Fixture f;
  f.name = checkedName(r, names, "fixture");
  const bool hasBox = r.has("box");
  const bool hasMesh = r.has("mesh");
  if (hasBox == hasMesh)
    fail(r.path(), hasBox ? "give either \"box\" or \"mesh\", not both" : "needs a \"box\" (size [m]) or a \"mesh\"");
  if (hasBox) {
    f.shape = Fixture::Shape::Box;
    f.boxSize = *r.vector3("box");
    for (int i = 0; i < 3; ++i) requirePositive(r.field("box") + "[" + std::to_string(i) + "]", f.boxSize[i]);
  } else {
    f.shape = Fixture::Shape::Mesh;
    f.mesh = r.path("mesh", base);
    if (f.mesh.empty()) fail(r.field("mesh"), "must not be empty");
  }
  f.T_world_fixture = r.pose("pose");
  f.extra = r.unknownFields();
  return f;
}

void readIntrinsics(JsonObjectReader& r, perception::Intrinsics& k) {
  const long long w = r.integer("width", k.width);
  const long long h = r.integer("height", k.height);
  if (w <= 0 || w > 100000) fail(r.field("width"), "must be a positive pixel count");
  if (h <= 0 || h > 100000) fail(r.field("height"), "must be a positive pixel count");
  k.width = static_cast<int>(w);
  k.height = static_cast<int>(h);
  k.fx = r.number("fx", k.fx);
  requirePositive(r.field("fx"), k.fx);
  k.fy = r.number("fy", k.fy);
  requirePositive(r.field("fy"), k.fy);
  k.cx = r.number("cx", k.cx);
  requireIn(r.field("cx"), k.cx, 0.0, static_cast<double>(k.width));
  k.cy = r.number("cy", k.cy);
  requireIn(r.field("cy"), k.cy, 0.0, static_cast<double>(k.height));
  k.minRange = r.number("min_range", k.minRange);
  requirePositive(r.field("min_range"), k.minRange);
  k.maxRange = r.number("max_range", k.maxRange);
  if (!(k.maxRange > k.minRange)) fail(r.field("max_range"), "must be greater than min_range");
}

void readNoise(JsonObjectReader& r, perception::NoiseModel& n) {
  const std::string type = r.string("type", n.type == perception::NoiseModel::Type::None ? "none" : "kinect");
  if (type == "none") n.type = perception::NoiseModel::Type::None;
  else if (type == "kinect") n.type = perception::NoiseModel::Type::Kinect;
  else fail(r.field("type"), "expected \"kinect\" or \"none\", found \"" + type + "\"");
  n.sigmaA = r.number("sigma_a", n.sigmaA);
  if (n.sigmaA < 0) fail(r.field("sigma_a"), "must not be negative");
  n.sigmaB = r.number("sigma_b", n.sigmaB);
  if (n.sigmaB < 0) fail(r.field("sigma_b"), "must not be negative");
  n.sigmaZ0 = r.number("sigma_z0", n.sigmaZ0);
  n.flyingPixelProbability = r.number("flying_pixel_probability", n.flyingPixelProbability);
  requireIn(r.field("flying_pixel_probability"), n.flyingPixelProbability, 0.0, 1.0);
  n.edgeJump = r.number("edge_jump", n.edgeJump);
  requirePositive(r.field("edge_jump"), n.edgeJump);
}

CellSensor readSensor(JsonObjectReader& r, std::set<std::string>& names) {
  CellSensor s;
  s.name = checkedName(r, names, "sensor");
  s.T_world_sensor = r.pose("pose");
  r.object("intrinsics", [&](JsonObjectReader& k) { readIntrinsics(k, s.intrinsics); });
  r.object("noise", [&](JsonObjectReader& n) { readNoise(n, s.noise); });
  s.extra = r.unknownFields();
  return s;
}

Goal readGoal(JsonObjectReader& r, std::set<std::string>& names) {
  Goal g;
  g.name = checkedName(r, names, "goal");
  if (!r.has("pose")) fail(r.field("pose"), "missing (required)");
  g.T_world_tcp = r.pose("pose");
  r.object("source", [&](JsonObjectReader& s) {
    const long long brace = s.integer("brace", 0);
    const long long section = s.integer("section", -1);
    if (brace < 0 || brace > 1000) fail(s.field("brace"), "must be a brace index (0, 1, ...)");
    if (!s.has("section")) fail(s.field("section"), "missing (required)");
    if (section < 0 || section > 100000) fail(s.field("section"), "must be a section index (0, 1, ...)");
    g.source = SectionRef{static_cast<int>(brace), static_cast<int>(section)};
  });
  if (const auto q = r.numbers("preferred_solution_deg")) g.preferredConfiguration = degreesToRadians(*q);
  g.extra = r.unknownFields();
  return g;
}

template <std::size_t N>
std::string oneOf(JsonObjectReader& r, const std::string& key, const std::string& fallback, const char* const (&allowed)[N]) {
  const std::string v = r.string(key, fallback);
  if (std::find(std::begin(allowed), std::end(allowed), v) != std::end(allowed)) return v;
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  fail(r.field(key), "unknown value \"" + v + "\" (one of " + list + ")");
}

PlannerSettings readPlanner(JsonObjectReader& r) {
  PlannerSettings p;
  p.planner = oneOf(r, "planner", p.planner, PlannerSettings::kPlanners);
  p.objective = oneOf(r, "objective", p.objective, PlannerSettings::kObjectives);
  p.timeLimit = r.number("time_limit_s", p.timeLimit);
  requirePositive(r.field("time_limit_s"), p.timeLimit);
  const long long seed = r.integer("seed", static_cast<long long>(p.seed));
  if (seed < 0) fail(r.field("seed"), "must not be negative");
  p.seed = static_cast<std::uint64_t>(seed);
  p.weightPosition = r.number("weight_position", p.weightPosition);
  if (p.weightPosition < 0) fail(r.field("weight_position"), "must not be negative");
  p.weightOrientation = r.number("weight_orientation", p.weightOrientation);
  if (p.weightOrientation < 0) fail(r.field("weight_orientation"), "must not be negative");
  p.range = r.number("range_rad", p.range);
  if (p.range < 0) fail(r.field("range_rad"), "must not be negative (0: the planner's default)");
  p.collisionResolution = r.number("collision_resolution_rad", p.collisionResolution);
  requirePositive(r.field("collision_resolution_rad"), p.collisionResolution);
  p.simplify = r.boolean("simplify", p.simplify);
  p.velocityScale = r.number("velocity_scale", p.velocityScale);
  if (!(p.velocityScale > 0 && p.velocityScale <= 1)) fail(r.field("velocity_scale"), "must be in (0, 1]");
  p.accelerationScale = r.number("acceleration_scale", p.accelerationScale);
  if (!(p.accelerationScale > 0 && p.accelerationScale <= 1)) fail(r.field("acceleration_scale"), "must be in (0, 1]");
  return p;
}

}  // namespace

Cell cellFromJson(const Json& doc, const path& base) {
  JsonObjectReader r(doc, "");
  r.get("format");   // checked by the caller
  r.get("version");
  Cell cell;
  cell.name = r.string("name");
  cell.description = r.string("description");
  if (!r.has("robot")) fail("robot", "missing (required)");
  r.object("robot", [&](JsonObjectReader& o) { cell.robot = readRobot(o, base); });
  r.object("tool", [&](JsonObjectReader& o) { cell.tool = readTool(o, base); });
  r.object("workbench", [&](JsonObjectReader& o) { cell.workbench = readWorkbench(o); });
  cell.T_world_work = r.pose("work_frame");
  if (!r.has("workpiece")) fail("workpiece", "missing (required)");
  r.object("workpiece", [&](JsonObjectReader& o) { cell.workpiece = readWorkpiece(o, base); });
  std::set<std::string> fixtureNames, sensorNames, goalNames;
  r.objects("fixtures", [&](JsonObjectReader& o, std::size_t) { cell.fixtures.push_back(readFixture(o, base, fixtureNames)); });
  if (r.has("sensors")) {
    cell.sensors.clear();
    r.objects("sensors", [&](JsonObjectReader& o, std::size_t) { cell.sensors.push_back(readSensor(o, sensorNames)); });
  }
  if (const auto home = r.numbers("home_deg")) cell.home = degreesToRadians(*home);
  r.objects("goals", [&](JsonObjectReader& o, std::size_t) { cell.goals.push_back(readGoal(o, goalNames)); });
  r.object("planner", [&](JsonObjectReader& o) { cell.planner = readPlanner(o); });
  cell.extra = r.unknownFields();
  return cell;
}

}  // namespace weldcell::project::detail
