// weldcell-cli weld-path: each weld section's path as the torch follows it — points, Psi and AWS
// zone, the rotation about the torch axis chosen along it, the joint path, what cannot be welded
// and why; the optimisation map of one section as CSV, SVG or JSON.
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "PlanningCli.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "weld/RotationMapReport.hpp"

namespace weldcell::cli {
namespace weld_path_command {  // file-local (named: the CLI is a unity build)

using nlohmann::ordered_json;

struct Options {
  std::string project;
  std::string section;
  int pass = 1;
  std::string map;
  std::string plot;
  std::string mapJson;
  bool json = false;
};

ordered_json sectionJson(const project::SectionWeld& w, bool points) {
  ordered_json j{{"section", w.id}, {"pass", w.pass + 1}, {"length_mm", w.path.length() * 1e3},
                 {"points", w.path.points.size()}, {"whole", w.solution.whole(w.map.pointCount)},
                 {"message", w.solution.message}};
  ordered_json pieces = ordered_json::array();
  for (const auto& p : w.solution.pieces)
    pieces.push_back({{"from_mm", w.path.points[static_cast<std::size_t>(p.first)].station.arcLength * 1e3},
                      {"to_mm", w.path.points[static_cast<std::size_t>(p.last)].station.arcLength * 1e3},
                      {"configuration", p.configuration.describe()}, {"cfx", p.configuration.cfx()}, {"cost", p.cost}});
  j["pieces"] = pieces;
  ordered_json gaps = ordered_json::array();
  for (const auto& g : w.solution.gaps)
    gaps.push_back({{"from_mm", g.sFrom * 1e3}, {"to_mm", g.sTo * 1e3}, {"reason", g.reason}});
  j["unwelded"] = gaps;
  if (!points) return j;
  std::vector<double> rotation(w.path.points.size(), 0.0);  // [rad] the welded points'
  std::vector<const kinematics::JointVector*> q(w.path.points.size(), nullptr);
  for (const auto& p : w.solution.pieces)
    for (int i = p.first; i <= p.last; ++i) {
      const auto k = static_cast<std::size_t>(i - p.first);
      rotation[static_cast<std::size_t>(i)] = weld::pieceRotation(w.map, p, k);
      q[static_cast<std::size_t>(i)] = &p.q[k];
    }
  ordered_json pts = ordered_json::array();
  for (std::size_t i = 0; i < w.path.points.size(); ++i) {
    const auto& pt = w.path.points[i];
    ordered_json jp{{"s_mm", pt.station.arcLength * 1e3},
                    {"psi_deg", units::radToDeg(pt.station.psi)},
                    {"zone", std::string(geometry::toString(pt.station.zone))},
                    {"tcp_part_m", {pt.T_part_tcp.translation().x(), pt.T_part_tcp.translation().y(), pt.T_part_tcp.translation().z()}}};
    if (q[i] != nullptr) {
      jp["rotation_deg"] = units::radToDeg(rotation[i]);
      jp["q_deg"] = degreesJson(*q[i]);
    } else {
      jp["rotation_deg"] = nullptr;
      jp["q_deg"] = nullptr;
    }
    pts.push_back(std::move(jp));
  }
  j["path"] = pts;
  return j;
}

int run(const Options& o, const Context& ctx) {
  const bool wantsMap = !o.map.empty() || !o.plot.empty() || !o.mapJson.empty();
  if (wantsMap && o.section.empty()) return ctx.fail("weld-path: --map, --plot and --map-json need --section NAME");
  if (!o.plot.empty() && !(o.plot.size() > 4 && o.plot.substr(o.plot.size() - 4) == ".svg"))
    return ctx.fail("weld-path: --plot writes SVG: give a file name ending in .svg (found " + o.plot + ")");
  auto p = loadPlanningProject(o.project);
  if (!p) return ctx.fail(p.error());
  std::vector<int> sections;
  if (o.section.empty()) {
    for (std::size_t i = 0; i < p->model.sections.size(); ++i) sections.push_back(static_cast<int>(i));
    if (sections.empty())
      return ctx.fail(o.project + ": workpiece '" + p->model.cell.workpiece.name + "' has no weld sections");
  } else {
    auto i = project::findSection(p->model, o.section);
    if (!i) return ctx.fail(i.error().withContext(o.project));
    sections.push_back(*i);
  }
  ordered_json all = ordered_json::array();
  for (int i : sections) {
    project::WeldProgramOptions wo;
    wo.fullMaps = true;  // a report: every cell of the map checked
    auto w = project::planSectionWeld(p->model, *p->world, i, o.pass - 1, wo);
    if (!w) return ctx.fail(w.error().withContext(o.project));
    const struct {
      const std::string& file;
      std::string (*write)(const weld::WeldPath&, const weld::RotationMap&, const weld::WeldSolution&);
    } outs[] = {{o.map, weld::rotationMapCsv}, {o.plot, weld::rotationMapSvg}, {o.mapJson, weld::rotationMapJson}};
    for (const auto& out : outs)
      if (!out.file.empty())
        if (auto st = writeFileAtomically(out.file, out.write(w->path, w->map, w->solution)); !st) return ctx.fail(st.error());
    if (o.json) {
      all.push_back(sectionJson(*w, !o.section.empty()));
      continue;
    }
    double psiMin = 1e9, psiMax = -1e9;
    for (const auto& pt : w->path.points) {
      psiMin = std::min(psiMin, pt.station.psi);
      psiMax = std::max(psiMax, pt.station.psi);
    }
    ctx.out << w->id << (o.pass > 1 ? " pass " + std::to_string(o.pass) : std::string()) << ": " << w->path.points.size()
            << " points over " << w->path.length() * 1e3 << " mm, Psi " << units::radToDeg(psiMin) << ".."
            << units::radToDeg(psiMax) << " deg: " << w->solution.message << '\n';
    if (o.section.empty()) continue;
    for (std::size_t k = 0; k < w->path.points.size(); k += std::max<std::size_t>(1, w->path.points.size() / 12)) {
      const auto& st = w->path.points[k].station;
      ctx.out << "  s " << st.arcLength * 1e3 << " mm  Psi " << units::radToDeg(st.psi) << " deg  " << geometry::toString(st.zone) << '\n';
    }
  }
  if (o.json) ctx.out << (o.section.empty() ? all : all.front()).dump(2) << '\n';
  return kExitOk;  // a report: spans that cannot be welded are part of the answer, not an error
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "The project file (.wcell)")->required();
  sub.add_option("--section", opt->section, "One section by id (b0_crown_heel, ...); default: every section");
  sub.add_option("--pass", opt->pass, "The pass (1 = the root pass)")->check(CLI::PositiveNumber);
  sub.add_option("--map", opt->map, "Write the section's optimisation map as CSV (one row per point x rotation)");
  sub.add_option("--plot", opt->plot, "Write the section's optimisation map as SVG");
  sub.add_option("--map-json", opt->mapJson, "Write the section's optimisation map as JSON");
  sub.add_flag("--json", opt->json, "Print JSON (with --section: every path point, its Psi, zone, rotation and joints)");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"weld-path", "Each weld section's path: Psi, AWS zone, the optimised torch rotation and joint path", setup}};

}  // namespace weld_path_command
}  // namespace weldcell::cli
