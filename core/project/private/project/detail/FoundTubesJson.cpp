// The "found_tubes" member of a mesh workpiece: geometry::FoundJoint in JSON (version 5; version
// 6 adds rectangular tubes: "section", "half_width", "half_height" and "width_direction"). Every
// number is written as nlohmann writes doubles (shortest round trip), so a reload gives the
// tubes bit for bit and the same weld sections; the file never refits.
#include <cmath>
#include <sstream>

#include "geometry/JointFromTubes.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/Seam.hpp"
#include "project/detail/ProjectJson.hpp"

namespace weldcell::project::detail {
namespace {

Json vector3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json tubeToJson(const geometry::FoundTube& t) {
  Json j = Json::object();
  j["axis_point"] = vector3(t.axisPoint);
  j["axis"] = vector3(t.axis);
  j["radius"] = t.radius;
  j["half_length"] = t.halfLength;
  j["wall_thickness"] = t.wallThickness;
  j["residual"] = t.residual;
  j["support"] = t.support;
  if (t.rectangular()) {  // round tubes are written as version 5 wrote them
    j["section"] = std::string(geometry::toString(t.section));
    j["half_width"] = t.halfWidth;
    j["half_height"] = t.halfHeight;
    j["width_direction"] = vector3(t.widthDirection);
  }
  return j;
}

geometry::FoundTube tubeFromJson(JsonObjectReader& r) {
  geometry::FoundTube t;
  auto point = r.vector3("axis_point");
  if (!point) fail(r.field("axis_point"), "missing (required): a point on the tube's axis [m]");
  t.axisPoint = *point;
  auto axis = r.vector3("axis");
  if (!axis) fail(r.field("axis"), "missing (required): the tube's axis direction");
  if (!(axis->norm() > 1e-9)) fail(r.field("axis"), "must not be the zero vector");
  t.axis = *axis;
  t.radius = r.requiredNumber("radius");
  if (!(t.radius > 0.0)) fail(r.field("radius"), "must be a positive length [m]");
  t.halfLength = r.requiredNumber("half_length");
  if (!(t.halfLength > 0.0)) fail(r.field("half_length"), "must be a positive length [m]");
  t.wallThickness = r.number("wall_thickness", 0.0);
  if (!(t.wallThickness >= 0.0 && t.wallThickness < t.radius))
    fail(r.field("wall_thickness"), "must be in [0, radius) [m] (0: unknown)");
  t.residual = r.number("residual", 0.0);
  if (!(t.residual >= 0.0)) fail(r.field("residual"), "must not be negative [m]");
  const long long support = r.integer("support", 0);
  if (support < 0) fail(r.field("support"), "must not be negative");
  t.support = static_cast<std::size_t>(support);
  const std::string section = r.string("section", "round");
  if (section == "round") return t;
  if (section != "rectangular") fail(r.field("section"), "expected \"round\" or \"rectangular\", found \"" + section + "\"");
  t.section = geometry::TubeSection::Rectangular;
  t.halfWidth = r.requiredNumber("half_width");
  if (!(t.halfWidth > 0.0)) fail(r.field("half_width"), "must be a positive length [m]");
  t.halfHeight = r.requiredNumber("half_height");
  if (!(t.halfHeight > 0.0)) fail(r.field("half_height"), "must be a positive length [m]");
  auto width = r.vector3("width_direction");
  if (!width) fail(r.field("width_direction"), "missing (required): the direction of the section's width, across the axis");
  if (!(std::abs(width->norm() - 1.0) <= 1e-6)) fail(r.field("width_direction"), "must be a unit vector");
  t.widthDirection = *width;  // as written: a reload gives the tube bit for bit
  if (!(std::abs(t.radius - std::hypot(t.halfWidth, t.halfHeight)) <= 1e-9 * t.radius))
    fail(r.field("radius"), "must be hypot(half_width, half_height) for a rectangular section");
  return t;
}

}  // namespace

geometry::FoundJoint foundJointFromJson(JsonObjectReader& r) {
  geometry::FoundJoint joint;
  const std::string source = r.string("source", "mesh");
  if (source == "mesh") joint.source = geometry::TubeSource::Mesh;
  else if (source == "step") joint.source = geometry::TubeSource::Step;
  else fail(r.field("source"), "expected \"mesh\" or \"step\", found \"" + source + "\"");
  if (!r.has("chord")) fail(r.field("chord"), "missing (required)");
  r.object("chord", [&](JsonObjectReader& c) { joint.chord = tubeFromJson(c); });
  if (!r.has("braces")) fail(r.field("braces"), "missing (required): at least one brace");
  r.objects(
      "braces", [&](JsonObjectReader& b, std::size_t) { joint.braces.push_back(tubeFromJson(b)); },
      /*keepOverlays=*/true);
  if (joint.braces.empty()) fail(r.field("braces"), "must hold at least one brace");
  // What the seams need of the tubes (a brace narrower than the chord, not parallel to it, and a
  // rectangular one landing whole on the chord, as the joint finder requires).
  auto g = geometry::jointGeometry(joint);
  if (!g) fail(r.path(), g.error().message);
  const double tolerance = geometry::JointFromTubesSettings{}.endTolerance;
  for (std::size_t i = 0; i < g->braces.size(); ++i) {
    if (geometry::roundOnRound(*g, g->braces[i])) continue;
    const double over = geometry::braceOverhang(*g, g->braces[i]);
    if (!(over > tolerance)) continue;
    std::ostringstream mm;
    mm.precision(4);
    mm << over * 1e3;
    fail(r.path(), "braces[" + std::to_string(i) + "] overhangs the chord by " + mm.str() +
                       " mm: a brace must land whole on the chord");
  }
  return joint;
}

Json foundJointToJson(const geometry::FoundJoint& joint) {
  Json j = Json::object();
  j["source"] = std::string(geometry::toString(joint.source));
  j["chord"] = tubeToJson(joint.chord);
  Json braces = Json::array();
  for (const auto& b : joint.braces) braces.push_back(tubeToJson(b));
  j["braces"] = std::move(braces);
  return j;
}

}  // namespace weldcell::project::detail
