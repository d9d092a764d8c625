// The "weld_procedure" and "section_procedures" members of a project file's workpiece:
// weld::WeldProcedure in JSON (lengths [m], speeds [m/s], angles *_deg, times _s, frequency _hz).
#include "common/Units.hpp"
#include "project/detail/ProjectJson.hpp"

namespace weldcell::project::detail {
namespace {

double degrees(JsonObjectReader& r, const std::string& key, double fallbackRad) {
  return units::degToRad(r.number(key, units::radToDeg(fallbackRad)));
}

weld::Weave weaveFromJson(JsonObjectReader& r, weld::Weave w) {
  const std::string shape = r.string("shape", std::string(weld::toString(w.shape)));
  const auto parsed = weld::parseWeaveShape(shape);
  if (!parsed) fail(r.field("shape"), "unknown value \"" + shape + "\" (one of none, zigzag, triangle)");
  w.shape = *parsed;
  w.width = r.number("width", w.width);
  w.frequency = r.number("frequency_hz", w.frequency);
  w.dwell = r.number("dwell_s", w.dwell);
  return w;
}

weld::WeldPass passFromJson(JsonObjectReader& r, weld::WeldPass p) {
  p.lateralOffset = r.number("lateral_offset", p.lateralOffset);
  p.normalOffset = r.number("normal_offset", p.normalOffset);
  p.workAngleOffset = degrees(r, "work_angle_offset_deg", p.workAngleOffset);
  return p;
}

}  // namespace

weld::WeldProcedure weldProcedureFromJson(JsonObjectReader& r, const weld::WeldProcedure& base) {
  weld::WeldProcedure p = base;
  p.travelSpeed = r.number("travel_speed", p.travelSpeed);
  p.standoff = r.number("standoff", p.standoff);
  const std::string rule = r.string("work_angle_rule", std::string(weld::toString(p.workAngleRule)));
  const auto parsedRule = weld::parseWorkAngleRule(rule);
  if (!parsedRule) fail(r.field("work_angle_rule"), "unknown value \"" + rule + "\" (one of bisector)");
  p.workAngleRule = *parsedRule;
  p.workAngleOffset = degrees(r, "work_angle_offset_deg", p.workAngleOffset);
  p.travelAngle = degrees(r, "travel_angle_deg", p.travelAngle);
  r.object("weave", [&](JsonObjectReader& w) { p.weave = weaveFromJson(w, p.weave); });
  p.approachDistance = r.number("approach_distance", p.approachDistance);
  p.retractDistance = r.number("retract_distance", p.retractDistance);
  p.approachSpeed = r.number("approach_speed", p.approachSpeed);
  p.pathSpacing = r.number("path_spacing", p.pathSpacing);
  if (r.has("passes")) {
    p.passes.clear();
    r.objects(
        "passes",
        [&](JsonObjectReader& o, std::size_t i) {
          p.passes.push_back(passFromJson(o, i < base.passes.size() ? base.passes[i] : weld::WeldPass{}));
        },
        /*keepOverlays=*/true);
  }
  return p;
}

Json weldProcedureToJson(const weld::WeldProcedure& p) {
  Json passes = Json::array();
  for (const auto& pass : p.passes)
    passes.push_back(Json{{"lateral_offset", pass.lateralOffset},
                          {"normal_offset", pass.normalOffset},
                          {"work_angle_offset_deg", tidy(units::radToDeg(pass.workAngleOffset))}});
  return Json{{"travel_speed", p.travelSpeed},
              {"standoff", p.standoff},
              {"work_angle_rule", std::string(weld::toString(p.workAngleRule))},
              {"work_angle_offset_deg", tidy(units::radToDeg(p.workAngleOffset))},
              {"travel_angle_deg", tidy(units::radToDeg(p.travelAngle))},
              {"weave", Json{{"shape", std::string(weld::toString(p.weave.shape))},
                             {"width", p.weave.width},
                             {"frequency_hz", p.weave.frequency},
                             {"dwell_s", p.weave.dwell}}},
              {"approach_distance", p.approachDistance},
              {"retract_distance", p.retractDistance},
              {"approach_speed", p.approachSpeed},
              {"path_spacing", p.pathSpacing},
              {"passes", std::move(passes)}};
}

Json weldProcedureOverrideToJson(const weld::WeldProcedure& p, const weld::WeldProcedure& base) {
  const Json full = weldProcedureToJson(p);
  const Json reference = weldProcedureToJson(base);
  Json out = Json::object();
  for (auto it = full.begin(); it != full.end(); ++it) {
    const Json& ref = reference.at(it.key());
    if (it.value() == ref) continue;
    if (it.value().is_object()) {  // the weave: only its members that differ
      Json sub = Json::object();
      for (auto m = it.value().begin(); m != it.value().end(); ++m)
        if (m.value() != ref.at(m.key())) sub[m.key()] = m.value();
      out[it.key()] = std::move(sub);
    } else {
      out[it.key()] = it.value();  // a number, a name, or the whole list of passes
    }
  }
  return out;
}

void requireValidProcedure(const weld::WeldProcedure& p, const std::string& context) {
  const Status valid = weld::validate(p, context);
  if (valid) return;
  // "<context>: <member>: <problem>" -> field "<context>.<member>", as every other field is named.
  const std::string& message = valid.error().message;
  const std::string prefix = context + ": ";
  const std::string rest = message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
  const auto colon = rest.find(": ");
  if (colon == std::string::npos) fail(context, rest);
  fail(context + "." + rest.substr(0, colon), rest.substr(colon + 2));
}

}  // namespace weldcell::project::detail
