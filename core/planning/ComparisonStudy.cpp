#include "planning/ComparisonStudy.hpp"

#include <algorithm>
#include <cmath>

#include "planning/MotionPlanner.hpp"

namespace weldcell::planning {

namespace {
double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double x = p * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(x));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (x - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}
}  // namespace

MetricSummary summarizeMetric(std::vector<double> v) {
  MetricSummary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = quantile(v, 0.5);
  s.p25 = quantile(v, 0.25);
  s.p75 = quantile(v, 0.75);
  s.min = v.front();
  s.max = v.back();
  return s;
}

std::vector<PlannerSummary> summarize(const std::vector<TrialRecord>& trials, const std::vector<PlannerType>& planners) {
  std::vector<PlannerSummary> out;
  for (auto p : planners) {
    PlannerSummary s;
    s.planner = p;
    std::vector<double> time, jl, tl, icp, ico, dur;
    for (const auto& t : trials) {
      if (t.planner != p) continue;
      ++s.trials;
      if (!t.success()) continue;
      ++s.successes;
      time.push_back(t.planningTime);
      jl.push_back(t.jointLength);
      tl.push_back(t.tcpLength);
      icp.push_back(t.icPos);
      ico.push_back(t.icOrient);
      dur.push_back(t.duration);
    }
    s.planningTime = summarizeMetric(time);
    s.jointLength = summarizeMetric(jl);
    s.tcpLength = summarizeMetric(tl);
    s.icPos = summarizeMetric(icp);
    s.icOrient = summarizeMetric(ico);
    s.duration = summarizeMetric(dur);
    out.push_back(s);
  }
  return out;
}

ComparisonResult runComparison(const collision::CollisionWorld& world, const geometry::Pose& T_flange_tcp,
                               const ComparisonSpec& spec, const Progress& progress) {
  ComparisonResult result;
  const double total = static_cast<double>(spec.planners.size() * spec.transitions.size()) * std::max(spec.trials, 0);
  double done = 0;
  for (auto p : spec.planners) {
    for (const auto& tr : spec.transitions) {
      for (int k = 0; k < spec.trials; ++k) {
        if (progress.cancelled()) {
          result.summary = summarize(result.trials, spec.planners);
          return result;
        }
        PlanRequest r = spec.base;
        r.planner = p;
        r.start = tr.start;
        r.goals = tr.goals;
        r.seed = spec.base.seed + static_cast<std::uint32_t>(k);
        Progress inner;
        inner.cancel = progress.cancel;
        const auto res = plan(world, T_flange_tcp, r, inner);
        TrialRecord t;
        t.planner = p;
        t.transition = tr.name;
        t.trial = k;
        t.seed = r.seed;
        t.status = res.status;
        t.planningTime = res.planningTime;
        if (res.ok()) {
          t.jointLength = res.jointLength;
          t.tcpLength = res.tcpLength;
          t.icPos = res.icPos;
          t.icOrient = res.icOrient;
          t.duration = res.duration;
          t.costCurve = res.costCurve;
        }
        result.trials.push_back(std::move(t));
        done += 1;
        progress.report(done / total, std::string(toString(p)) + " " + tr.name);
      }
    }
  }
  result.summary = summarize(result.trials, spec.planners);
  return result;
}

}  // namespace weldcell::planning
