#include "widgets/weld/WeldWorkbench.hpp"

#include <QElapsedTimer>
#include <QCoreApplication>
#include <QThread>
#include <QTimer>

#include "project/CellEdits.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/tasks/BackgroundTask.hpp"
#include "widgets/weld/WeldJobs.hpp"

namespace weldcell::widgets {

WeldWorkbench::WeldWorkbench(CellDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      previewTask_(new BackgroundTask(this)),
      programTask_(new BackgroundTask(this)),
      debounce_(new QTimer(this)) {
  debounce_->setSingleShot(true);
  debounce_->setInterval(150);  // a spin-box drag: one preview when it pauses
  connect(debounce_, &QTimer::timeout, this, &WeldWorkbench::startPreview);
  connect(document_, &CellDocument::modelReset, this, [this] {
    program_.reset();
    section_.clear();
    pass_ = 0;
    map_.reset();
    preview_.reset();
    emit previewChanged();
    emit sectionChanged();
    schedulePreview();
  });
  connect(document_, &CellDocument::modelChanged, this, &WeldWorkbench::schedulePreview);
  connect(document_->selection(), &CellSelection::changed, this, &WeldWorkbench::onSelection);
  connect(programTask_, &BackgroundTask::progressed, this, &WeldWorkbench::programProgressed);
  if (document_->model()) schedulePreview();
}

WeldWorkbench::~WeldWorkbench() = default;

bool WeldWorkbench::previewCurrent() const { return preview_ && preview_->model == document_->model(); }

bool WeldWorkbench::previewRunning() const { return previewTask_->isRunning() || debounce_->isActive(); }

bool WeldWorkbench::waitForPreview(int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (!previewCurrent() && clock.elapsed() < timeoutMs) {
    if (!document_->model()) return true;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  return previewCurrent();
}

void WeldWorkbench::schedulePreview() {
  if (!document_->model()) return;
  emit previewStarted();
  debounce_->start();
}

void WeldWorkbench::startPreview() {
  if (previewTask_->isRunning()) {  // an edit during a preview: the next one starts when it ends
    rerun_ = true;
    previewTask_->cancel();
    return;
  }
  const auto model = document_->model();
  if (!model) return;
  rerun_ = false;
  startTask<WeldPreview>(
      *previewTask_, [model](const Progress& p) { return runWeldPreview(model, p); },
      [this](WeldPreview result) {
        const bool current = result.model == document_->model();
        if (current || !preview_) {
          preview_ = std::make_shared<const WeldPreview>(std::move(result));
          map_.reset();
          if (const auto* w = currentWeld()) map_ = std::make_unique<weld::RotationMap>(w->map);
          emit previewChanged();
          if (!preview_->message.empty()) emit statusMessage(tr("Weld paths: %1").arg(QString::fromStdString(preview_->message)));
        }
        if (rerun_ || !current) QTimer::singleShot(0, this, &WeldWorkbench::startPreview);
      });
}

void WeldWorkbench::onSelection(const ObjectRef& ref) {
  const auto model = document_->model();
  if (ref.kind != ObjectRef::Kind::Section || !model || ref.index < 0 ||
      ref.index >= static_cast<int>(model->sections.size()))
    return;
  setSection(project::sectionId(model->sections[static_cast<std::size_t>(ref.index)]), 0);
}

void WeldWorkbench::setSection(const std::string& id, int pass) {
  if (id == section_ && pass == pass_) return;
  section_ = id;
  pass_ = std::max(0, pass);
  map_.reset();
  if (const auto* w = currentWeld()) map_ = std::make_unique<weld::RotationMap>(w->map);
  const int index = sectionIndex(id);
  if (index >= 0) document_->selection()->setCurrent({ObjectRef::Kind::Section, index});
  emit sectionChanged();
}

const project::SectionWeld* WeldWorkbench::currentWeld() const {
  return preview_ && !section_.empty() ? preview_->find(section_, pass_) : nullptr;
}

int WeldWorkbench::sectionIndex(const std::string& id) const {
  const auto model = document_->model();
  if (!model) return -1;
  for (std::size_t i = 0; i < model->sections.size(); ++i)
    if (project::sectionId(model->sections[i]) == id) return static_cast<int>(i);
  return -1;
}

Result<weld::WeldSolution> WeldWorkbench::follow(const weld::RotationCurve& curve) {
  const auto* w = currentWeld();
  if (w == nullptr || !map_ || !preview_->model) return Error::invalid(tr("no weld section is shown").toStdString());
  if (auto st = weld::validate(curve, "rotation curve"); !st) return st.error();
  const auto& m = *preview_->model;
  weld::ReachContext context;  // the map is fully checked: no collision check here (see followRotationCurve)
  context.robot = &m.robot;
  context.T_base_part = m.cell.robot.T_world_base.inverse() * m.cell.workpiece.T_world_part;
  context.T_flange_tcp = m.tool.T_flange_tcp;
  return weld::followRotationCurve(m.robot, w->path, *map_, curve, &context, {}, m.home);
}

bool WeldWorkbench::commitCurve(const weld::RotationCurve& curve) {
  const auto followed = follow(curve);
  if (!followed) {
    emit statusMessage(tr("Rotation curve refused: %1").arg(QString::fromStdString(followed.error().message)));
    return false;
  }
  auto cell = project::setRotationCurve(document_->model()->cell, section_, curve);
  if (!cell) {
    emit statusMessage(QString::fromStdString(cell.error().message));
    return false;
  }
  return document_->applyCellEdit(tr("Edit rotation curve of %1").arg(QString::fromStdString(section_)), std::move(*cell));
}

void WeldWorkbench::optimise() {
  const auto model = document_->model();
  if (!model || section_.empty() || model->cell.workpiece.rotationCurves.count(section_) == 0) return;
  if (auto cell = project::setRotationCurve(model->cell, section_, std::nullopt))
    document_->applyCellEdit(tr("Optimise rotation of %1").arg(QString::fromStdString(section_)), std::move(*cell));
}

bool WeldWorkbench::planProgram() {
  const auto model = document_->model();
  if (!model) return false;
  const bool started = startTask<PlannedPath>(
      *programTask_, [model](const Progress& p) { return runWeldProgramJob(model, p); },
      [this](PlannedPath path) {
        if (programTask_->cancelRequested()) {
          emit statusMessage(tr("Program planning cancelled"));
          return;
        }
        program_ = std::make_shared<const PlannedPath>(std::move(path));
        emit programPlanned(program_);
      });
  if (started) emit programStarted();
  return started;
}

void WeldWorkbench::cancelProgram() { programTask_->cancel(); }

bool WeldWorkbench::programRunning() const { return programTask_->isRunning(); }

}  // namespace weldcell::widgets
