// weldcell-cli joint: a parametric T, Y or K joint as a mesh, its seam as CSV, its weld sections.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliOptions.hpp"
#include "Command.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/Seam.hpp"
#include "geometry/TubularJoint.hpp"
#include "geometry/WeldSection.hpp"

namespace weldcell::cli {
namespace joint_command {  // file-local (named: the CLI is a unity build)

using namespace weldcell::geometry;

struct Options {
  std::string type = "Y";
  std::string out;
  std::string seam;
  std::vector<std::string> chordDiameter, chordThickness, chordLength, gap;
  std::vector<std::string> braceDiameter, braceThickness, braceLength, braceAngle, bracePosition;
  std::string lean;
  int segments = 96;
  int segmentsAlong = 16;
  int sections = 4;
  double standoff = 0.015;
  double workAngle = 0.0;
  double travelAngle = 0.0;
  bool json = false;
};

/// Every value of a repeatable comma-list flag.
Result<std::vector<double>> values(const std::vector<std::string>& texts, const std::string& flag) {
  std::vector<double> all;
  for (const auto& t : texts) {
    auto v = parseNumberList(t, flag);
    if (!v) return v.error();
    all.insert(all.end(), v->begin(), v->end());
  }
  return all;
}

/// One value for the whole joint, or none (keep the default).
Status single(const std::vector<std::string>& texts, const std::string& flag, double& target, double scale = 1.0) {
  auto v = values(texts, flag);
  if (!v) return v.error();
  if (v->empty()) return {};
  if (v->size() != 1) return Error::invalid(flag + ": expected one value, got " + std::to_string(v->size()));
  target = v->front() * scale;
  return {};
}

/// One value for every brace, or one value per brace.
Status perBrace(const std::vector<std::string>& texts, const std::string& flag, TubularJointParameters& p,
                double BraceParameters::*field, double scale = 1.0) {
  auto v = values(texts, flag);
  if (!v) return v.error();
  if (v->empty()) return {};
  if (v->size() != 1 && v->size() != p.braces.size())
    return Error::invalid(flag + ": expected 1 or " + std::to_string(p.braces.size()) + " values for a " +
                          std::string(toString(p.type)) + " joint, got " + std::to_string(v->size()));
  for (std::size_t i = 0; i < p.braces.size(); ++i) p.braces[i].*field = (*v)[v->size() == 1 ? 0 : i] * scale;
  return {};
}

/// Core field names in messages become the flags a user typed.
std::string withFlagNames(std::string message) {
  static const std::vector<std::pair<std::string, std::string>> names{{"chordOuterDiameter", "--chord-diameter"},
                                                                      {"chordWallThickness", "--chord-thickness"},
                                                                      {"chordLength", "--chord-length"},
                                                                      {"gap", "--gap"},
                                                                      {".outerDiameter", " --brace-diameter"},
                                                                      {".wallThickness", " --brace-thickness"},
                                                                      {".length", " --brace-length"},
                                                                      {".angle", " --brace-angle"},
                                                                      {".position", " --brace-position"},
                                                                      {"segmentsAround", "--segments"},
                                                                      {"segmentsAlong", "--segments-along"},
                                                                      {"sectionsPerBrace", "--sections"},
                                                                      {"standoff", "--standoff"},
                                                                      {"workAngle", "--work-angle"},
                                                                      {"travelAngle", "--travel-angle"}};
  const auto colon = message.find(':');
  if (colon == std::string::npos) return message;
  std::string head = message.substr(0, colon);
  for (const auto& [core, flag] : names) {
    const auto at = head.find(core);
    if (at == std::string::npos) continue;
    head.replace(at, core.size(), flag);
    if (head.rfind("braces[", 0) == 0) {  // "braces[1] --brace-angle" -> "--brace-angle (brace 1)"
      const auto close = head.find(']');
      head = head.substr(close + 2) + " (brace " + head.substr(7, close - 7) + ")";
    }
    break;
  }
  return head + message.substr(colon);
}

Result<TubularJointParameters> parameters(const Options& o) {
  auto type = parseTubularJointType(o.type);
  if (!type) return type.error().withContext("--type");
  TubularJointParameters p = TubularJointParameters::defaults(*type);
  for (auto s : {single(o.chordDiameter, "--chord-diameter", p.chordOuterDiameter),
                 single(o.chordThickness, "--chord-thickness", p.chordWallThickness),
                 single(o.chordLength, "--chord-length", p.chordLength), single(o.gap, "--gap", p.gap),
                 perBrace(o.braceDiameter, "--brace-diameter", p, &BraceParameters::outerDiameter),
                 perBrace(o.braceThickness, "--brace-thickness", p, &BraceParameters::wallThickness),
                 perBrace(o.braceLength, "--brace-length", p, &BraceParameters::length),
                 perBrace(o.braceAngle, "--brace-angle", p, &BraceParameters::angle, units::degToRad(1.0)),
                 perBrace(o.bracePosition, "--brace-position", p, &BraceParameters::position)})
    if (!s) return s.error();
  if (!o.gap.empty() && p.type != TubularJointType::K) return Error::invalid("--gap: only K joints have a gap");
  if (!o.bracePosition.empty() && p.type == TubularJointType::K)
    return Error::invalid("--brace-position: a K joint's brace positions follow from --gap");
  if (!o.lean.empty()) {
    if (p.type == TubularJointType::K) return Error::invalid("--lean: a K joint's braces lean apart");
    if (o.lean != "+x" && o.lean != "-x") return Error::invalid("--lean: '" + o.lean + "' is not +x or -x");
    p.braces[0].lean = o.lean == "+x" ? BraceLean::PlusX : BraceLean::MinusX;
  }
  if (auto s = validate(p); !s) return Error::invalid(withFlagNames(s.error().message));
  return p;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string sectionAt(const std::vector<WeldSection>& sections, int brace, double t) {
  for (const auto& s : sections) {
    if (s.brace != brace) continue;
    for (double u : {t, t - 2 * units::kPi, t + 2 * units::kPi})
      if (u >= s.tStart && u < s.tEnd) return s.name;
  }
  return "";
}

std::string seamCsv(const TubularJointParameters& p, const std::vector<WeldSection>& sections, int count) {
  std::string csv =
      "brace,t_deg,x,y,z,tangent_x,tangent_y,tangent_z,chord_normal_x,chord_normal_y,chord_normal_z,"
      "brace_normal_x,brace_normal_y,brace_normal_z,section\n";
  for (int b = 0; b < static_cast<int>(p.braces.size()); ++b) {
    auto seam = sampleSeam(p, b, count);
    if (!seam) continue;  // parameters were validated
    for (const SeamPoint& s : *seam) {
      csv += std::to_string(b) + ',' + num(units::radToDeg(s.t));
      for (const Eigen::Vector3d* v : {&s.position, &s.tangent, &s.chordNormal, &s.braceNormal})
        for (int k = 0; k < 3; ++k) csv += ',' + num((*v)[k]);
      csv += ',' + sectionAt(sections, b, s.t) + '\n';
    }
  }
  return csv;
}

nlohmann::json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

int run(const Options& o, const Context& ctx) {
  auto params = parameters(o);
  if (!params) return ctx.fail(params.error());
  const TubularJointParameters& p = *params;
  const auto t0 = std::chrono::steady_clock::now();
  auto mesh = makeTubularJointMesh(p, {o.segments, o.segmentsAlong});
  const auto t1 = std::chrono::steady_clock::now();
  if (!mesh) return ctx.fail(withFlagNames(mesh.error().message));
  WeldSectionSettings ws;
  ws.sectionsPerBrace = o.sections;
  ws.standoff = o.standoff;
  ws.workAngle = units::degToRad(o.workAngle);
  ws.travelAngle = units::degToRad(o.travelAngle);
  auto sections = makeWeldSections(p, ws);
  if (!sections) return ctx.fail(withFlagNames(sections.error().message));
  if (auto s = saveMesh(o.out, *mesh); !s) return ctx.fail(s.error());
  if (!o.seam.empty())
    if (auto s = writeFileAtomically(o.seam, seamCsv(p, *sections, o.segments)); !s) return ctx.fail(s.error());
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();

  auto axes = resolveBraces(p);
  nlohmann::json braces = nlohmann::json::array();
  for (std::size_t i = 0; i < p.braces.size(); ++i) {
    const auto& b = p.braces[i];
    const auto& a = (*axes)[i];
    braces.push_back({{"index", i},
                      {"outer_diameter_m", b.outerDiameter},
                      {"wall_thickness_m", b.wallThickness},
                      {"length_m", b.length},
                      {"angle_deg", units::radToDeg(b.angle)},
                      {"axis_origin_m", vec(a.origin)},
                      {"axis_direction", vec(a.d)}});
  }
  nlohmann::json js = nlohmann::json::array();
  for (const auto& s : *sections) {
    const auto q = toXyzQuat(s.T_part_approach);
    js.push_back({{"brace", s.brace},
                  {"name", s.name},
                  {"t_start_deg", units::radToDeg(s.tStart)},
                  {"t_end_deg", units::radToDeg(s.tEnd)},
                  {"start_m", vec(s.start.position)},
                  {"approach", {{"position", {q[0], q[1], q[2]}}, {"quaternion", {q[3], q[4], q[5], q[6]}}}}});
  }
  const auto box = mesh->bounds();
  nlohmann::json summary{{"type", std::string(toString(p.type))},
                         {"chord",
                          {{"outer_diameter_m", p.chordOuterDiameter},
                           {"wall_thickness_m", p.chordWallThickness},
                           {"length_m", p.chordLength}}},
                         {"braces", braces},
                         {"mesh",
                          {{"path", o.out},
                           {"vertices", mesh->vertexCount()},
                           {"triangles", mesh->triangleCount()},
                           {"watertight", mesh->isWatertight()},
                           {"volume_m3", mesh->signedVolume()},
                           {"surface_area_m2", mesh->surfaceArea()},
                           {"bounds_min_m", vec(box.min())},
                           {"bounds_max_m", vec(box.max())},
                           {"generation_ms", ms}}},
                         {"seam", o.seam.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.seam)},
                         {"standoff_m", o.standoff},
                         {"sections", js}};
  if (p.type == TubularJointType::K) summary["gap_m"] = p.gap;
  if (o.json) {
    ctx.out << summary.dump(2) << '\n';
    return kExitOk;
  }
  ctx.out << toString(p.type) << " joint: chord " << p.chordOuterDiameter << " m x " << p.chordWallThickness << " m x "
          << p.chordLength << " m, " << p.braces.size() << " brace(s)\n"
          << "  mesh " << o.out << ": " << mesh->vertexCount() << " vertices, " << mesh->triangleCount()
          << " triangles, " << (mesh->isWatertight() ? "watertight" : "NOT watertight") << ", volume "
          << mesh->signedVolume() << " m^3 (" << static_cast<int>(ms + 0.5) << " ms)\n";
  if (!o.seam.empty()) ctx.out << "  seam " << o.seam << '\n';
  for (const auto& s : *sections) {
    const auto q = toXyzQuat(s.T_part_approach);
    ctx.out << "  brace " << s.brace << " " << s.name << ": t " << units::radToDeg(s.tStart) << " .. " << units::radToDeg(s.tEnd)
            << " deg, approach at (" << q[0] << ", " << q[1] << ", " << q[2] << ") m\n";
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("--type", o->type, "Joint type: T, Y or K")->required();
  sub.add_option("--out", o->out, "Mesh file to write (.stl or .ply)")->required();
  sub.add_option("--seam", o->seam, "CSV file for the seam points (brace, t, position, tangent, normals, section)");
  sub.add_option("--chord-diameter", o->chordDiameter, "Chord outer diameter [m] (default 0.5)");
  sub.add_option("--chord-thickness", o->chordThickness, "Chord wall thickness [m] (default 0.02)");
  sub.add_option("--chord-length", o->chordLength, "Chord length [m] (default 2)");
  sub.add_option("--brace-diameter", o->braceDiameter, "Brace outer diameter(s) [m], one or one per brace");
  sub.add_option("--brace-thickness", o->braceThickness, "Brace wall thickness(es) [m]");
  sub.add_option("--brace-length", o->braceLength, "Brace length(s) from the chord axis to the brace end [m]");
  sub.add_option("--brace-angle", o->braceAngle,
                 "Brace angle(s) to the chord [deg], repeatable or a comma list (K: two)");
  sub.add_option("--brace-position", o->bracePosition, "T/Y: x where the brace axis meets the chord axis [m]");
  sub.add_option("--lean", o->lean, "T/Y: the brace leans towards +x (default) or -x");
  sub.add_option("--gap", o->gap, "K: gap between the brace toes along the chord top [m] (default 0.06)");
  sub.add_option("--segments", o->segments, "Segments around each tube, also the seam's points (default 96)");
  sub.add_option("--segments-along", o->segmentsAlong, "Segments along each tube (default 16)");
  sub.add_option("--sections", o->sections, "Weld sections per brace (default 4)");
  sub.add_option("--standoff", o->standoff, "Approach stand-off from the seam [m] (default 0.015)");
  sub.add_option("--work-angle", o->workAngle, "Torch work angle [deg] (default 0)");
  sub.add_option("--travel-angle", o->travelAngle, "Torch travel (push) angle [deg] (default 0)");
  sub.add_flag("--json", o->json, "Print the summary as JSON");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"joint", "Make a tubular T, Y or K joint: mesh, seam and weld sections", setup}};

}  // namespace joint_command
}  // namespace weldcell::cli
