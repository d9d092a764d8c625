// weldcell-cli demo: the headless main job, the paper end to end on the bundled demo cell.
//   1. virtual capture of the real cell, the workpiece displaced (200 mm in x, 3 deg yaw)
//   2. registration of the CAD model cloud to both sensors' clouds (global guess + ICP)
//   3. the virtual workpiece moved to the found pose, the weld-section goals made from its seam
//   4. transitions home -> goal 1 -> ... -> home planned, joined, re-checked densely
//   5. RAPID, CSV and JSON written to --out
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "PerceptionCell.hpp"
#include "PlanningCli.hpp"
#include "common/AtomicFile.hpp"
#include "common/Units.hpp"
#include "common/Version.hpp"
#include "export/CsvWriter.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"
#include "export/SequenceDocument.hpp"
#include "perception/ModelCloud.hpp"
#include "perception/Registration.hpp"
#include "perception/VirtualSensor.hpp"
#include "planning/PlanSequence.hpp"
#include "project/CellPerception.hpp"
#include "project/SectionGoals.hpp"
#include "project/WorkpiecePose.hpp"

namespace weldcell::cli {
namespace demo_command {  // file-local (named: the CLI is a unity build)

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct Options {
  std::string project = std::string(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell";
  std::string out = "weldcell-demo-output";
  double offsetX = 0.2;   ///< [m]
  double offsetYaw = 3.0; ///< [deg]
  std::uint64_t seed = 1;
  bool json = false;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const Options& o, const Context& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  ordered_json summary{{"version", kVersion}, {"project", o.project}};

  // --- the real cell: the workpiece where it really is
  auto pc = loadPerceptionCell(o.project);
  if (!pc) return ctx.fail(pc.error());
  const geometry::Pose T_virtual = pc->cell.workpiece.T_world_part;
  const geometry::Pose T_true = project::offsetPartPose(T_virtual, Eigen::Vector3d(o.offsetX, 0, 0), units::degToRad(o.offsetYaw));
  std::vector<perception::SceneObject> scene = pc->fixed;
  scene.push_back({"workpiece", pc->workpiece, T_true});
  auto sensor = perception::VirtualSensor::create(scene);
  if (!sensor) return ctx.fail(sensor.error().withContext(o.project));
  std::vector<perception::PointCloud> clouds;
  for (std::size_t i = 0; i < pc->sensors.size(); ++i)
    clouds.push_back(sensor->capture(pc->sensors[i], o.seed + i));

  // --- registration
  auto model = perception::makeModelCloud(pc->workpiece);
  if (!model) return ctx.fail(model.error().withContext(o.project));
  perception::RegistrationSettings rs;
  rs.uprightRotation = T_virtual.linear();
  rs.maxTilt = perception::kRestingMaxTilt;
  rs.crop = defaultCrop(*pc, 0.35);
  auto reg = perception::registerModel(*model, clouds, rs);
  if (!reg) return ctx.fail(reg.error());
  const auto err = geometry::poseError(reg->T_scene_model, T_true);
  std::size_t capturedPoints = 0;
  for (const auto& c : clouds) capturedPoints += c.size();
  summary["registration"] = {{"converged", reg->converged},
                             {"message", reg->message},
                             {"true_offset", {{"x_m", o.offsetX}, {"yaw_deg", o.offsetYaw}}},
                             {"captured_points", capturedPoints},
                             {"error_mm", err.translation * 1e3},
                             {"error_deg", units::radToDeg(err.rotation)},
                             {"rmse_mm", reg->rmse * 1e3},
                             {"inlier_ratio", reg->inlierRatio},
                             {"time_s", reg->time_s}};
  if (!reg->converged) return ctx.fail("demo: registration did not converge: " + reg->message);

  // --- the virtual cell follows the real one
  auto cellModel = project::loadCellModel(o.project);
  if (!cellModel) return ctx.fail(cellModel.error());
  project::setWorkpiecePose(cellModel->cell, reg->T_scene_model);
  auto world = project::makeCollisionWorld(*cellModel);
  if (!world) return ctx.fail(world.error());
  auto defaults = project::planRequestFromCell(*cellModel);
  if (!defaults) return ctx.fail(defaults.error());
  // the goals come from the seam of the workpiece where it really is (turned about the torch
  // axis where that makes a section reachable without collision)
  project::SectionGoalOptions sg;
  sg.collisionFree = project::collisionCheckOf(*world);
  cellModel->cell.goals = project::goalsFromSections(*cellModel, sg);
  auto goals = project::planningGoals(*cellModel, *world);
  if (!goals) return ctx.fail(goals.error());

  // --- transitions
  planning::SequenceRequest sr;
  sr.home = cellModel->home;
  sr.goals = *goals;
  sr.returnHome = true;
  sr.base = *defaults;
  const auto seq = planning::planSequence(*world, cellModel->tool.T_flange_tcp, sr);
  ordered_json legs = ordered_json::array();
  for (std::size_t i = 0; i < seq.legs.size(); ++i) {
    const auto& l = seq.legs[i];
    legs.push_back({{"transition", seq.names[i]},
                    {"status", planning::toString(l.status)},
                    {"planning_time_s", l.planning_time_s},
                    {"ic_pos", l.ic_pos},
                    {"ic_orient", l.ic_orient},
                    {"joint_path_length", l.joint_path_length},
                    {"tcp_path_length", l.tcp_path_length},
                    {"duration_s", l.duration_s}});
  }
  summary["planner"] = planning::toString(sr.base.planner);
  summary["transitions"] = legs;
  summary["trajectory"] = {{"ok", seq.ok},
                           {"message", seq.message},
                           {"duration_s", seq.trajectory.duration()},
                           {"dense_check", seq.check.summary()}};

  // --- export (only a trajectory that passed the dense check)
  if (seq.ok && seq.check.passed) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) return ctx.fail(Error::io(o.out + ": cannot create folder: " + ec.message()));
    exporting::ToolInfo tool;
    tool.T_flange_tcp = cellModel->tool.T_flange_tcp;
    const auto doc = exporting::makeSequenceDocument(cellModel->robot, tool, seq, planning::toString(sr.base.planner),
                                                     planning::toString(sr.base.objective));
    const fs::path dir(o.out);
    struct Out {
      fs::path path;
      Result<std::string> text;
    };
    const Out outs[] = {{dir / "weldcell_demo.mod", exporting::writeRapid(doc)},
                        {dir / "weldcell_demo.csv", exporting::writeCsv(doc)},
                        {dir / "weldcell_demo.json", exporting::writeJsonTrajectory(doc)}};
    ordered_json files = ordered_json::array();
    for (const auto& f : outs) {
      if (!f.text) return ctx.fail(f.text.error().withContext(f.path.string()));
      if (auto st = writeFileAtomically(f.path, *f.text); !st) return ctx.fail(st.error());
      files.push_back(f.path.string());
    }
    summary["exported"] = files;
  }
  summary["total_time_s"] = secondsSince(t0);

