// The "tubular_joint" member of a project file: geometry::TubularJointParameters in JSON.
#include <cmath>

#include "common/Units.hpp"
#include "project/detail/ProjectJson.hpp"

namespace weldcell::project::detail {

geometry::TubularJointParameters tubularJointFromJson(JsonObjectReader& r) {
  const std::string typeText = r.requiredString("type");
  const auto type = geometry::parseTubularJointType(typeText);
  if (!type) fail(r.field("type"), "expected \"T\", \"Y\" or \"K\", found \"" + typeText + "\"");
  geometry::TubularJointParameters p = geometry::TubularJointParameters::defaults(*type);
  p.chordOuterDiameter = r.number("chord_outer_diameter", p.chordOuterDiameter);
  p.chordWallThickness = r.number("chord_wall_thickness", p.chordWallThickness);
  p.chordLength = r.number("chord_length", p.chordLength);
  p.gap = r.number("gap", p.gap);
  if (r.has("braces")) {
    const std::vector<geometry::BraceParameters> defaults = p.braces;
    p.braces.clear();
    r.objects(
        "braces",
        [&](JsonObjectReader& b, std::size_t i) {
          geometry::BraceParameters brace = i < defaults.size() ? defaults[i] : geometry::BraceParameters{};
          brace.outerDiameter = b.number("outer_diameter", brace.outerDiameter);
          brace.wallThickness = b.number("wall_thickness", brace.wallThickness);
          brace.length = b.number("length", brace.length);
          brace.angle = units::degToRad(b.number("angle_deg", units::radToDeg(brace.angle)));
          brace.position = b.number("position", brace.position);
          const std::string lean = b.string("lean", brace.lean == geometry::BraceLean::PlusX ? "+x" : "-x");
          if (lean == "+x") brace.lean = geometry::BraceLean::PlusX;
          else if (lean == "-x") brace.lean = geometry::BraceLean::MinusX;
          else fail(b.field("lean"), "expected \"+x\" or \"-x\", found \"" + lean + "\"");
          p.braces.push_back(brace);
        },
        /*keepOverlays=*/true);
  }
  const Status valid = geometry::validate(p);
  if (!valid) fail(r.path(), valid.error().message);
  return p;
}

Json tubularJointToJson(const geometry::TubularJointParameters& p) {
  Json j = Json::object();
  j["type"] = std::string(geometry::toString(p.type));
  j["chord_outer_diameter"] = p.chordOuterDiameter;
  j["chord_wall_thickness"] = p.chordWallThickness;
  j["chord_length"] = p.chordLength;
  if (p.type == geometry::TubularJointType::K) j["gap"] = p.gap;
  Json braces = Json::array();
  for (const auto& b : p.braces) {
    Json jb = Json::object();
    jb["outer_diameter"] = b.outerDiameter;
    jb["wall_thickness"] = b.wallThickness;
    jb["length"] = b.length;
    jb["angle_deg"] = tidy(units::radToDeg(b.angle));
    if (p.type != geometry::TubularJointType::K) {
      jb["position"] = b.position;
      jb["lean"] = b.lean == geometry::BraceLean::PlusX ? "+x" : "-x";
    }
    braces.push_back(std::move(jb));
  }
  j["braces"] = std::move(braces);
  return j;
}

}  // namespace weldcell::project::detail
