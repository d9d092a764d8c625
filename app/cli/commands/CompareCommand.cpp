// weldcell-cli compare: the planner comparison of paper Figs. 5 and 7 on a cell's goals.
#include "CliOptions.hpp"
#include "PlanningCli.hpp"
#include "common/AtomicFile.hpp"
#include "planning/ComparisonReport.hpp"
#include "project/CellComparison.hpp"

namespace weldcell::cli {
namespace compare_command {  // file-local (named: the CLI is a unity build)

std::filesystem::path sibling(const std::filesystem::path& p, const std::string& suffix) {
  return p.parent_path() / (p.stem().string() + suffix + p.extension().string());
}

struct Options {
  std::string project, goals, planners, objective, csv, plot;
  int trials = 15;
  double time = 1.0;
  long long seed = 1;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  if (o.trials < 1) return ctx.fail(Error::invalid("--trials must be at least 1"));
  if (!(o.time > 0)) return ctx.fail(Error::invalid("--time must be positive"));
  auto p = loadPlanningProject(o.project);
  if (!p) return ctx.fail(p.error());
  planning::ComparisonSpec spec;
  if (!o.planners.empty()) {
    auto planners = parsePlannerList(o.planners);
    if (!planners) return ctx.fail(planners.error());
    spec.planners = std::move(*planners);
  }
  spec.base = p->defaults;
  if (auto st = parseObjectiveOption(o.objective, spec.base.objective); !st) return ctx.fail(st.error());
  spec.base.timeLimit = o.time;
  spec.base.seed = static_cast<std::uint32_t>(o.seed);
  spec.trials = o.trials;
  auto transitions = project::comparisonTransitions(p->model, *p->world, splitList(o.goals));
  if (!transitions) return ctx.fail(transitions.error());
  spec.transitions = std::move(*transitions);
  const auto result = planning::runComparison(*p->world, p->model.tool.T_flange_tcp, spec);
  if (auto st = writeFileAtomically(o.csv, planning::trialsCsv(result)); !st) return ctx.fail(st.error());
  if (auto st = writeFileAtomically(sibling(o.csv, "_summary"), planning::summaryCsv(result)); !st) return ctx.fail(st.error());
  if (!o.plot.empty()) {
    if (auto st = writeFileAtomically(o.plot, planning::metricsSvg(result)); !st) return ctx.fail(st.error());
    if (auto st = writeFileAtomically(sibling(o.plot, "_cost"), planning::costCurvesSvg(result)); !st)
      return ctx.fail(st.error());
  }
  if (o.json) {
    auto j = nlohmann::ordered_json::array();
    for (const auto& s : result.summary)
      j.push_back({{"planner", planning::toString(s.planner)}, {"trials", s.trials}, {"successes", s.successes},
                   {"planning_time_s_median", s.planningTime.median}, {"ic_pos_median", s.icPos.median},
                   {"ic_orient_median", s.icOrient.median}, {"joint_path_length_median", s.jointLength.median},
                   {"tcp_path_length_median", s.tcpLength.median}, {"duration_s_median", s.duration.median}});
    ctx.out << j.dump(2) << '\n';
  } else {
    ctx.out << spec.transitions.size() << " transitions x " << spec.trials << " trials, " << o.time
            << " s each; median [p25, p75] over successful trials\n"
            << planning::summaryTable(result) << "trials: " << o.csv << '\n';
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("PROJECT", o->project, "The project file (.wcell)")->required();
  sub.add_option("--goals", o->goals, "Goal names a,b,...: transitions home->a, a->b, ... (default: all goals)");
  sub.add_option("--planners", o->planners, "Comma list (default: BiTRRT,PRMstar,LBTRRT,RRTConnect,RRTstar)");
  sub.add_option("--objective", o->objective, kObjectiveHelp);
  sub.add_option("--trials", o->trials, "Trials per planner and transition")->capture_default_str();
  sub.add_option("--time", o->time, "Time limit per trial [s]")->capture_default_str();
  sub.add_option("--seed", o->seed, "Seed of trial 0 (trial k uses seed + k)")->capture_default_str();
  sub.add_option("--csv", o->csv, "Trials CSV (a _summary.csv is written beside it)")->required();
  sub.add_option("--plot", o->plot, "SVG of the metrics (a _cost.svg with cost-vs-time curves beside it)");
  sub.add_flag("--json", o->json, "Print the summary as JSON");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"compare", "Compare the planners on a cell's transitions (CSV, SVG)", setup}};

}  // namespace compare_command
}  // namespace weldcell::cli
