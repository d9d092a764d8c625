#include "planning/ComparisonReport.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "planning/SvgPlot.hpp"

namespace weldcell::planning {

namespace {

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

using Getter = const MetricSummary PlannerSummary::*;
struct Metric {
  const char* name;
  const char* unit;
  Getter field;
};
const Metric kMetrics[] = {{"planning_time_s", "s", &PlannerSummary::planningTime},
                           {"joint_path_length", "rad", &PlannerSummary::jointLength},
                           {"tcp_path_length", "m", &PlannerSummary::tcpLength},
                           {"ic_pos", "m rad", &PlannerSummary::icPos},
                           {"ic_orient", "rad", &PlannerSummary::icOrient},
                           {"duration_s", "s", &PlannerSummary::duration}};

}  // namespace

std::string trialsCsv(const ComparisonResult& r) {
  std::ostringstream s;
  s << "planner,transition,trial,seed,status,success,planning_time_s,joint_path_length_rad,tcp_path_length_m,ic_pos,"
       "ic_orient,duration_s\n";
  for (const auto& t : r.trials)
    s << toString(t.planner) << "," << t.transition << "," << t.trial << "," << t.seed << "," << toString(t.status) << ","
      << (t.success() ? 1 : 0) << "," << g(t.planningTime) << "," << g(t.jointLength) << ","
      << g(t.tcpLength) << "," << g(t.icPos) << "," << g(t.icOrient) << "," << g(t.duration) << "\n";
  return s.str();
}

std::string summaryCsv(const ComparisonResult& r) {
  std::ostringstream s;
  s << "planner,trials,successes,success_rate";
  for (const auto& m : kMetrics) s << "," << m.name << "_median," << m.name << "_p25," << m.name << "_p75";
  s << "\n";
  for (const auto& p : r.summary) {
    s << toString(p.planner) << "," << p.trials << "," << p.successes << ","
      << g(p.trials ? static_cast<double>(p.successes) / p.trials : 0.0);
    for (const auto& m : kMetrics) {
      const auto& v = p.*(m.field);
      s << "," << g(v.median) << "," << g(v.p25) << "," << g(v.p75);
    }
    s << "\n";
  }
  return s.str();
}

std::string summaryTable(const ComparisonResult& r) {
  std::ostringstream s;
  char b[256];
  std::snprintf(b, sizeof b, "%-11s %8s", "planner", "success");
  s << b;
  for (const auto& m : kMetrics) {
    std::snprintf(b, sizeof b, "  %-26s", (std::string(m.name) + " [" + m.unit + "]").c_str());
    s << b;
  }
  s << "\n";
  for (const auto& p : r.summary) {
    std::snprintf(b, sizeof b, "%-11s %4d/%-3d", toString(p.planner), p.successes, p.trials);
    s << b;
    for (const auto& m : kMetrics) {
      const auto& v = p.*(m.field);
      std::snprintf(b, sizeof b, "  %-26s", v.n ? (g(v.median) + " [" + g(v.p25) + ", " + g(v.p75) + "]").c_str() : "-");
      s << b;
    }
    s << "\n";
  }
  return s.str();
}

std::string metricsSvg(const ComparisonResult& r) {
  std::vector<BoxPanel> panels;
  for (const auto& m : kMetrics) {
    BoxPanel bp;
    bp.title = m.name;
    bp.yLabel = m.unit;
    for (const auto& p : r.summary) {
      const auto& v = p.*(m.field);
      bp.groups.push_back(toString(p.planner));
      bp.boxes.push_back({v.min, v.p25, v.median, v.p75, v.max});
      bp.present.push_back(v.n > 0);
    }
    panels.push_back(std::move(bp));
  }
  return renderBoxPanels("Planner comparison (successful trials)", panels, 3);
}

std::string costCurvesSvg(const ComparisonResult& r) {
  // the transitions in the order they were run (the paper's Fig. 7: Goal 1, Goal 2, ...)
  std::vector<std::string> transitions;
  for (const auto& t : r.trials)
    if (std::find(transitions.begin(), transitions.end(), t.transition) == transitions.end())
      transitions.push_back(t.transition);
  std::vector<LinePanel> panels;
  for (const auto& name : transitions) {
    LinePanel pos{"c_pos, " + name, "t [s]", "c_pos [m]", {}};
    LinePanel ori{"c_orient, " + name, "t [s]", "c_orient [-]", {}};
    for (const auto& p : r.summary) {
      for (const auto& t : r.trials) {
        if (t.planner != p.planner || t.transition != name || !t.success()) continue;
        Series sp{toString(p.planner), {}, {}}, so{toString(p.planner), {}, {}};
        for (const auto& c : t.costCurve) {
          sp.x.push_back(c.t);
          sp.y.push_back(c.cPos);
          so.x.push_back(c.t);
          so.y.push_back(c.cOrient);
        }
        pos.series.push_back(std::move(sp));
        ori.series.push_back(std::move(so));
        break;
      }
    }
    panels.push_back(std::move(pos));
    panels.push_back(std::move(ori));
  }
  const std::string title = transitions.size() == 1 ? "Cost vs time, " + transitions.front() : "Cost vs time along the path";
  return renderLinePanels(title, panels, 2);
}

}  // namespace weldcell::planning
