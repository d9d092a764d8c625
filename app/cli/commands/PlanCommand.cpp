// weldcell-cli plan: one transition of a cell (home or a goal -> a goal), planned, timed and
// densely checked; optionally written as a JSON trajectory.
#include <iostream>

#include "PlanningCli.hpp"
#include "common/AtomicFile.hpp"
#include "export/JsonTrajectory.hpp"
#include "planning/MotionPlanner.hpp"

namespace weldcell::cli {
namespace plan_command {  // file-local (named: the CLI is a unity build)

struct Options {
  std::string project, from = "home", to, planner, objective, out;
  double time = 0;
  long long seed = -1;
  bool json = false, force = false;
};

int run(const Options& o, const Context& ctx) {
  auto p = loadPlanningProject(o.project);
  if (!p) return ctx.fail(p.error());
  auto from = resolveStop(*p, o.from);
  if (!from) return ctx.fail(from.error());
  auto to = resolveStop(*p, o.to);
  if (!to) return ctx.fail(to.error());
  planning::PlanRequest r = p->defaults;
  if (!o.planner.empty()) {
    auto pl = planning::parsePlanner(o.planner);
    if (!pl) return ctx.fail(pl.error().withContext("--planner"));
    r.planner = *pl;
  }
  if (auto st = parseObjectiveOption(o.objective, r.objective); !st) return ctx.fail(st.error());
  if (o.time > 0) r.timeLimit = o.time;
  else if (o.time < 0) return ctx.fail(Error::invalid("--time must be positive"));
  if (o.seed >= 0) r.seed = static_cast<std::uint32_t>(o.seed);
  r.start = from->configurations.front();
  r.goals = to->configurations;
  const auto res = planning::plan(*p->world, p->model.tool.T_flange_tcp, r);

  if (!o.out.empty() && (res.ok() || res.status == planning::PlanStatus::CheckFailed)) {
    exporting::ToolInfo tool;
    tool.T_flange_tcp = p->model.tool.T_flange_tcp;
    auto result = res;
    if (!result.trajectory.waypoints.empty()) {
      result.trajectory.waypoints.front().label = o.from;
      result.trajectory.waypoints.back().label = o.to;
      result.trajectory.waypoints.back().approach = o.to != "home";
    }
    auto doc = exporting::makeDocument(p->model.robot, tool, result, planning::toString(r.planner),
                                       planning::toString(r.objective));
    auto text = exporting::writeJsonTrajectory(doc, o.force);
    if (!text) return ctx.fail(text.error().withContext(o.out));
    if (auto st = writeFileAtomically(o.out, *text); !st) return ctx.fail(st.error());
  }
  if (o.json) {
    nlohmann::ordered_json j{{"status", planning::toString(res.status)},
                             {"message", res.message},
                             {"planner", planning::toString(r.planner)},
                             {"objective", planning::toString(r.objective)},
                             {"seed", r.seed},
                             {"planning_time_s", res.planningTime},
                             {"ic_pos", res.icPos},
                             {"ic_orient", res.icOrient},
                             {"joint_path_length", res.jointLength},
                             {"tcp_path_length", res.tcpLength},
                             {"duration_s", res.duration},
                             {"check", res.check.summary()},
                             {"waypoints", nlohmann::ordered_json::array()}};
    for (const auto& w : res.waypoints) j["waypoints"].push_back(degreesJson(w));
    ctx.out << j.dump(2) << '\n';
  } else {
    ctx.out << o.from << " -> " << o.to << ": " << planning::toString(res.status) << " (" << res.message << ")\n";
    if (res.ok() || res.status == planning::PlanStatus::CheckFailed) {
      ctx.out << "  planner " << planning::toString(r.planner) << ", seed " << r.seed << ", planning "
              << res.planningTime * 1e3 << " ms\n"
              << "  joint path " << res.jointLength << " rad, TCP path " << res.tcpLength << " m, "
              << res.waypoints.size() << " waypoints, duration " << res.duration << " s\n"
              << "  IC(c_pos) " << res.icPos << ", IC(c_orient) " << res.icOrient << "\n"
              << "  dense check: " << res.check.summary() << "\n";
    }
  }
  return res.ok() ? kExitOk : kExitUserError;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("PROJECT", o->project, "The project file (.wcell)")->required();
  sub.add_option("--from", o->from, "Start: 'home' or a goal name")->capture_default_str();
  sub.add_option("--to", o->to, "Goal name")->required();
  sub.add_option("--planner", o->planner, "BiTRRT (default), PRMstar, LBTRRT, RRTConnect, RRTstar");
  sub.add_option("--objective", o->objective, kObjectiveHelp);
  sub.add_option("--time", o->time, "Planner time limit [s] (default: the cell's)");
  sub.add_option("--seed", o->seed, "RNG seed (default: the cell's)");
  sub.add_option("--out", o->out, "Write the trajectory as JSON (weldcell-trajectory)");
  sub.add_flag("--force", o->force, "Write --out even when the dense check failed (recorded in the file)");
  sub.add_flag("--json", o->json, "Print the result as JSON");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"plan", "Plan one transition (home or goal -> goal) of a cell", setup}};

}  // namespace plan_command
}  // namespace weldcell::cli
