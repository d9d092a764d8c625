#include "widgets/weld/WeldJobs.hpp"

#include <algorithm>

#include "project/CellCollision.hpp"
#include "weld/WeldProcedure.hpp"
#include "widgets/planning/PlanJob.hpp"

namespace weldcell::widgets {

const project::SectionWeld* WeldPreview::find(const std::string& id, int pass) const {
  for (const auto& w : welds)
    if (w.id == id && w.pass == pass) return &w;
  return nullptr;
}

WeldPreview runWeldPreview(std::shared_ptr<const project::CellModel> model, const Progress& progress) {
  WeldPreview preview;
  preview.model = model;
  if (!model) {
    preview.message = "no cell is open";
    return preview;
  }
  if (!model->cell.workpiece.hasSeams() || model->sections.empty()) {
    preview.message = "the workpiece has no weld sections (a mesh workpiece without the tubes found in it)";
    return preview;
  }
  progress.report(0.0, "building the collision world");
  auto world = project::makeCollisionWorld(*model);
  if (!world) {
    preview.message = world.error().message;
    return preview;
  }
  const auto ids = project::programSections(*model);
  if (ids.empty()) {
    preview.message = "every weld section is left out of the program";
    return preview;
  }
  project::WeldProgramOptions options;
  options.fullMaps = true;  // the map is shown: every cell checked
  std::size_t total = 0;
  for (const auto& id : ids) total += model->cell.workpiece.procedureFor(id).passes.size();
  std::size_t done = 0;
  for (const auto& id : ids) {
    const auto index = project::findSection(*model, id);
    if (!index) continue;  // programSections names only existing sections
    const auto passes = static_cast<int>(model->cell.workpiece.procedureFor(id).passes.size());
    for (int pass = 0; pass < passes; ++pass, ++done) {
      if (progress.cancelled()) return preview;
      const double f0 = static_cast<double>(done) / static_cast<double>(total);
      const double f1 = static_cast<double>(done + 1) / static_cast<double>(total);
      progress.report(f0, id);
      auto w = project::planSectionWeld(*model, *world, *index, pass, options, model->home, subRange(progress, f0, f1));
      if (!w) {
        if (w.error().code == Error::Code::Cancelled) return preview;
        if (preview.message.empty()) preview.message = w.error().message;
        continue;
      }
      preview.welds.push_back(std::move(*w));
    }
  }
  progress.report(1.0, "weld paths done");
  return preview;
}

PlannedPath runWeldProgramJob(std::shared_ptr<const project::CellModel> model, const Progress& progress) {
  PlannedPath path;
  path.model = model;
  path.sequence = true;
  if (!model) {
    path.result.message = "no cell is open";
    return path;
  }
  const auto request = project::planRequestFromCell(*model);
  if (request) {
    path.planner = planning::toString(request->planner);
    path.objective = planning::toString(request->objective);
    path.seed = request->seed;
  }
  progress.report(0.0, "building the collision world");
  auto world = project::makeCollisionWorld(*model);
  if (!world) {
    path.result.message = world.error().message;
    return path;
  }
  auto plan = project::planWeldProgram(*model, *world, {}, progress);
  if (!plan) {
    path.result.message = plan.error().message;
    return path;
  }
  auto shared = std::make_shared<project::WeldProgramPlan>(std::move(*plan));
  const auto& program = shared->program;
  path.result.trajectory = program.trajectory;
  path.result.check = program.check;
  path.result.ok = shared->ok;
  path.result.message = shared->message;
  path.checkPerformed = shared->complete && !program.trajectory.empty();
  for (const auto& name : shared->transitionNames) path.result.names.push_back(name);
  for (const auto& seg : program.segments) {
    path.legStart.push_back(seg.tStart);
    if (seg.kind != weld::SegmentKind::Weld) continue;
    ArcSpan a;
    a.t0 = seg.tStart;
    a.t1 = seg.tEnd;
    a.speed = seg.speed;
    a.section = seg.name;
    a.pass = seg.pass;
    path.arcSpans.push_back(std::move(a));
  }
  planning::CheckSettings check;
  if (request) check = request->settings.check;
  finishPlannedPath(path, *world, check, progress);  // the failing spans, the TCP path (no legs: the segments')
  path.weld = std::move(shared);
  return path;
}

}  // namespace weldcell::widgets
