// BiTRRT and RRTConnect planning time over 50 seeds per transition (home -> g1 -> g2 -> ...)
// on the demo cell, or the code-built cell when the demo project is absent (label says which).
// Targets (issue 5): median <= 20 ms (BiTRRT) and <= 2 ms (RRTConnect), 100% success within 1 s.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "BenchCells.hpp"
#include "planning/MotionPlanner.hpp"

namespace {

using namespace weldcell;

const bench::BenchCell& cell() {
  static const auto c = bench::loadBenchCell();
  return c;
}

void BM_Plan(benchmark::State& state, planning::PlannerType planner, bool simplify) {
  const auto& c = cell();
  std::vector<double> times;
  int failures = 0;
  for (auto _ : state) {
    times.clear();
    failures = 0;
    for (int seed = 1; seed <= 50; ++seed) {
      kinematics::JointVector from = c.home;
      for (const auto& g : c.goals) {
        planning::PlanRequest r;
        r.planner = planner;
        r.start = from;
        r.goals = g.configurations;
        r.timeLimit = 1.0;
        r.seed = static_cast<std::uint32_t>(seed);
        r.settings.simplify = simplify;
        const auto res = planning::plan(*c.world, c.T_flange_tcp, r);
        times.push_back(res.planningTime);
        if (!res.ok()) ++failures;
        from = res.ok() ? res.waypoints.back() : g.configurations.front();
      }
    }
  }
  std::sort(times.begin(), times.end());
  state.counters["plans"] = static_cast<double>(times.size());
  state.counters["median_ms"] = 1e3 * times[times.size() / 2];
  state.counters["p90_ms"] = 1e3 * times[times.size() * 9 / 10];
  state.counters["max_ms"] = 1e3 * times.back();
  state.counters["success_pct"] = 100.0 * (1.0 - static_cast<double>(failures) / static_cast<double>(times.size()));
  state.SetLabel(c.name);
}

BENCHMARK_CAPTURE(BM_Plan, BiTRRT, planning::PlannerType::BiTRRT, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, RRTConnect, planning::PlannerType::RRTConnect, true)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
