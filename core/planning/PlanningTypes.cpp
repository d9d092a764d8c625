#include "planning/PlanningTypes.hpp"

#include <algorithm>
#include <cctype>

namespace weldcell::planning {

const char* toString(PlannerType p) {
  switch (p) {
    case PlannerType::BiTRRT: return "BiTRRT";
    case PlannerType::PRMstar: return "PRMstar";
    case PlannerType::LBTRRT: return "LBTRRT";
    case PlannerType::RRTConnect: return "RRTConnect";
    case PlannerType::RRTstar: return "RRTstar";
  }
  return "?";
}

const char* toString(ObjectiveType o) {
  switch (o) {
    case ObjectiveType::CPos: return "c_pos";
    case ObjectiveType::COrient: return "c_orient";
    case ObjectiveType::Length: return "length";
    case ObjectiveType::Weighted: return "weighted";
  }
  return "?";
}

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Success: return "success";
    case PlanStatus::InvalidInput: return "invalid_input";
    case PlanStatus::StartOutOfLimits: return "start_out_of_limits";
    case PlanStatus::StartInCollision: return "start_in_collision";
    case PlanStatus::GoalOutOfLimits: return "goal_out_of_limits";
    case PlanStatus::GoalInCollision: return "goal_in_collision";
    case PlanStatus::NoSolution: return "no_solution";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::CheckFailed: return "check_failed";
  }
  return "?";
}

const std::vector<PlannerType>& allPlanners() {
  static const std::vector<PlannerType> all{PlannerType::BiTRRT, PlannerType::PRMstar, PlannerType::LBTRRT,
                                            PlannerType::RRTConnect, PlannerType::RRTstar};
  return all;
}

GoalMode plannerGoalMode(PlannerType p) {
  return p == PlannerType::RRTstar || p == PlannerType::LBTRRT ? GoalMode::All : GoalMode::Nearest;
}

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

Result<PlannerType> parsePlanner(const std::string& name) {
  for (auto p : allPlanners())
    if (lower(toString(p)) == lower(name)) return p;
  return Error::invalid("unknown planner '" + name + "' (BiTRRT, PRMstar, LBTRRT, RRTConnect, RRTstar)");
}

Result<ObjectiveType> parseObjective(const std::string& name) {
  for (auto o : {ObjectiveType::CPos, ObjectiveType::COrient, ObjectiveType::Length, ObjectiveType::Weighted})
    if (lower(toString(o)) == lower(name)) return o;
  return Error::invalid("unknown objective '" + name + "' (c_pos, c_orient, length, weighted)");
}

}  // namespace weldcell::planning