  if (o.json) {
    ctx.out << summary.dump(2) << '\n';
  } else {
    const auto& r = summary["registration"];
    ctx.out << "WeldCell " << kVersion << " demo: " << o.project << "\n"
            << "1. capture: 2 virtual RGB-D sensors, " << capturedPoints << " points; real workpiece displaced "
            << o.offsetX * 1e3 << " mm in x and " << o.offsetYaw << " deg in yaw\n"
            << "2. registration: " << reg->message << "\n"
            << "   pose error " << r["error_mm"].get<double>() << " mm, " << r["error_deg"].get<double>()
            << " deg; rmse " << r["rmse_mm"].get<double>() << " mm; " << reg->time_s << " s\n"
            << "3. virtual workpiece moved to the found pose; " << goals->size() << " weld-section goals from its seam\n"
            << "4. transitions (" << planning::toString(sr.base.planner) << "):\n";
    for (const auto& l : legs)
      ctx.out << "   " << l["transition"].get<std::string>() << ": " << l["status"].get<std::string>() << ", planning "
              << l["planning_time_s"].get<double>() * 1e3 << " ms, IC(c_pos) " << l["ic_pos"].get<double>()
              << ", IC(c_orient) " << l["ic_orient"].get<double>() << ", " << l["duration_s"].get<double>() << " s\n";
    ctx.out << "   trajectory " << seq.trajectory.duration() << " s, dense check: " << seq.check.summary() << "\n";
    if (summary.contains("exported")) {
      ctx.out << "5. exported:";
      for (const auto& f : summary["exported"]) ctx.out << ' ' << f.get<std::string>();
      ctx.out << '\n';
    }
    ctx.out << "total " << summary["total_time_s"].get<double>() << " s\n";
  }
  if (!seq.ok) return ctx.fail("demo: " + seq.message);
  if (!seq.check.passed) return ctx.fail("demo: the trajectory failed the dense check: " + seq.check.summary());
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("--project", opt->project, "Project to run on (default: the bundled TKY demo cell)");
  sub.add_option("--out", opt->out, "Folder for the RAPID, CSV and JSON outputs");
  sub.add_option("--offset-x", opt->offsetX, "Displacement of the real workpiece along x [m]");
  sub.add_option("--offset-yaw", opt->offsetYaw, "Rotation of the real workpiece about z [deg]");
  sub.add_option("--seed", opt->seed, "Seed of the sensor noise");
  sub.add_flag("--json", opt->json, "Print the summary as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"demo", "Run the paper end to end on the demo cell: capture, register, plan, check, export",
                           setup}};

}  // namespace demo_command
}  // namespace weldcell::cli
