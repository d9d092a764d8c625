#include "ProgramSummary.hpp"

namespace weldcell::cli {

using nlohmann::ordered_json;

ordered_json programSummaryJson(const project::WeldProgramPlan& plan) {
  const auto& prog = plan.program;
  ordered_json sections = ordered_json::array();
  for (const auto& w : plan.welds) {
    double weldTime = 0;
    for (const auto& s : prog.segments)
      if (s.kind == weld::SegmentKind::Weld && s.section >= 0 && prog.sections[static_cast<std::size_t>(s.section)].name == w.id &&
          s.pass == w.pass)
        weldTime += s.tEnd - s.tStart;
    ordered_json gaps = ordered_json::array();
    for (const auto& g : w.solution.gaps) gaps.push_back({{"from_mm", g.sFrom * 1e3}, {"to_mm", g.sTo * 1e3}, {"reason", g.reason}});
    ordered_json section = {{"section", w.id}, {"pass", w.pass + 1}, {"length_mm", w.path.length() * 1e3},
                            {"pieces", w.solution.pieces.size()}, {"weld_time_s", weldTime}, {"message", w.solution.message}};
    if (w.operatorCurve) section["operator_curve"] = true;  // only then: the output of a cell without curves stays as it was
    section["unwelded"] = std::move(gaps);
    sections.push_back(std::move(section));
  }
  ordered_json transitions = ordered_json::array();
  for (std::size_t i = 0; i < plan.transitions.size(); ++i) {
    const auto& t = plan.transitions[i];
    transitions.push_back({{"transition", plan.transitionNames[i]}, {"status", planning::toString(t.status)},
                           {"planning_time_s", t.planningTime}, {"ic_pos", t.icPos}, {"ic_orient", t.icOrient},
                           {"duration_s", t.duration}});
  }
  return {{"ok", plan.ok},
          {"message", plan.message},
          {"sections", sections},
          {"transitions", transitions},
          {"duration_s", prog.trajectory.duration()},
          {"weld_time_s", prog.weldTime()},
          {"weld_length_mm", prog.weldLength() * 1e3},
          {"speed_issues", prog.speedIssues},
          {"dense_check", prog.trajectory.empty() ? std::string("not run") : prog.check.summary()}};
}

void printProgramSummary(std::ostream& out, const project::WeldProgramPlan& plan, const std::string& indent) {
  const auto& prog = plan.program;
  for (const auto& w : plan.welds)
    out << indent << w.id << (w.pass > 0 ? " pass " + std::to_string(w.pass + 1) : std::string()) << ": "
        << w.path.length() * 1e3 << " mm, " << w.solution.message << '\n';
  for (std::size_t i = 0; i < plan.transitions.size(); ++i)
    out << indent << "transition " << plan.transitionNames[i] << ": " << planning::toString(plan.transitions[i].status) << ", "
        << plan.transitions[i].duration << " s\n";
  if (!prog.trajectory.empty())
    out << indent << "program " << prog.trajectory.duration() << " s (arc on " << prog.weldTime() << " s over "
        << prog.weldLength() * 1e3 << " mm), dense check: " << prog.check.summary() << '\n';
  for (const auto& s : prog.speedIssues) out << indent << s << '\n';
}

}  // namespace weldcell::cli
