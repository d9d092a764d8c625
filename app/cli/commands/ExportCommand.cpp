// weldcell-cli export: a JSON trajectory to ABB RAPID (.mod), CSV or JSON. The dense check runs
// again against the cell (--project); the start must be the previous segment's end (--after).
// A trajectory that does not pass is refused unless --force (recorded in the file's header).
#include "PlanningCli.hpp"
#include "common/AtomicFile.hpp"
#include "export/ExportGate.hpp"
#include "export/CsvWriter.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"

namespace weldcell::cli {
namespace export_command {  // file-local (named: the CLI is a unity build)

struct Options {
  std::string trajectory, format, out, project, after, module = "WeldCellPath", speed = "v500";
  int zone = 10;
  bool force = false;
};

int run(const Options& o, const Context& ctx) {
  auto doc = exporting::loadJsonTrajectory(o.trajectory);
  if (!doc) return ctx.fail(doc.error());
  exporting::RecheckOptions rc;
  if (!o.after.empty()) {
    auto prev = exporting::loadJsonTrajectory(o.after);
    if (!prev) return ctx.fail(prev.error());
    rc.check.expectedStart = prev->trajectory.points.back().q;
  }
  if (!o.project.empty()) {
    auto p = loadPlanningProject(o.project);
    if (!p) return ctx.fail(p.error());
    const auto report = exporting::recheck(*doc, *p->world, p->model.tool.T_flange_tcp, rc);
    if (!report.passed) ctx.err << o.trajectory << ": dense check failed: " << report.summary() << '\n';
  } else if (!o.after.empty()) {
    return ctx.fail(Error::invalid("--after needs --project (the check runs against the cell)"));
  }
  Result<std::string> text = Error::invalid("unknown format");
  if (o.format == "rapid") {
    exporting::RapidOptions r;
    r.moduleName = o.module;
    r.speed = o.speed;
    r.zone = o.zone;
    r.force = o.force;
    text = exporting::writeRapid(*doc, r);
  } else if (o.format == "csv") {
    text = exporting::writeCsv(*doc, o.force);
  } else {
    text = exporting::writeJsonTrajectory(*doc, o.force);
  }
  if (!text) return ctx.fail(text.error().withContext(o.trajectory));
  if (auto st = writeFileAtomically(o.out, *text); !st) return ctx.fail(st.error());
  ctx.out << "wrote " << o.out << " (" << o.format << ", " << doc->trajectory.points.size() << " points, "
          << doc->trajectory.waypoints.size() << " waypoints)\n";
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("TRAJ", o->trajectory, "The trajectory (.json, weldcell-trajectory)")->required();
  sub.add_option("--format", o->format, "rapid, csv or json")->required()->check(CLI::IsMember({"rapid", "csv", "json"}));
  sub.add_option("--out", o->out, "Output file")->required();
  sub.add_option("--project", o->project, "The cell (.wcell) to re-run the dense check against (required unless --force)");
  sub.add_option("--after", o->after, "The previous segment (.json): this trajectory must start where it ends");
  sub.add_option("--module", o->module, "RAPID module name")->capture_default_str();
  sub.add_option("--speed", o->speed, "RAPID speeddata")->capture_default_str();
  sub.add_option("--zone", o->zone, "RAPID zone between approach points [mm]")->capture_default_str();
  sub.add_flag("--force", o->force, "Export even though the dense check failed or was not run (recorded in the file)");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"export", "Export a JSON trajectory to RAPID, CSV or JSON", setup}};

}  // namespace export_command
}  // namespace weldcell::cli
