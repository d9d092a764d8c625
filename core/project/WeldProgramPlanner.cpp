#include "project/WeldProgramPlanner.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "common/Units.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/Tool.hpp"
#include "planning/MotionPlanner.hpp"
#include "project/CellCollision.hpp"
#include "project/detail/TorchAxisLine.hpp"
#include "weld/CartesianTiming.hpp"
#include "weld/CurveFollowing.hpp"

namespace weldcell::project {
namespace {

geometry::Pose basePart(const CellModel& model) {
  return model.cell.robot.T_world_base.inverse() * model.cell.workpiece.T_world_part;
}

Status checkWeldable(const CellModel& model) {
  if (!model.cell.workpiece.hasSeams() || model.sections.empty())
    return Error::invalid(model.cell.sourcePath.string() + ": workpiece '" + model.cell.workpiece.name +
                          "' has no weld sections (a mesh workpiece needs the tubes found in it, or give "
                          "tubular_joint parameters)");
  return Status::success();
}

/// One timed linear move as a program segment.
Result<weld::ProgramSegment> linearSegment(const CellModel& model, const planning::PlanRequest& request,
                                           weld::SegmentKind kind, const std::string& name, int section, int pass,
                                           std::vector<weld::ProgramTarget> targets, double speed, double dt,
                                           double acceleration, planning::Trajectory& timed,
                                           std::vector<std::string>* speedIssues) {
  std::vector<kinematics::JointVector> q;
  std::vector<double> s;
  double along = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (i > 0) along += (targets[i].T_part_tcp.translation() - targets[i - 1].T_part_tcp.translation()).norm();
    q.push_back(targets[i].q);
    s.push_back(along);
  }
  weld::CartesianTimingSettings ts;
  ts.speed = speed;
  ts.acceleration = acceleration;
  ts.sampleDt = dt;
  auto t = weld::timeCartesianPath(q, s, model.robot.velocityLimits() * request.settings.velocityScale,
                                   model.robot.accelerationLimits() * request.settings.accelerationScale, ts,
                                   model.robot.activeJointNames());
  if (!t) return t.error().withContext(name);
  if (speedIssues)
    for (const auto& issue : t->limitIssues) speedIssues->push_back(name + ": weld speed " + units::fixedText(units::mToMm(speed), 1) + " mm/s not held: " + issue);
  timed = std::move(t->trajectory);
  weld::ProgramSegment seg;
  seg.kind = kind;
  seg.name = name;
  seg.section = section;
  seg.pass = pass;
  seg.targets = std::move(targets);
  seg.speed = speed;
  return seg;
}

/// The weld targets of a piece: the path points at their chosen rotation.
std::vector<weld::ProgramTarget> weldTargets(const SectionWeld& w, const weld::WeldPiece& piece) {
  std::vector<weld::ProgramTarget> out;
  for (int i = piece.first; i <= piece.last; ++i) {
    const auto k = static_cast<std::size_t>(i - piece.first);
    const auto& p = w.path.points[static_cast<std::size_t>(i)];
    weld::ProgramTarget t;
    t.T_part_tcp = p.T_part_tcp;
    t.T_part_tcp.linear() =
        p.T_part_tcp.linear() * Eigen::AngleAxisd(weld::pieceRotation(w.map, piece, k), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.q = piece.q[k];
    t.arcLength = p.station.arcLength;
    out.push_back(std::move(t));
  }
  return out;
}

/// A piece's two ends, where the torch comes in and goes out along its axis.
struct LineEnd {
  int point;                       ///< the path point
  const weld::ProgramTarget* at;   ///< its weld target
  double distance;                 ///< [m] of the approach or retract line
  const char* what;                ///< "approach", "retract"
};

std::array<LineEnd, 2> lineEnds(const weld::WeldPiece& piece, const std::vector<weld::ProgramTarget>& targets,
                                const weld::WeldProcedure& proc) {
  return {{{piece.first, &targets.front(), proc.approachDistance, "approach"},
           {piece.last, &targets.back(), proc.retractDistance, "retract"}}};
}

/// How often a section is optimised again because a piece's approach or retract line is blocked.
constexpr int kLineRetries = 8;

/// Removes from the map every solution at path point `point` whose line `distance` back along the
/// torch axis is blocked: none of them can start (approach) or end (retract) a weld.
void sweepBlockedLines(const CellModel& model, const collision::CollisionWorld& world, const geometry::Pose& T_base_part,
                       SectionWeld& w, int point, double distance, double step, const char* what) {
  const auto& pathPoint = w.path.points[static_cast<std::size_t>(point)];
  for (int j = 0; j < w.map.rotationCount(); ++j) {
    weld::MapCell& cell = w.map.at(point, j);
    weld::ProgramTarget at;
    at.T_part_tcp = pathPoint.T_part_tcp;
    at.T_part_tcp.linear() = pathPoint.T_part_tcp.linear() *
                             Eigen::AngleAxisd(w.map.rotations[static_cast<std::size_t>(j)], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    auto& sols = cell.solutions;
    sols.erase(std::remove_if(sols.begin(), sols.end(),
                              [&](const weld::MapSolution& s) {
                                at.q = s.q;
                                return !detail::torchAxisLine(model, world, T_base_part, at, distance, step, what);
                              }),
               sols.end());
    if (sols.empty() && cell.state == weld::CellState::Reachable) {
      cell.state = weld::CellState::Colliding;
      cell.contact = std::string(what) + " line blocked";
    }
  }
}

/// The section refused as a whole: no piece, one gap over the path with `reason`.
void refuseWhole(SectionWeld& w, const std::string& reason) {
  weld::UnweldedSpan g;
  g.first = 0;
  g.last = static_cast<int>(w.path.points.size()) - 1;
  g.sFrom = w.path.points.front().station.arcLength;
  g.sTo = w.path.length();
  g.reason = reason;
  w.solution = weld::WeldSolution{};
  w.solution.gaps.push_back(std::move(g));
  w.solution.message = "not welded: " + reason;
}

/// Follows the operator's curve; where it cannot be followed, or its piece cannot be entered or
/// left along the torch axis, the section is refused whole (never optimised instead).
void followOperatorCurve(const CellModel& model, const collision::CollisionWorld& world, const weld::ReachContext& ctx,
                         const weld::RotationCurve& curve, const WeldProgramOptions& options,
                         const std::optional<kinematics::JointVector>& start, SectionWeld& w);

std::string describeGaps(const SectionWeld& w) {
  std::ostringstream o;
  o << w.id << (w.pass > 0 ? " pass " + std::to_string(w.pass + 1) : std::string()) << ": ";
  for (std::size_t k = 0; k < w.solution.gaps.size(); ++k) {
    const auto& g = w.solution.gaps[k];
    o << (k ? "; " : "") << "not welded from " << units::fixedText(units::mToMm(g.sFrom), 1) << " to " << units::fixedText(units::mToMm(g.sTo), 1) << " mm of "
      << units::fixedText(units::mToMm(w.path.length()), 1) << " mm: " << g.reason;
  }
  return o.str();
}

}  // namespace

Result<int> findSection(const CellModel& model, const std::string& id) {
  std::string ids;
  for (std::size_t i = 0; i < model.sections.size(); ++i) {
    if (sectionId(model.sections[i]) == id) return static_cast<int>(i);
    ids += (i ? ", " : "") + sectionId(model.sections[i]);
  }
  return Error::notFound("no weld section '" + id + "'" + (ids.empty() ? std::string(" (the workpiece has none)") : " (sections: " + ids + ")"));
}

Result<SectionWeld> planSectionWeld(const CellModel& model, const collision::CollisionWorld& world, int sectionIndex,
                                    int pass, const WeldProgramOptions& options,
                                    const std::optional<kinematics::JointVector>& near, const Progress& progress) {
  if (auto st = checkWeldable(model); !st) return st.error();
  if (sectionIndex < 0 || sectionIndex >= static_cast<int>(model.sections.size()))
    return Error::invalid("weld section " + std::to_string(sectionIndex) + " does not exist (the workpiece has " +
                          std::to_string(model.sections.size()) + ")");
  const auto& section = model.sections[static_cast<std::size_t>(sectionIndex)];
  SectionWeld w;
  w.id = sectionId(section);
  w.section = sectionIndex;
  w.pass = pass;
  const Workpiece& part = model.cell.workpiece;
  Result<weld::WeldPath> path = Error::invalid("no joint");
  if (part.joint) {
    path = weld::makeWeldPath(*part.joint, section, w.id, part.procedureFor(w.id), pass);
  } else {
    auto joint = workpieceJoint(part);
    if (!joint) return joint.error();
    path = weld::makeWeldPath(*joint, section, w.id, part.procedureFor(w.id), pass);
  }
  if (!path) return path.error();
  w.path = std::move(*path);
  weld::ReachContext ctx;
  ctx.robot = &model.robot;
  ctx.T_base_part = basePart(model);
  ctx.T_flange_tcp = model.tool.T_flange_tcp;
  ctx.collisionFree = [&world](const kinematics::JointVector& q) { return !world.firstCollision(q).has_value(); };
  ctx.contactAt = [&world](const kinematics::JointVector& q) {
    const auto hit = world.firstCollision(q);
    return hit ? hit->first + " - " + hit->second : std::string();
  };
  ctx.deferCollisions = !options.fullMaps;
  w.map = weld::computeRotationMap(w.path, ctx, options.rotations, progress);
  if (progress.cancelled()) return Error::cancelled();
  if (w.map.rotationCount() == 0) return Error::invalid(w.id + ": rotations: no rotation about the torch axis is sampled");
  const auto start = near ? near : std::optional(model.home);
  const auto& curves = model.cell.workpiece.rotationCurves;
  if (const auto curve = curves.find(w.id); curve != curves.end() && !curve->second.empty()) {
    followOperatorCurve(model, world, ctx, curve->second, options, start, w);
    return w;
  }
  w.solution = weld::optimiseRotationLazy(model.robot, w.path, w.map, ctx, options.optimiser, start);
  // A piece must also be entered and left along the torch axis: where its first node's approach
  // or its last node's retract line is blocked, every solution of that path point whose line is
  // blocked leaves the map (it cannot start or end a weld) and the path is optimised again.
  const auto& proc = model.cell.workpiece.procedureFor(w.id);
  std::vector<bool> pointSwept(w.path.points.size(), false);
  for (int attempt = 0; attempt < kLineRetries; ++attempt) {
    bool removed = false;
    for (const auto& piece : w.solution.pieces) {
      const auto targets = weldTargets(w, piece);
      for (const auto& e : lineEnds(piece, targets, proc)) {
        if (pointSwept[static_cast<std::size_t>(e.point)] ||
            detail::torchAxisLine(model, world, ctx.T_base_part, *e.at, e.distance, options.lineStep, e.what))
          continue;
        sweepBlockedLines(model, world, ctx.T_base_part, w, e.point, e.distance, options.lineStep, e.what);
        pointSwept[static_cast<std::size_t>(e.point)] = true;
        removed = true;
      }
    }
    if (!removed) break;
    w.solution = weld::optimiseRotationLazy(model.robot, w.path, w.map, ctx, options.optimiser, start);
  }
  return w;
}

namespace {

void followOperatorCurve(const CellModel& model, const collision::CollisionWorld& world, const weld::ReachContext& ctx,
                         const weld::RotationCurve& curve, const WeldProgramOptions& options,
                         const std::optional<kinematics::JointVector>& start, SectionWeld& w) {
  w.operatorCurve = true;
  auto followed = weld::followRotationCurve(model.robot, w.path, w.map, curve, &ctx, options.optimiser, start);
  if (!followed) {
    refuseWhole(w, followed.error().message);
    return;
  }
  w.solution = std::move(*followed);
  const auto& proc = model.cell.workpiece.procedureFor(w.id);
  const auto& piece = w.solution.pieces.front();
  const auto targets = weldTargets(w, piece);
  for (const auto& e : lineEnds(piece, targets, proc)) {
    auto line = detail::torchAxisLine(model, world, ctx.T_base_part, *e.at, e.distance, options.lineStep, e.what);
    if (line) continue;
    const auto& st = w.path.points[static_cast<std::size_t>(e.point)].station;
    const double rotation = w.map.rotations[static_cast<std::size_t>(piece.rotationIndex[static_cast<std::size_t>(e.point - piece.first)])];
    refuseWhole(w, "rotation curve: at s = " + units::fixedText(units::mToMm(st.arcLength), 1) + " mm the rotation " +
                       units::fixedText(units::radToDeg(rotation), 1) + " deg: " + line.error().message);
    return;
  }
}

}  // namespace

std::vector<std::string> orderedSections(const CellModel& model) {
  std::vector<std::string> ids;
  for (const auto& s : model.sections) ids.push_back(sectionId(s));
  std::vector<std::string> out;
  const auto taken = [&](const std::string& id) { return std::find(out.begin(), out.end(), id) != out.end(); };
  for (const auto& id : model.cell.workpiece.programOrder)
    if (std::find(ids.begin(), ids.end(), id) != ids.end() && !taken(id)) out.push_back(id);
  for (const auto& id : ids)
    if (!taken(id)) out.push_back(id);
  return out;
}

std::vector<std::string> programSections(const CellModel& model) {
  std::vector<std::string> out = orderedSections(model);
  const auto& skipped = model.cell.workpiece.skippedSections;
  out.erase(std::remove_if(out.begin(), out.end(), [&](const std::string& id) { return skipped.count(id) > 0; }), out.end());
  return out;
}

Result<WeldProgramPlan> planWeldProgram(const CellModel& model, const collision::CollisionWorld& world,
                                        const WeldProgramOptions& options, const Progress& progress) {
  if (auto st = checkWeldable(model); !st) return st.error();
  planning::PlanRequest request;
  if (options.transitions) {
    request = *options.transitions;
  } else {
    auto r = planRequestFromCell(model);
    if (!r) return r.error();
    request = *r;
  }
  std::vector<int> order;
  const std::vector<std::string> ids = options.sections.empty() ? programSections(model) : options.sections;
  if (ids.empty())
    return Error::invalid((model.cell.sourcePath.empty() ? std::string("cell") : model.cell.sourcePath.string()) +
                          ": the weld program has no section to weld: all " +
                          std::to_string(model.sections.size()) + " are skipped (workpiece.skipped_sections)");
  for (const auto& id : ids) {
    auto i = findSection(model, id);
    if (!i) return i.error();
    order.push_back(*i);
  }
  const auto& wp = model.cell.workpiece;
  for (int i : order) {
    const std::string id = sectionId(model.sections[static_cast<std::size_t>(i)]);
    if (auto st = weld::validate(wp.procedureFor(id), id); !st) return st.error();
  }

  WeldProgramPlan plan;
  weld::WeldProgram& prog = plan.program;
  prog.name = model.cell.name;
  prog.T_base_part = basePart(model);
  prog.T_flange_tcp = model.tool.T_flange_tcp;

  // 1. Every section's passes: path, map, optimised joint path.
  std::vector<std::size_t> passCount;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    const std::string id = sectionId(model.sections[static_cast<std::size_t>(i)]);
    const auto& proc = wp.procedureFor(id);
    const int passes = static_cast<int>(proc.passes.size());
    for (int pass = 0; pass < passes; ++pass) {
      const double span = 0.4 / static_cast<double>(order.size());  // of the whole job, per section
      const double f = 0.4 * static_cast<double>(k) / static_cast<double>(order.size()) + span * pass / passes;
      auto w = planSectionWeld(model, world, i, pass, options, model.home, subRange(progress, f, f + span / passes));
      if (!w) return w.error();
      if (!w->solution.gaps.empty() && plan.message.empty()) plan.message = describeGaps(*w);
      plan.welds.push_back(std::move(*w));
    }
    weld::ProgramSection ps;
    ps.name = id;
    ps.brace = model.sections[static_cast<std::size_t>(i)].brace;
    ps.procedure = proc;
    ps.overridden = wp.sectionProcedures.count(id) > 0;
    ps.length = plan.welds.back().path.length();
    prog.sections.push_back(std::move(ps));
  }
  if (!plan.message.empty()) return plan;  // a section cannot be welded: nothing more to plan
  if (options.reorder) {
    // Nearest next weld start from where the last one ended, from home (sections keep their passes together).
    std::vector<SectionWeld> rest = std::move(plan.welds), sorted;
    std::vector<weld::ProgramSection> sections = std::move(prog.sections), sortedSections;
    prog.sections.clear();
    kinematics::JointVector at = model.home;
    while (!rest.empty()) {
      std::size_t best = 0;
      double bestD = 1e300;
      for (std::size_t k = 0; k < rest.size(); ++k) {
        if (rest[k].pass != 0) continue;
        const double d = kinematics::jointDistance(at, rest[k].solution.pieces.front().q.front());
        if (d < bestD) { bestD = d; best = k; }
      }
      const std::string id = rest[best].id;
      for (std::size_t k = 0; k < rest.size();) {
        if (rest[k].id == id) { at = rest[k].solution.pieces.back().q.back(); sorted.push_back(std::move(rest[k])); rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k)); }
        else ++k;
      }
      for (auto& s : sections) if (s.name == id) sortedSections.push_back(s);
    }
    plan.welds = std::move(sorted);
    prog.sections = std::move(sortedSections);
  }

  // 2. Approach -> weld -> retract for each piece, transitions between them.
  const auto sectionIndexOf = [&](const std::string& id) {
    for (std::size_t k = 0; k < prog.sections.size(); ++k)
      if (prog.sections[k].name == id) return static_cast<int>(k);
    return -1;
  };
  kinematics::JointVector at = model.home;
  std::string atName = "home";
  const auto addSegment = [&](weld::ProgramSegment seg, const planning::Trajectory& t) {
    seg.tStart = prog.trajectory.duration();
    prog.trajectory.append(t);
    seg.tEnd = prog.trajectory.duration();
    prog.segments.push_back(std::move(seg));
  };
  const auto transition = [&](const kinematics::JointVector& to, const std::string& toName) -> bool {
    planning::PlanRequest r = request;
    r.start = at;
    r.goals = {to};
    r.seed = request.seed + static_cast<std::uint32_t>(plan.transitions.size());
    const std::string name = atName + " -> " + toName;
    Progress cancelOnly;  // the planner's own fractions are not the program's
    cancelOnly.cancel = progress.cancel;
    auto result = planning::plan(world, model.tool.T_flange_tcp, r, cancelOnly);
    if (result.status == planning::PlanStatus::Cancelled) return false;
    plan.transitionNames.push_back(name);
    const bool ok = result.ok();
    if (ok) {
      weld::ProgramSegment seg;
      seg.kind = weld::SegmentKind::Transition;
      seg.name = name;
      seg.waypoints = result.waypoints;
      addSegment(std::move(seg), result.trajectory);
    } else {
      plan.message = "transition " + name + ": " + planning::toString(result.status) + ": " + result.message;
    }
    plan.transitions.push_back(std::move(result));
    return ok;
  };
  const std::size_t pieceTotal = [&] {
    std::size_t n = 0;
    for (const auto& w : plan.welds) n += w.solution.pieces.size();
    return n;
  }();
  std::size_t pieceDone = 0;
  for (const auto& w : plan.welds) {
    const auto& proc = wp.procedureFor(w.id);
    const int sec = sectionIndexOf(w.id);
    for (std::size_t p = 0; p < w.solution.pieces.size(); ++p) {
      if (progress.cancelled()) return Error::cancelled();
      progress.report(0.4 + 0.5 * static_cast<double>(pieceDone++) / static_cast<double>(std::max<std::size_t>(pieceTotal, 1)),
                      "planning " + w.id);
      const std::string name = w.id + (w.pass > 0 ? "_p" + std::to_string(w.pass + 1) : std::string()) +
                               (w.solution.pieces.size() > 1 ? "_" + std::to_string(p + 1) : std::string());
      auto targets = weldTargets(w, w.solution.pieces[p]);
      auto approach = detail::torchAxisLine(model, world, basePart(model), targets.front(), proc.approachDistance,
                                            options.lineStep, name + ": approach");
      auto retract = detail::torchAxisLine(model, world, basePart(model), targets.back(), proc.retractDistance,
                                           options.lineStep, name + ": retract");
      if (!approach || !retract) {
        plan.message = (!approach ? approach.error() : retract.error()).message;
        return plan;
      }
      std::reverse(approach->begin(), approach->end());  // from the approach point to the seam
      if (!transition(approach->front().q, name)) {
        if (progress.cancelled()) return Error::cancelled();
        return plan;
      }
      planning::Trajectory t;
      auto a = linearSegment(model, request, weld::SegmentKind::Approach, name, sec, w.pass, std::move(*approach),
                             proc.approachSpeed, request.settings.sampleDt, options.tcpAcceleration, t, nullptr);
      if (!a) return a.error();
      addSegment(std::move(*a), t);
      auto weldSeg = linearSegment(model, request, weld::SegmentKind::Weld, name, sec, w.pass, std::move(targets),
                                   proc.travelSpeed, options.weldSampleDt, options.tcpAcceleration, t, &prog.speedIssues);
      if (!weldSeg) return weldSeg.error();
      addSegment(std::move(*weldSeg), t);
      auto r = linearSegment(model, request, weld::SegmentKind::Retract, name, sec, w.pass, std::move(*retract),
                             proc.approachSpeed, request.settings.sampleDt, options.tcpAcceleration, t, nullptr);
      if (!r) return r.error();
      addSegment(std::move(*r), t);
      at = prog.segments.back().targets.back().q;
      atName = name;
    }
  }
  if (options.returnHome && !transition(model.home, "home")) {
    if (progress.cancelled()) return Error::cancelled();
    return plan;
  }
  plan.complete = true;

  // 3. The dense check of the whole program, welds included.
  progress.report(0.9, "dense check");
  prog.check = planning::checkTrajectory(world, model.tool.T_flange_tcp, prog.trajectory, request.settings.check);
  progress.report(1.0, "done");
  if (!prog.check.passed) plan.message = "the program failed the dense check: " + prog.check.summary();
  else if (!prog.speedIssues.empty()) plan.message = prog.speedIssues.front();
  plan.ok = plan.message.empty();
  return plan;
}

}  // namespace weldcell::project
