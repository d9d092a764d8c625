// weldcell-cli bench planning|collision: the issue-5 figures on a cell — planning time over
// many seeds on the cell's transitions, and full-state validity checks per second.
#include <time.h>

#include <chrono>
#include <iomanip>
#include <random>

#include "CliOptions.hpp"
#include "PlanningCli.hpp"
#include "planning/TransitionBenchmark.hpp"

namespace weldcell::cli {
namespace bench_command {  // file-local (named: the CLI is a unity build)

using Clock = std::chrono::steady_clock;

struct Options {
  std::string project, planners = "BiTRRT,RRTConnect", goals;
  int seeds = 50;
  double time = 1.0;
  long long states = 200000;
  bool json = false;
  bool planningBench = false;  ///< `bench planning` was given (else `bench collision`)
};

nlohmann::ordered_json timesJson(const planning::TimeStats& t) {
  return {{"median_ms", 1e3 * t.median}, {"p90_ms", 1e3 * t.p90}, {"max_ms", 1e3 * t.max}, {"mean_ms", 1e3 * t.mean}};
}

int runPlanning(const Options& o, const Context& ctx) {
  if (o.seeds < 1) return ctx.fail(Error::invalid("--seeds must be at least 1"));
  if (!(o.time > 0)) return ctx.fail(Error::invalid("--time must be positive"));
  auto p = loadPlanningProject(o.project);
  if (!p) return ctx.fail(p.error());
  planning::TransitionBenchmarkSpec spec;
  auto planners = parsePlannerList(o.planners);
  if (!planners) return ctx.fail(planners.error());
  spec.planners = std::move(*planners);
  auto goals = project::planningGoals(p->model, *p->world, splitList(o.goals));
  if (!goals) return ctx.fail(goals.error());
  for (const auto& g : *goals)
    if (g.configurations.empty())
      return ctx.fail(o.project + ": goal '" + g.name + "' has no IK solution within the limits and free of collisions");
  if (goals->empty()) return ctx.fail(o.project + ": the cell has no goals");
  spec.home = p->model.home;
  spec.goals = std::move(*goals);
  spec.seeds = o.seeds;
  spec.base = p->defaults;
  spec.base.timeLimit = o.time;
  const auto results = planning::benchmarkTransitions(*p->world, p->model.tool.T_flange_tcp, spec);
  if (o.json) {
    auto j = nlohmann::ordered_json::array();
    for (const auto& b : results)
      j.push_back({{"planner", planning::toString(b.planner)}, {"plans", b.plans}, {"solved", b.solved},
                   {"success_pct", 100.0 * b.solved / std::max(1, b.plans)}, {"solve", timesJson(b.solve)}, {"solve_cpu", timesJson(b.solveCpu)},
                   {"total", timesJson(b.total)}, {"first_failure", b.firstFailure}});
    ctx.out << nlohmann::ordered_json{{"project", o.project}, {"transitions", spec.goals.size()}, {"seeds", o.seeds},
                                      {"time_limit_s", o.time}, {"objective", planning::toString(spec.base.objective)},
                                      {"planners", j}}
                   .dump(2)
            << '\n';
  } else {
    ctx.out << o.project << ": " << spec.goals.size() << " transitions (home -> " << spec.goals.front().name
            << " -> ...) x " << o.seeds << " seeds, time limit " << o.time << " s, objective "
            << planning::toString(spec.base.objective) << "\n"
            << "solve = the planner's solve() (wall clock; cpu: its thread's CPU time); total = setup + solve + "
               "simplify + timing + dense check (wall clock) [ms]\n"
            << std::left << std::setw(12) << "planner" << std::right << std::setw(8) << "plans" << std::setw(9)
            << "success" << std::setw(13) << "solve med" << std::setw(10) << "p90" << std::setw(10) << "max"
            << std::setw(11) << "cpu med" << std::setw(10) << "p90" << std::setw(13) << "total med" << std::setw(10)
            << "p90" << std::setw(10) << "max" << '\n';
    ctx.out << std::fixed;
    for (const auto& b : results) {
      ctx.out << std::left << std::setw(12) << planning::toString(b.planner) << std::right << std::setw(8) << b.plans
              << std::setw(8) << std::setprecision(1) << 100.0 * b.solved / std::max(1, b.plans) << "%"
              << std::setprecision(2) << std::setw(13) << 1e3 * b.solve.median << std::setw(10) << 1e3 * b.solve.p90
              << std::setw(10) << 1e3 * b.solve.max << std::setw(11) << 1e3 * b.solveCpu.median << std::setw(10)
              << 1e3 * b.solveCpu.p90 << std::setw(13) << 1e3 * b.total.median << std::setw(10)
              << 1e3 * b.total.p90 << std::setw(10) << 1e3 * b.total.max << '\n';
      if (!b.firstFailure.empty()) ctx.out << "  first failure: " << b.firstFailure << '\n';
    }
  }
  for (const auto& b : results)
    if (b.solved != b.plans) return kExitUserError;
  return kExitOk;
}

/// Seconds per isValid over `qs`, cycling until at least `n` checks and 0.2 s.
struct Throughput {
  double perSecond = 0;     ///< wall clock
  double perCpuSecond = 0;  ///< per second of this thread's CPU time (per core, whatever the load)
  double validFraction = 0;
  double narrowPhasePerCheck = 0;
  double culledPerCheck = 0;  ///< pairs rejected by the bounding volumes before FCL
};

Throughput measure(const collision::CollisionWorld& base, const std::vector<kinematics::JointVector>& qs, long long n) {
  auto world = base;  // one thread, one copy (queries move cached objects)
  world.resetStats();
  std::size_t valid = 0;
  long long done = 0;
  const auto t0 = Clock::now();
  timespec c0{}, c1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  double elapsed = 0;
  while (done < n || elapsed < 0.2) {
    valid += world.isValid(qs[static_cast<std::size_t>(done) % qs.size()]) ? 1 : 0;
    ++done;
    if (done % 1024 == 0) elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  const double cpu = static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
  const auto s = world.stats();
  return {static_cast<double>(done) / elapsed, static_cast<double>(done) / cpu, static_cast<double>(valid) / static_cast<double>(done),
          static_cast<double>(s.narrowPhase) / static_cast<double>(std::max<std::uint64_t>(1, s.stateChecks)),
          static_cast<double>(s.pairsCulled) / static_cast<double>(std::max<std::uint64_t>(1, s.stateChecks))};
}

int runCollision(const Options& o, const Context& ctx) {
  if (o.states < 1) return ctx.fail(Error::invalid("--states must be at least 1"));
  auto p = loadPlanningProject(o.project);
  if (!p) return ctx.fail(p.error());
  const auto& robot = p->world->robot();
  std::mt19937 rng(1);
  std::vector<kinematics::JointVector> uniform, nearGoals;
  for (int k = 0; k < 20000; ++k) {
    kinematics::JointVector q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.limits(i).lower, robot.limits(i).upper)(rng);
    uniform.push_back(q);
  }
  auto goals = project::planningGoals(p->model, *p->world);
  if (!goals) return ctx.fail(goals.error());
  std::vector<kinematics::JointVector> centres{p->model.home};
  for (const auto& g : *goals)
    for (const auto& q : g.configurations) centres.push_back(q);
  for (int k = 0; k < 20000; ++k) {  // where the planner works: near home and the weld goals
    kinematics::JointVector q = centres[static_cast<std::size_t>(k) % centres.size()];
    for (int i = 0; i < q.size(); ++i) q[i] += std::normal_distribution<double>(0.0, 0.15)(rng);
    nearGoals.push_back(q);
  }
  const auto u = measure(*p->world, uniform, o.states);
  const auto g = measure(*p->world, nearGoals, o.states);
  if (o.json) {
    auto one = [](const Throughput& t) {
      return nlohmann::ordered_json{{"checks_per_s", t.perSecond}, {"checks_per_cpu_s", t.perCpuSecond},
                                    {"valid_fraction", t.validFraction},
                                    {"narrow_phase_per_check", t.narrowPhasePerCheck},
                                    {"pairs_culled_per_check", t.culledPerCheck}};
    };
    ctx.out << nlohmann::ordered_json{{"project", o.project}, {"threads", 1}, {"uniform", one(u)}, {"near_goals", one(g)}}.dump(2)
            << '\n';
  } else {
    ctx.out << o.project << ": full-state validity checks (limits, robot-environment and self), one thread\n"
            << std::fixed << std::setprecision(0) << "uniform in the limits: " << u.perSecond << " checks/s wall, "
            << u.perCpuSecond << " per CPU second ("
            << std::setprecision(2) << u.validFraction * 100 << "% valid, " << u.narrowPhasePerCheck
            << " narrow-phase calls and " << u.culledPerCheck << " pairs culled per check)\n"
            << std::setprecision(0) << "near home and the goals: " << g.perSecond << " checks/s wall, " << g.perCpuSecond
            << " per CPU second (" << std::setprecision(2)
            << g.validFraction * 100 << "% valid, " << g.narrowPhasePerCheck << " narrow-phase calls and " << g.culledPerCheck
            << " pairs culled per check)\n";
  }
  return kExitOk;
}

int run(const Options& o, const Context& ctx) {
  return o.planningBench ? runPlanning(o, ctx) : runCollision(o, ctx);
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.require_subcommand(1);
  auto* planning = sub.add_subcommand("planning", "Planning time over seeds on the cell's transitions home -> g1 -> ...");
  planning->add_option("PROJECT", o->project, "The project file (.wcell)")->required();
  planning->add_option("--planners", o->planners, "Comma list")->capture_default_str();
  planning->add_option("--goals", o->goals, "Goal names a,b,... in order (default: all goals)");
  planning->add_option("--seeds", o->seeds, "Seeds per transition")->capture_default_str();
  planning->add_option("--time", o->time, "Time limit per plan [s]")->capture_default_str();
  planning->add_flag("--json", o->json, "Print the figures as JSON");
  auto* collision = sub.add_subcommand("collision", "Full-state validity checks per second on the cell");
  collision->add_option("PROJECT", o->project, "The project file (.wcell)")->required();
  collision->add_option("--states", o->states, "At least this many checks per state set")->capture_default_str();
  collision->add_flag("--json", o->json, "Print the figures as JSON");
  return [o, planning](const Context& ctx) {
    o->planningBench = planning->parsed();
    return run(*o, ctx);
  };
}

const Registrar registrar{{"bench", "Benchmarks on a cell: planning time over seeds, validity checks per second", setup}};

}  // namespace bench_command
}  // namespace weldcell::cli
