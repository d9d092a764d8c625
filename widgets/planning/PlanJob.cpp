#include "widgets/planning/PlanJob.hpp"

#include "export/SequenceDocument.hpp"
#include "planning/MotionPlanner.hpp"
#include "project/CellCollision.hpp"
#include "project/StopConfigurations.hpp"

namespace weldcell::widgets {

void finishPlannedPath(PlannedPath& path, const collision::CollisionWorld& world, const planning::CheckSettings& check,
                       const Progress& progress) {
  const auto& m = *path.model;
  double t = 0.0;
  for (const auto& leg : path.result.legs) {
    if (!leg.trajectory.empty()) path.legStart.push_back(t);
    t += leg.trajectory.duration();
  }
  if (!path.hasTrajectory() || progress.cancelled()) return;
  // failingSpans applies the dense check's tests: a trajectory that passed has none
  if (path.checkPerformed && !path.result.check.passed) {
    progress.report(0.97, "locating check failures");
    path.spans = planning::failingSpans(world, m.tool.T_flange_tcp, path.result.trajectory, check);
  }
  path.tcpWorld.reserve(path.result.trajectory.points.size());
  for (const auto& p : path.result.trajectory.points) path.tcpWorld.push_back(m.tcpInWorld(p.q).translation());
}

std::string PlannedPath::verdict() const {
  if (checkPerformed) return result.check.summary();
  return result.message.empty() ? std::string("not checked") : "not checked: " + result.message;
}

exporting::TrajectoryDocument PlannedPath::document() const {
  exporting::ToolInfo tool;
  tool.T_flange_tcp = model->tool.T_flange_tcp;
  auto doc = exporting::makeSequenceDocument(model->robot, tool, result, planner, objective);
  doc.check = {checkPerformed, checkPerformed && result.check.passed, verdict()};
  return doc;
}

namespace {

void wrapLeg(PlannedPath& path, planning::PlanResult leg, const std::string& from, const std::string& to) {
  auto& res = path.result;
  res.names = {from + " -> " + to};
  res.ok = leg.ok();
  res.message = leg.message;
  res.check = leg.check;
  path.checkPerformed = leg.ok() || leg.status == planning::PlanStatus::CheckFailed;
  res.trajectory = leg.trajectory;
  if (!res.trajectory.waypoints.empty()) {  // labelled as `weldcell-cli plan --out` does
    res.trajectory.waypoints.front().label = from;
    res.trajectory.waypoints.back().label = to;
    res.trajectory.waypoints.back().approach = to != "home";
  }
  res.legs.push_back(std::move(leg));
}

}  // namespace

PlannedPath pathThroughWaypoints(const std::shared_ptr<const project::CellModel>& model,
                                 const std::vector<kinematics::JointVector>& waypoints, const std::string& from,
                                 const std::string& to) {
  PlannedPath path;
  path.model = model;
  path.planner = "none";
  path.objective = "none";
  if (!model) {
    path.result.message = "no cell is open";
    return path;
  }
  auto world = project::makeCollisionWorld(*model);
  if (!world) {
    path.result.message = world.error().message;
    return path;
  }
  planning::PlanSettings settings;
  if (auto r = project::planRequestFromCell(*model); r) settings = r->settings;
  wrapLeg(path, planning::finishPath(*world, model->tool.T_flange_tcp, waypoints, settings), from, to);
  finishPlannedPath(path, *world, settings.check, Progress::none());
  return path;
}

PlannedPath runPlanJob(const PlanJobSpec& spec, const Progress& progress) {
  PlannedPath path;
  path.model = spec.model;
  path.sequence = spec.sequence;
  path.planner = planning::toString(spec.request.planner);
  path.objective = planning::toString(spec.request.objective);
  path.seed = spec.request.seed;
  if (!spec.model) {
    path.result.message = "no cell is open";
    return path;
  }
  const auto& m = *spec.model;
  progress.report(0.0, "building the collision world");
  auto world = project::makeCollisionWorld(m);
  if (!world) {
    path.result.message = world.error().message;
    return path;
  }
  if (spec.sequence) {
    auto seq = project::planCellSequence(m, *world, {}, spec.request, spec.returnHome, progress);
    if (!seq) {
      path.result.message = seq.error().message;
      return path;
    }
    path.result = std::move(*seq);
    path.checkPerformed = !path.result.legs.empty() && path.result.legs.back().ok();
  } else {
    auto from = project::stopConfigurations(m, *world, spec.from);
    if (!from) {
      path.result.message = from.error().message;
      return path;
    }
    auto to = project::stopConfigurations(m, *world, spec.to);
    if (!to) {
      path.result.message = to.error().message;
      return path;
    }
    planning::PlanRequest r = spec.request;
    r.start = from->configurations.front();
    r.goals = to->configurations;
    wrapLeg(path, planning::plan(*world, m.tool.T_flange_tcp, r, progress), spec.from, spec.to);
  }
  finishPlannedPath(path, *world, spec.request.settings.check, progress);
  return path;
}

}  // namespace weldcell::widgets
