// weldcell-cli sweep: the paper's Fig. 4 — registration score and pose error vs offset.
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "PerceptionCell.hpp"
#include "common/Units.hpp"
#include "perception/Sweep.hpp"
#include "project/CellPerception.hpp"

namespace weldcell::cli {
namespace sweep_command {  // file-local (named: the CLI is a unity build)


struct Options {
  std::string project, axis = "x", method = "global-icp", compare, csv, plot;
  double max = 0.6;
  int steps = 7;
  std::uint64_t seed = 1;
  double modelVoxel = 0.003;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  auto axis = perception::sweepAxisFromString(o.axis);
  if (!axis) return ctx.fail(Error::invalid("--axis: '" + o.axis + "' is not x, y, z or yaw"));
  auto method = parseRegistrationMethod(o.method, "--method");
  if (!method) return ctx.fail(method.error());
  std::optional<perception::RegistrationMethod> compare;
  if (!o.compare.empty()) {
    auto c = parseRegistrationMethod(o.compare, "--compare");
    if (!c) return ctx.fail(c.error());
    compare = *c;
    if (*compare == *method)
      return ctx.fail(Error::invalid("--compare: '" + o.compare + "' is the --method already swept; name another"));
  }
  if (!o.plot.empty() && std::filesystem::path(o.plot).extension() != ".svg")
    return ctx.fail(Error::unsupported("--plot: '" + o.plot +
                                       "': the plot is written as SVG, give a file name ending in .svg"));
  auto pc = loadPerceptionCell(o.project);
  if (!pc) return ctx.fail(pc.error());
  perception::SweepScene scene;
  scene.workpiece = pc->workpiece;
  scene.T_world_part = pc->cell.workpiece.T_world_part;
  scene.fixed = pc->fixed;
  scene.sensors = pc->sensors;
  perception::ModelCloudSettings ms;
  ms.voxel = o.modelVoxel;
  auto model = perception::makeModelCloud(pc->workpiece, ms);
  if (!model) return ctx.fail(model.error().withContext(o.project));
  scene.modelCloud = std::move(*model);
  perception::SweepSettings s;
  s.axis = *axis;
  s.maxOffset = *axis == perception::SweepAxis::Yaw ? units::degToRad(o.max) : o.max;
  s.steps = o.steps;
  s.seed = o.seed;
  s.registration.method = *method;
  s.registration.uprightRotation = scene.T_world_part.linear();
  s.registration.maxTilt = project::kCellMaxTilt;
  s.registration.maxVerdictTilt = perception::kRestingVerdictTilt;  // the verdict of register and demo on a cell
  const double reach = *axis == perception::SweepAxis::Yaw ? 0.0 : std::abs(o.max);
  s.registration.crop = defaultCrop(*pc, 0.3 + reach);
  s.registration.supportPlane = project::benchSupportPlane(pc->cell);
  std::vector<perception::SweepMethod> methods{{o.method, s.registration}};
  if (compare) {
    methods.push_back({o.compare, s.registration});
    methods.back().registration.method = *compare;
  }
  auto series = perception::runSweepComparison(scene, s, methods);
  if (!series) return ctx.fail(series.error());
  const auto& rows = series->front().rows;  // --method's
  const Status csv = compare ? perception::writeSweepCsv(o.csv, *series, s.axis)
                             : perception::writeSweepCsv(o.csv, rows, s.axis);
  if (!csv) return ctx.fail(csv.error());
  if (!o.plot.empty()) {
    const std::string title = compare ? "Registration (" + o.method + " and " + o.compare + ") vs offset in " + o.axis
                                      : "Registration (" + o.method + ") vs offset in " + o.axis;
    const Status st = compare ? perception::writeSweepSvg(o.plot, *series, s.axis, title)
                              : perception::writeSweepSvg(o.plot, rows, s.axis, title);
    if (!st) return ctx.fail(st.error());
  }
  const bool yaw = s.axis == perception::SweepAxis::Yaw;
  const auto rowsJson = [&](const std::vector<perception::SweepRow>& rs) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rs) {
      const bool refused = !r.error.empty();  // no pose: no errors to report
      const auto value = [&](double v) { return refused ? nlohmann::json(nullptr) : nlohmann::json(v); };
      j.push_back({{"offset", yaw ? units::radToDeg(r.offset) : r.offset},
                   {"converged", r.result.converged},
                   {"translation_error", value(r.translationError)},
                   {"rotation_error_deg", value(units::radToDeg(r.rotationError))},
                   {"fitness", value(r.result.fitness)},
                   {"rmse", value(r.result.rmse)},
                   {"inlier_ratio", value(r.result.inlierRatio)},
                   {"time_s", r.result.time},
                   {"message", r.result.message}});
    }
    return j;
  };
  if (o.json) {
    nlohmann::json out{{"axis", o.axis}, {"method", o.method}, {"rows", rowsJson(rows)}, {"csv", o.csv}};
    if (compare) out["compare"] = {{"method", o.compare}, {"rows", rowsJson(series->back().rows)}};
    ctx.out << out.dump(2) << '\n';
  } else {
    for (const auto& se : *series) {
      if (compare) ctx.out << se.method << ":\n";
      for (const auto& r : se.rows)
        if (!r.error.empty()) {
          ctx.out << (yaw ? units::radToDeg(r.offset) : r.offset * 1000.0) << (yaw ? " deg" : " mm") << ": refused: " << r.error
                  << '\n';
        } else {
          ctx.out << (yaw ? units::radToDeg(r.offset) : r.offset * 1000.0) << (yaw ? " deg" : " mm") << ": "
                  << (r.result.converged ? "converged" : "NOT converged") << ", error " << r.translationError * 1000.0
                  << " mm / " << units::radToDeg(r.rotationError) << " deg, rmse " << r.result.rmse * 1000.0 << " mm\n";
        }
    }
    ctx.out << "-> " << o.csv << (o.plot.empty() ? "" : ", " + o.plot) << '\n';
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "Project file (.wcell)")->required();
  sub.add_option("--axis", opt->axis, "x | y | z | yaw");
  sub.add_option("--max", opt->max, "Largest offset: metres for x/y/z, degrees for yaw");
  sub.add_option("--steps", opt->steps, "Offsets from 0 to --max");
  sub.add_option("--method", opt->method, "icp | icp-plane | global-icp (icp starts at the virtual pose)");
  sub.add_option("--compare", opt->compare,
                 "A second method (icp | icp-plane | global-icp) run on the same captures and drawn beside --method "
                 "(icp: the paper's PCL point-to-point ICP, its Fig. 4); the CSV gets a method column");
  sub.add_option("--seed", opt->seed, "Noise seed");
  sub.add_option("--model-voxel", opt->modelVoxel, "Voxel leaf of the model cloud [m]");
  sub.add_option("--csv", opt->csv, "CSV to write")->required();
  sub.add_option("--plot", opt->plot, "SVG plot to write");
  sub.add_flag("--json", opt->json, "Print the rows as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"sweep", "Registration robustness vs workpiece offset (paper Fig. 4): CSV and SVG", setup}};

}  // namespace sweep_command
}  // namespace weldcell::cli
