// weldcell-cli check: re-checks a JSON trajectory against a cell densely (limits,
// velocities, accelerations, collisions); exit 1 naming the first failing time.
#include "PlanningCli.hpp"
#include "common/Units.hpp"
#include "export/JsonTrajectory.hpp"
#include "planning/TrajectoryCheck.hpp"

namespace weldcell::cli {
namespace check_command {  // file-local (named: the CLI is a unity build)

struct Options {
  std::string project, trajectory;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  auto p = loadPlanningProject(o.project);
  if (!p) return ctx.fail(p.error());
  auto doc = exporting::loadJsonTrajectory(o.trajectory);
  if (!doc) return ctx.fail(doc.error());
  if (doc->trajectory.jointNames != p->model.robot.activeJointNames())
    return ctx.fail(o.trajectory + ": joint_names do not match robot '" + p->model.robot.name + "'");
  const auto report = planning::checkTrajectory(*p->world, p->model.tool.T_flange_tcp, doc->trajectory);
  if (o.json) {
    nlohmann::ordered_json j{{"passed", report.passed},
                             {"summary", report.summary()},
                             {"states_checked", report.statesChecked},
                             {"max_joint_step_deg", units::radToDeg(report.maxJointStep)},
                             {"max_tcp_step_m", report.maxTcpStep},
                             {"issues", nlohmann::ordered_json::array()}};
    for (const auto& i : report.issues)
      j["issues"].push_back({{"kind", planning::toString(i.kind)}, {"t", i.t}, {"message", i.message}});
    ctx.out << j.dump(2) << '\n';
  } else {
    ctx.out << o.trajectory << ": " << report.summary() << '\n';
    for (const auto& i : report.issues) ctx.out << "  t = " << i.t << " s: " << planning::toString(i.kind) << ": " << i.message << '\n';
  }
  if (!report.passed) {
    ctx.err << "weldcell-cli: error: " << o.trajectory << ": check failed at " << report.summary() << '\n';
    return kExitUserError;
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("PROJECT", o->project, "The project file (.wcell)")->required();
  sub.add_option("TRAJ", o->trajectory, "The trajectory (.json, weldcell-trajectory)")->required();
  sub.add_flag("--json", o->json, "Print the report as JSON");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"check", "Densely re-check a trajectory against a cell", setup}};

}  // namespace check_command
}  // namespace weldcell::cli
