// weldcell-cli seams: an imported part's tubes (a STEP B-rep's cylinders, or cylinders fitted to
// its mesh), the joint they make and every brace's seam, as text, JSON and a seam CSV.
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Command.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "geometry/JointSeams.hpp"

namespace weldcell::cli {
namespace seams_command {  // file-local (named: the CLI is a unity build)

using namespace weldcell::geometry;

struct Options {
  std::string part;
  std::string seam;
  bool json = false;
  std::size_t samples = TubeFitSettings{}.samples;
  std::uint64_t seed = TubeFitSettings{}.seed;
  int points = JointSeamSettings{}.seamPoints;
};

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v + 0.0;
  return s.str();
}

std::string vecText(const Eigen::Vector3d& v, int digits) {
  return "(" + fixed(v.x(), digits) + ", " + fixed(v.y(), digits) + ", " + fixed(v.z(), digits) + ")";
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

bool same(const FoundTube& a, const FoundTube& b) { return a.axisPoint == b.axisPoint && a.radius == b.radius; }

std::string seamCsv(const JointSeams& s) {
  std::string csv = "brace,x,y,z,tx,ty,tz,chord_nx,chord_ny,chord_nz,brace_nx,brace_ny,brace_nz\n";
  for (std::size_t b = 0; b < s.seams.size(); ++b)
    for (const SeamPoint& p : s.seams[b]) {
      csv += std::to_string(b);
      for (const Eigen::Vector3d* v : {&p.position, &p.tangent, &p.chordNormal, &p.braceNormal})
        for (int k = 0; k < 3; ++k) csv += ',' + num((*v)[k]);
      csv += '\n';
    }
  return csv;
}

nlohmann::json tubeJson(const FoundTube& t, const std::string& role) {
  nlohmann::json j{{"role", role},
                   {"section", std::string(toString(t.section))},
                   {"axis_point_m", vec(t.axisPoint)},
                   {"axis", vec(t.axis)},
                   {"radius_m", t.radius},
                   {"half_length_m", t.halfLength},
                   {"wall_thickness_m", t.wallThickness},
                   {"residual_m", t.residual},
                   {"support", t.support}};
  if (t.rectangular()) {
    j["width_m"] = 2.0 * t.halfWidth;
    j["height_m"] = 2.0 * t.halfHeight;
    j["width_direction"] = vec(t.widthDirection);
  }
  return j;
}

std::string sectionText(const FoundTube& t) {
  if (t.rectangular())
    return "rectangular " + fixed(units::mToMm(2.0 * t.halfWidth), 2) + " x " + fixed(units::mToMm(2.0 * t.halfHeight), 2) +
           " mm (width along " + vecText(t.widthDirection, 4) + ")";
  return "radius " + fixed(units::mToMm(t.radius), 2) + " mm";
}

std::string tubeText(const FoundTube& t) {
  return "axis point " + vecText(t.axisPoint, 4) + " m, axis " + vecText(t.axis, 4) + ", " + sectionText(t) +
         ", length " + fixed(units::mToMm(2.0 * t.halfLength), 1) + " mm" +
         (t.wallThickness > 0.0 ? ", wall " + fixed(units::mToMm(t.wallThickness), 2) + " mm" : std::string()) +
         ", residual " + fixed(units::mToMm(t.residual), 3) + " mm, support " + std::to_string(t.support);
}

int run(const Options& o, const Context& ctx) {
  JointSeamSettings settings;
  settings.fit.samples = o.samples;
  settings.fit.seed = o.seed;
  settings.seamPoints = o.points;
  auto found = findJointSeams(o.part, settings);
  if (!found) return ctx.fail(found.error());
  const JointSeams& s = *found;
  if (!o.seam.empty())
    if (auto st = writeFileAtomically(o.seam, seamCsv(s)); !st) return ctx.fail(st.error());

  std::vector<const FoundTube*> others;
  for (const FoundTube& t : s.tubes) {
    bool used = same(t, s.joint.chord);
    for (const FoundTube& b : s.joint.braces) used = used || same(t, b);
    if (!used) others.push_back(&t);
  }
  if (o.json) {
    nlohmann::json tubes = nlohmann::json::array();
    tubes.push_back(tubeJson(s.joint.chord, "chord"));
    for (std::size_t b = 0; b < s.joint.braces.size(); ++b) {
      auto j = tubeJson(s.joint.braces[b], "brace");
      const BraceAxis& a = s.geometry.braces[b];
      j["brace"] = b;
      j["angle_deg"] = units::radToDeg(a.angle);
      j["eccentricity_m"] = std::hypot(a.origin.y(), a.origin.z());
      j["seam_length_m"] = s.seamLengths[b];
      tubes.push_back(std::move(j));
    }
    for (const FoundTube* t : others) tubes.push_back(tubeJson(*t, "other"));
    const nlohmann::json out{{"part", o.part},
                             {"source", std::string(toString(s.joint.source))},
                             {"tubes", tubes},
                             {"seam", o.seam.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.seam)},
                             {"seam_points_per_brace", o.points}};
    ctx.out << out.dump(2) << '\n';
    return kExitOk;
  }
  ctx.out << o.part << ": " << s.tubes.size() << " tube" << (s.tubes.size() == 1 ? "" : "s") << ", a chord and "
          << s.joint.braces.size() << " brace" << (s.joint.braces.size() == 1 ? "" : "s")
          << (s.joint.source == TubeSource::Step
                  ? (s.joint.chord.rectangular() ? " (rectangular sections found in slices of the STEP part's tessellation)\n"
                                                 : " (the B-rep's cylindrical faces)\n")
                                                 : s.joint.chord.rectangular()
                                                       ? " (rectangular sections found in slices of the mesh)\n"
                                                       : " (cylinders fitted to " + std::to_string(o.samples) + " surface samples)\n");
  ctx.out << "  chord: " << tubeText(s.joint.chord) << '\n';
  for (std::size_t b = 0; b < s.joint.braces.size(); ++b) {
    const BraceAxis& a = s.geometry.braces[b];
    ctx.out << "  brace " << b << ": " << tubeText(s.joint.braces[b]) << "\n    angle to the chord "
            << fixed(units::radToDeg(a.angle), 2) << " deg, eccentricity "
            << fixed(units::mToMm(std::hypot(a.origin.y(), a.origin.z())), 2) << " mm, seam length "
            << fixed(units::mToMm(s.seamLengths[b]), 1) << " mm\n";
  }
  for (const FoundTube* t : others) ctx.out << "  left out: " << tubeText(*t) << '\n';
  if (!o.seam.empty()) ctx.out << "  seam " << o.seam << '\n';
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("PART", o->part, "The part: a STEP file (.step, .stp) or a mesh (.stl, .ply, .obj, .dae) of a tubular joint")
      ->required();
  sub.add_flag("--json", o->json, "Print the tubes as JSON");
  sub.add_option("--seam", o->seam,
                 "CSV file for the seam points (brace, position, tangent, chord and brace normals; metres, "
                 "the part file's frame)");
  sub.add_option("--points", o->points, "Seam points per brace (default 360)")->check(CLI::Range(3, 100000));
  sub.add_option("--samples", o->samples, "Surface samples for the cylinder fit (default 40000)")
      ->check(CLI::Range(1000, 5000000));
  sub.add_option("--seed", o->seed, "Seed of the sampling and of RANSAC (default 1)");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"seams", "Find the tubes of an imported part, its joint and every brace's seam", setup}};

}  // namespace seams_command
}  // namespace weldcell::cli
