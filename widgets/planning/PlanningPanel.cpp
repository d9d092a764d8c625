#include "widgets/planning/PlanningPanel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "project/CellCollision.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/planning/PlanStatusText.hpp"
#include "widgets/tasks/BackgroundTask.hpp"

namespace weldcell::widgets {
namespace {

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignRight | Qt::AlignVCenter) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(align);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  return item;
}

}  // namespace

PlanningPanel::PlanningPanel(CellDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), task_(new BackgroundTask(this)) {
  setObjectName("PlanningPanel");
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  planner_ = new QComboBox(this);
  planner_->setObjectName("planner");
  for (auto p : planning::allPlanners()) planner_->addItem(QString::fromLatin1(planning::toString(p)), static_cast<int>(p));
  planner_->setToolTip(tr("OMPL planner: BiTRRT (the paper's choice), PRM*, LBTRRT, RRT-Connect or RRT*"));
  objective_ = new QComboBox(this);
  objective_->setObjectName("objective");
  objective_->addItem(tr("Weighted c_pos + c_orient (the cell's weights)"), static_cast<int>(planning::ObjectiveType::Weighted));
  objective_->addItem(tr("c_pos (TCP position)"), static_cast<int>(planning::ObjectiveType::CPos));
  objective_->addItem(tr("c_orient (TCP orientation)"), static_cast<int>(planning::ObjectiveType::COrient));
  objective_->addItem(tr("Joint path length"), static_cast<int>(planning::ObjectiveType::Length));
  objective_->setToolTip(tr("The integral cost the planner optimises (paper eq. 2-4)"));
  time_ = new QDoubleSpinBox(this);
  time_->setObjectName("timeLimit");
  time_->setRange(0.1, 600.0);
  time_->setDecimals(1);
  time_->setSuffix(tr(" s"));
  time_->setToolTip(tr("Wall-time budget of the planner per transition"));
  seed_ = new QSpinBox(this);
  seed_->setObjectName("seed");
  seed_->setRange(0, 999999);
  seed_->setToolTip(tr("Random seed: the same seed reproduces the same path (leg k of a sequence uses seed + k)"));
  form->addRow(tr("Planner"), planner_);
  form->addRow(tr("Objective"), objective_);
  form->addRow(tr("Time limit"), time_);
  form->addRow(tr("Seed"), seed_);

  from_ = new QComboBox(this);
  from_->setObjectName("from");
  from_->setToolTip(tr("Start of the transition: home or a goal"));
  to_ = new QComboBox(this);
  to_->setObjectName("to");
  to_->setToolTip(tr("End of the transition"));
  auto* stops = new QHBoxLayout;
  stops->addWidget(from_, 1);
  stops->addWidget(new QLabel(QStringLiteral("→"), this));
  stops->addWidget(to_, 1);
  form->addRow(tr("Transition"), stops);

  planOne_ = new QPushButton(tr("Plan &Transition"), this);
  planOne_->setObjectName("planTransition");
  planOne_->setToolTip(tr("Plan the transition From → To (Ctrl+T)"));
  planAll_ = new QPushButton(tr("Plan &Sequence"), this);
  planAll_->setObjectName("planSequence");
  planAll_->setToolTip(tr("Plan home → goal 1 → goal 2 → … across every weld section (Ctrl+Alt+P)"));
  returnHome_ = new QCheckBox(tr("Return home"), this);
  returnHome_->setObjectName("returnHome");
  returnHome_->setChecked(true);
  returnHome_->setToolTip(tr("End the sequence with a transition back to the home configuration"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(planOne_);
  buttons->addWidget(planAll_);
  buttons->addWidget(returnHome_);
  buttons->addStretch();

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setMaximumHeight(14);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName("cancel");
  cancel_->setToolTip(tr("Stop planning (Esc)"));
  cancel_->setShortcut(QKeySequence(Qt::Key_Escape));
  stage_ = new QLabel(this);
  stage_->setEnabled(false);
  auto* running = new QHBoxLayout;
  running->addWidget(progress_, 1);
  running->addWidget(cancel_);

  table_ = new QTableWidget(0, 6, this);
  table_->setObjectName("transitions");
  table_->setHorizontalHeaderLabels({tr("Transition"), tr("Status"), tr("Planning [ms]"), tr("IC(c_pos)"),
                                     tr("IC(c_orient)"), tr("Duration [s]")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setToolTip(tr("One row per planned transition; IC values are the paper's integral costs"));

  verdict_ = new QLabel(tr("No trajectory planned yet."), this);
  verdict_->setObjectName("verdict");
  verdict_->setWordWrap(true);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  export_ = new QPushButton(tr("&Export…"), this);
  export_->setObjectName("export");
  export_->setToolTip(tr("Write the planned trajectory as ABB RAPID, CSV or JSON (Ctrl+E)"));
  auto* compare = new QPushButton(tr("Compare Planners…"), this);
  compare->setToolTip(tr("Run the planner comparison study on the cell's goals"));
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(verdict_, 1);
  bottom->addWidget(compare);
  bottom->addWidget(export_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addLayout(running);
  layout->addWidget(stage_);
  layout->addWidget(table_, 1);
  layout->addLayout(bottom);

  connect(planOne_, &QPushButton::clicked, this, &PlanningPanel::planTransition);
  connect(planAll_, &QPushButton::clicked, this, &PlanningPanel::planSequence);
  connect(cancel_, &QPushButton::clicked, this, &PlanningPanel::cancel);
  connect(export_, &QPushButton::clicked, this, &PlanningPanel::exportRequested);
  connect(compare, &QPushButton::clicked, this, &PlanningPanel::compareRequested);
  connect(task_, &BackgroundTask::progressed, this, [this](double f, const QString& s) {
    progress_->setValue(static_cast<int>(f * 1000));
    stage_->setText(s);
  });
  connect(document_, &CellDocument::modelReset, this, [this] {
    loadDefaults();
    rebuildStops();
  });
  connect(document_, &CellDocument::modelChanged, this, &PlanningPanel::rebuildStops);
  loadDefaults();
  rebuildStops();
  setRunning(false);
}

PlanningPanel::~PlanningPanel() = default;

void PlanningPanel::loadDefaults() {
  const auto m = document_->model();
  planning::PlanRequest r;
  if (m) {
    if (auto fromCell = project::planRequestFromCell(*m); fromCell) r = *fromCell;
  }
  planner_->setCurrentIndex(planner_->findData(static_cast<int>(r.planner)));
  objective_->setCurrentIndex(objective_->findData(static_cast<int>(r.objective)));
  time_->setValue(r.timeLimit);
  seed_->setValue(static_cast<int>(r.seed));
}

void PlanningPanel::rebuildStops() {
  const QString from = from_->currentText(), to = to_->currentText();
  from_->clear();
  to_->clear();
  from_->addItem(QStringLiteral("home"));
  if (const auto m = document_->model()) {
    for (const auto& g : m->cell.goals) {
      from_->addItem(QString::fromStdString(g.name));
      to_->addItem(QString::fromStdString(g.name));
    }
  }
  to_->addItem(QStringLiteral("home"));
  if (from_->findText(from) >= 0) from_->setCurrentText(from);
  if (to_->findText(to) >= 0) to_->setCurrentText(to);
  setRunning(task_->isRunning());
}

planning::PlanRequest PlanningPanel::request() const {
  planning::PlanRequest r;
  if (const auto m = document_->model()) {
    if (auto fromCell = project::planRequestFromCell(*m); fromCell) r = *fromCell;
  }
  r.planner = static_cast<planning::PlannerType>(planner_->currentData().toInt());
  r.objective = static_cast<planning::ObjectiveType>(objective_->currentData().toInt());
  r.timeLimit = time_->value();
  r.seed = static_cast<std::uint32_t>(seed_->value());
  return r;
}

bool PlanningPanel::planTransition() {
  PlanJobSpec spec;
  spec.from = from_->currentText().toStdString();
  spec.to = to_->currentText().toStdString();
  return start(std::move(spec));
}

bool PlanningPanel::planSequence() {
  PlanJobSpec spec;
  spec.sequence = true;
  spec.returnHome = returnHome_->isChecked();
  return start(std::move(spec));
}

bool PlanningPanel::start(PlanJobSpec spec) {
  spec.model = document_->model();
  if (!spec.model || task_->isRunning()) return false;
  spec.request = request();
  progress_->setValue(0);
  stage_->setText(tr("Planning…"));
  const bool started = startTask<PlannedPath>(
      *task_, [spec](const Progress& p) { return runPlanJob(spec, p); },
      [this](PlannedPath path) {
        setRunning(false);
        showPath(std::make_shared<const PlannedPath>(std::move(path)));
      });
  setRunning(started);
  return started;
}

void PlanningPanel::cancel() {
  task_->cancel();
  stage_->setText(tr("Cancelling…"));
}

void PlanningPanel::setRunning(bool running) {
  const bool open = document_->model() != nullptr;
  planOne_->setEnabled(open && !running && to_->count() > 0);
  planAll_->setEnabled(open && !running && from_->count() > 1);
  cancel_->setEnabled(running);
  progress_->setVisible(running);
  cancel_->setVisible(running);
  stage_->setVisible(running);
  export_->setEnabled(!running && path_ && path_->hasTrajectory());
}

void PlanningPanel::showPath(std::shared_ptr<const PlannedPath> path) {
  path_ = std::move(path);
  const auto& r = path_->result;
  table_->setRowCount(static_cast<int>(r.legs.size()));
  for (int i = 0; i < static_cast<int>(r.legs.size()); ++i) {
    const auto& leg = r.legs[static_cast<std::size_t>(i)];
    const bool planned = leg.ok() || leg.status == planning::PlanStatus::CheckFailed;
    auto* status = cell(planStatusText(leg.status), Qt::AlignLeft | Qt::AlignVCenter);
    status->setToolTip(QString::fromStdString(leg.message));
    status->setForeground(leg.ok() ? QColor(40, 150, 60) : QColor(200, 40, 40));
    table_->setItem(i, 0, cell(QString::fromStdString(r.names[static_cast<std::size_t>(i)]), Qt::AlignLeft | Qt::AlignVCenter));
    table_->setItem(i, 1, status);
    table_->setItem(i, 2, cell(QString::number(leg.planningTime * 1e3, 'f', 1)));
    table_->setItem(i, 3, cell(planned ? QString::number(leg.icPos, 'f', 4) : QStringLiteral("–")));
    table_->setItem(i, 4, cell(planned ? QString::number(leg.icOrient, 'f', 4) : QStringLiteral("–")));
    table_->setItem(i, 5, cell(planned ? QString::number(leg.duration, 'f', 2) : QStringLiteral("–")));
  }
  const QString verdict = checkVerdictText(*path_);
  if (path_->passed()) {
    verdict_->setText(tr("Dense check: %1 — trajectory %2 s").arg(verdict).arg(path_->trajectory().duration(), 0, 'f', 2));
    verdict_->setStyleSheet("color: #2a9a3c;");
  } else {
    const QString why = r.legs.empty() ? QString::fromStdString(r.message) : verdict;
    verdict_->setText(tr("Dense check: %1").arg(why));
    verdict_->setStyleSheet("color: #d03030;");
  }
  setRunning(false);
  emit pathPlanned(path_);
}

}  // namespace weldcell::widgets
