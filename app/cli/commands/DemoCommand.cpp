// weldcell-cli demo: the headless main job on the bundled demo cell, as an operator runs it:
//   1. the virtual sensors capture the real cell, its workpiece displaced (100 mm in y, 3 deg yaw)
//   2. project::runWeldJob: the CAD model cloud registered to the clouds (global guess + ICP),
//      the virtual workpiece and its goals moved to the found pose, the weld program made
//      (weld paths on the seam, the torch rotation optimised, approach/weld/retract, transitions
//      planned, timed, densely checked) and written as ArcWelding RAPID, CSV and JSON to --out
#include <filesystem>
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "ProgramSummary.hpp"
#include "common/DataPaths.hpp"
#include "common/Units.hpp"
#include "common/Version.hpp"
#include "project/CellPerception.hpp"
#include "project/WeldJob.hpp"

namespace weldcell::cli {
namespace demo_command {  // file-local (named: the CLI is a unity build)

using nlohmann::ordered_json;

struct Options {
  std::string project;  ///< empty: the bundled demo cell in the data folder (common/DataPaths)
  std::string out = "weldcell-demo-output";
  double offsetX = 0.0;   ///< [m] towards or away from the arm (it welds every section whole to ~+0.08 m)
  double offsetY = 0.1;   ///< [m] along the bench, the part sliding on its saddles
  double offsetYaw = 3.0; ///< [deg]
  std::uint64_t seed = 1;
  bool json = false;
};

int run(const Options& options, const Context& ctx) {
  Options o = options;
  if (o.project.empty()) {
    auto demo = demoProjectFile();
    if (!demo) return ctx.fail(demo.error().withContext("demo"));
    o.project = demo->string();
  }
  auto model = project::loadCellModel(o.project);
  if (!model) return ctx.fail(model.error());

  // --- the real cell: the workpiece where it really is, seen by the cell's sensors
  project::CellCaptureOptions capture;
  capture.T_world_part_real = project::offsetPartPose(model->cell.workpiece.T_world_part, Eigen::Vector3d(o.offsetX, o.offsetY, 0),
                                                      units::degToRad(o.offsetYaw));
  capture.seed = o.seed;
  auto clouds = project::captureCell(*model, capture);
  if (!clouds) return ctx.fail(clouds.error().withContext(o.project));
  std::size_t capturedPoints = 0;
  for (const auto& c : *clouds) capturedPoints += c.size();

  // --- registration -> weld program -> export, the core's main job
  project::WeldJobOptions job;
  job.clouds = std::move(*clouds);
  job.outDir = o.out;
  job.stem = "weldcell_demo";
  auto result = project::runWeldJob(*model, job);
  if (!result) return ctx.fail("demo: " + result.error().message);
  const auto& reg = *result->registration;
  const auto err = geometry::poseError(reg.T_scene_model, capture.T_world_part_real);

  ordered_json summary{{"version", kVersion}, {"project", o.project}};
  summary["registration"] = {{"converged", reg.converged},
                             {"message", reg.message},
                             {"true_offset", {{"x_m", o.offsetX}, {"y_m", o.offsetY}, {"yaw_deg", o.offsetYaw}}},
                             {"captured_points", capturedPoints},
                             {"error_mm", err.translation * 1e3},
                             {"error_deg", units::radToDeg(err.rotation)},
                             {"rmse_mm", reg.rmse * 1e3},
                             {"inlier_ratio", reg.inlierRatio},
                             {"time_s", reg.time}};
  summary["program"] = programSummaryJson(result->plan);
  ordered_json files = ordered_json::array();
  for (const auto& f : result->written) files.push_back(f.string());
  summary["exported"] = files;
  summary["total_time_s"] = result->registrationTime + result->programTime + result->exportTime;

  if (o.json) {
    ctx.out << summary.dump(2) << '\n';
  } else {
    ctx.out << "WeldCell " << kVersion << " demo: " << o.project << "\n"
            << "1. capture: " << job.clouds.size() << " virtual RGB-D sensors, " << capturedPoints
            << " points; real workpiece displaced " << o.offsetX * 1e3 << " mm in x, " << o.offsetY * 1e3 << " mm in y and "
            << o.offsetYaw << " deg in yaw\n"
            << "2. registration: " << reg.message << "\n"
            << "   pose error " << err.translation * 1e3 << " mm, " << units::radToDeg(err.rotation) << " deg; rmse "
            << reg.rmse * 1e3 << " mm; " << reg.time << " s\n"
            << "3. virtual workpiece and its goals moved to the found pose\n"
            << "4. weld program (" << result->plan.welds.size() << " weld paths, " << result->plan.transitions.size()
            << " transitions):\n";
    printProgramSummary(ctx.out, result->plan, "   ");
    if (!result->written.empty()) {
      ctx.out << "5. exported:";
      for (const auto& f : result->written) ctx.out << ' ' << f.string();
      ctx.out << '\n';
    }
    ctx.out << "total " << summary["total_time_s"].get<double>() << " s\n";
  }
  if (!result->plan.ok) return ctx.fail("demo: " + result->plan.message);
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("--project", opt->project, "Project to run on (default: the bundled TKY demo cell, projects/tky-demo in the data folder)");
  sub.add_option("--out", opt->out, "Folder for the RAPID, CSV and JSON outputs");
  sub.add_option("--offset-x", opt->offsetX, "Displacement of the real workpiece along x [m]");
  sub.add_option("--offset-y", opt->offsetY, "Displacement of the real workpiece along y [m]");
  sub.add_option("--offset-yaw", opt->offsetYaw, "Rotation of the real workpiece about z [deg]");
  sub.add_option("--seed", opt->seed, "Seed of the sensor noise");
  sub.add_flag("--json", opt->json, "Print the summary as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"demo",
                           "Run the main job on the demo cell: capture, register, make the weld program, check, export",
                           setup}};

}  // namespace demo_command
}  // namespace weldcell::cli
