#include "planning/TransitionBenchmark.hpp"

#include <algorithm>
#include <numeric>

#include "planning/MotionPlanner.hpp"

namespace weldcell::planning {

TimeStats timeStats(std::vector<double> s) {
  TimeStats t;
  if (s.empty()) return t;
  std::sort(s.begin(), s.end());
  const auto at = [&s](double f) { return s[std::min(s.size() - 1, static_cast<std::size_t>(f * static_cast<double>(s.size())))]; };
  t.median = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  t.p90 = at(0.9);
  t.max = s.back();
  t.mean = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
  return t;
}

std::vector<PlannerBenchmark> benchmarkTransitions(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                                                   const TransitionBenchmarkSpec& spec, const Progress& progress) {
  std::vector<PlannerBenchmark> out;
  const double total = static_cast<double>(spec.planners.size()) * spec.seeds * static_cast<double>(spec.goals.size());
  double done = 0;
  for (const auto planner : spec.planners) {
    PlannerBenchmark b;
    b.planner = planner;
    std::vector<double> solve, cpu, all;
    for (int seed = 1; seed <= spec.seeds && !progress.cancelled(); ++seed) {
      JointVector from = spec.home;
      std::string fromName = "home";
      for (std::size_t i = 0; i < spec.goals.size() && !progress.cancelled(); ++i) {
        const auto& g = spec.goals[i];
        PlanRequest r = spec.base;
        r.planner = planner;
        r.start = from;
        r.goals = g.configurations;
        r.seed = static_cast<std::uint32_t>(1000 * seed) + static_cast<std::uint32_t>(i);
        const auto res = plan(world, T_flange_tcp, r);
        ++b.plans;
        solve.push_back(res.planningTime);
        cpu.push_back(res.planningCpuTime);
        all.push_back(res.totalTime);
        if (res.ok()) {
          ++b.solved;
          from = res.waypoints.back();
        } else {
          if (b.firstFailure.empty())
            b.firstFailure = "seed " + std::to_string(seed) + ", " + fromName + " -> " + g.name + ": " + res.message;
          if (!g.configurations.empty()) from = g.configurations.front();
        }
        fromName = g.name;
        progress.report(++done / total, toString(planner));
      }
    }
    b.solve = timeStats(std::move(solve));
    b.solveCpu = timeStats(std::move(cpu));
    b.total = timeStats(std::move(all));
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace weldcell::planning
