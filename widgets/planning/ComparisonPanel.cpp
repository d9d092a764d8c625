#include "widgets/planning/ComparisonPanel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "project/CellComparison.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/plots/BoxPlotWidget.hpp"
#include "widgets/tasks/BackgroundTask.hpp"

namespace weldcell::widgets {
namespace {

struct Metric {
  const char* name;
  const char* unit;
  double scale;
  planning::MetricSummary planning::PlannerSummary::*field;
};

const Metric kMetrics[] = {
    {QT_TRANSLATE_NOOP("ComparisonPanel", "Planning time"), "ms", 1e3, &planning::PlannerSummary::planningTime},
    {QT_TRANSLATE_NOOP("ComparisonPanel", "Joint path length"), "rad", 1.0, &planning::PlannerSummary::jointLength},
    {QT_TRANSLATE_NOOP("ComparisonPanel", "TCP path length"), "m", 1.0, &planning::PlannerSummary::tcpLength},
    {QT_TRANSLATE_NOOP("ComparisonPanel", "IC(c_pos)"), "m rad", 1.0, &planning::PlannerSummary::icPos},
    {QT_TRANSLATE_NOOP("ComparisonPanel", "IC(c_orient)"), "rad", 1.0, &planning::PlannerSummary::icOrient},
    {QT_TRANSLATE_NOOP("ComparisonPanel", "Duration"), "s", 1.0, &planning::PlannerSummary::duration},
};

QString spread(const planning::MetricSummary& m, double scale) {
  if (m.n == 0) return QStringLiteral("–");
  return QStringLiteral("%1 [%2, %3]")
      .arg(m.median * scale, 0, 'g', 4)
      .arg(m.p25 * scale, 0, 'g', 3)
      .arg(m.p75 * scale, 0, 'g', 3);
}

}  // namespace

ComparisonOutcome runComparisonJob(const std::shared_ptr<const project::CellModel>& model, planning::ComparisonSpec spec,
                                   const Progress& progress) {
  ComparisonOutcome out;
  if (!model) {
    out.error = "no cell is open";
    return out;
  }
  progress.report(0.0, "building the collision world");
  auto world = project::makeCollisionWorld(*model);
  if (!world) {
    out.error = world.error().message;
    return out;
  }
  auto transitions = project::comparisonTransitions(*model, *world);
  if (!transitions) {
    out.error = transitions.error().message;
    return out;
  }
  spec.transitions = std::move(*transitions);
  out.transitions = static_cast<int>(spec.transitions.size());
  out.result = planning::runComparison(*world, model->tool.T_flange_tcp, spec, progress);
  out.cancelled = progress.cancelled();
  return out;
}

ComparisonPanel::ComparisonPanel(CellDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      task_(new BackgroundTask(this)),
      trials_(new QSpinBox(this)),
      time_(new QDoubleSpinBox(this)),
      seed_(new QSpinBox(this)),
      objective_(new QComboBox(this)),
      run_(new QPushButton(tr("&Run Study"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      table_(new QTableWidget(0, 8, this)),
      metric_(new QComboBox(this)),
      plot_(new BoxPlotWidget(this)) {
  setObjectName("ComparisonPanel");
  auto* plannerBox = new QGridLayout;
  int k = 0;
  for (auto p : planning::allPlanners()) {
    auto* c = new QCheckBox(QString::fromLatin1(planning::toString(p)), this);
    c->setChecked(true);
    c->setProperty("planner", static_cast<int>(p));
    c->setToolTip(tr("Include %1 in the study").arg(c->text()));
    plannerBox->addWidget(c, k / 3, k % 3);
    planners_.push_back(c);
    ++k;
  }
  trials_->setObjectName("trials");
  trials_->setRange(1, 100);
  trials_->setValue(5);
  trials_->setToolTip(tr("Trials per planner and transition (the paper uses 15); trial k uses seed + k"));
  time_->setObjectName("timeLimit");
  time_->setRange(0.1, 60.0);
  time_->setValue(1.0);
  time_->setDecimals(1);
  time_->setSuffix(tr(" s"));
  time_->setToolTip(tr("Time limit of each trial"));
  seed_->setRange(0, 999999);
  seed_->setValue(1);
  seed_->setToolTip(tr("Seed of trial 0"));
  objective_->addItem(tr("c_pos"), static_cast<int>(planning::ObjectiveType::CPos));
  objective_->addItem(tr("c_orient"), static_cast<int>(planning::ObjectiveType::COrient));
  objective_->addItem(tr("Joint path length"), static_cast<int>(planning::ObjectiveType::Length));
  objective_->setToolTip(tr("The objective every planner optimises"));
  auto* form = new QFormLayout;
  form->addRow(tr("Planners"), plannerBox);
  form->addRow(tr("Trials"), trials_);
  form->addRow(tr("Time per trial"), time_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Objective"), objective_);
  run_->setObjectName("runStudy");
  run_->setToolTip(tr("Plan every transition home → goal 1 → … with each planner, trial by trial"));
  cancel_->setToolTip(tr("Stop the study; the trials done so far are kept"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setMaximumHeight(14);
  status_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);

  table_->setObjectName("summary");
  QStringList headers{tr("Planner"), tr("Success")};
  for (const auto& m : kMetrics) headers << QStringLiteral("%1 [%2]").arg(tr(m.name), QString::fromLatin1(m.unit));
  table_->setHorizontalHeaderLabels(headers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setToolTip(tr("Median [25th, 75th percentile] over the successful trials"));
  for (const auto& m : kMetrics) metric_->addItem(tr(m.name));
  metric_->setToolTip(tr("The metric the box plot shows"));
  auto* plotBox = new QWidget(this);
  auto* plotLayout = new QVBoxLayout(plotBox);
  plotLayout->setContentsMargins(0, 0, 0, 0);
  plotLayout->addWidget(metric_);
  plotLayout->addWidget(plot_, 1);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(plotBox);
  split->setStretchFactor(1, 2);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(split, 1);

  connect(run_, &QPushButton::clicked, this, &ComparisonPanel::run);
  connect(cancel_, &QPushButton::clicked, this, &ComparisonPanel::cancel);
  connect(metric_, &QComboBox::currentIndexChanged, this, &ComparisonPanel::updatePlot);
  connect(task_, &BackgroundTask::progressed, this, [this](double f, const QString& s) {
    progress_->setValue(static_cast<int>(f * 1000));
    status_->setText(s);
  });
  connect(document_, &CellDocument::modelReset, this, [this] { setRunning(task_->isRunning()); });
  setRunning(false);
}

planning::ComparisonSpec ComparisonPanel::spec() const {
  planning::ComparisonSpec s;
  s.planners.clear();
  for (auto* c : planners_)
    if (c->isChecked()) s.planners.push_back(static_cast<planning::PlannerType>(c->property("planner").toInt()));
  if (const auto m = document_->model()) {
    if (auto r = project::planRequestFromCell(*m); r) s.base = *r;
  }
  s.base.objective = static_cast<planning::ObjectiveType>(objective_->currentData().toInt());
  s.base.timeLimit = time_->value();
  s.base.seed = static_cast<std::uint32_t>(seed_->value());
  s.trials = trials_->value();
  return s;
}

void ComparisonPanel::setTrials(int n) { trials_->setValue(n); }
void ComparisonPanel::setTimeLimit(double seconds) { time_->setValue(seconds); }
void ComparisonPanel::setPlanners(const std::vector<planning::PlannerType>& planners) {
  for (auto* c : planners_) {
    const auto p = static_cast<planning::PlannerType>(c->property("planner").toInt());
    c->setChecked(std::find(planners.begin(), planners.end(), p) != planners.end());
  }
}

bool ComparisonPanel::run() {
  const auto model = document_->model();
  auto s = spec();
  if (!model || task_->isRunning() || s.planners.empty()) {
    if (s.planners.empty()) status_->setText(tr("Tick at least one planner."));
    return false;
  }
  progress_->setValue(0);
  status_->setText(tr("Running…"));
  const bool started = startTask<ComparisonOutcome>(
      *task_, [model, s](const Progress& p) { return runComparisonJob(model, s, p); },
      [this](ComparisonOutcome o) {
        outcome_ = std::move(o);
        setRunning(false);
        showOutcome();
      });
  setRunning(started);
  return started;
}

void ComparisonPanel::cancel() { task_->cancel(); }

void ComparisonPanel::setRunning(bool running) {
  run_->setEnabled(!running && document_->model() != nullptr);
  cancel_->setEnabled(running);
  progress_->setVisible(running);
}

void ComparisonPanel::showOutcome() {
  if (!outcome_.error.empty()) {
    status_->setText(tr("Cannot run the study: %1").arg(QString::fromStdString(outcome_.error)));
    status_->setStyleSheet("color: #d03030;");
    return;
  }
  status_->setStyleSheet({});
  const auto& r = outcome_.result;
  status_->setText((outcome_.cancelled ? tr("Cancelled: %1 trials done") : tr("%1 trials done"))
                       .arg(r.trials.size()) +
                   tr(" (%1 transitions); median [p25, p75] over successful trials").arg(outcome_.transitions));
  table_->setRowCount(static_cast<int>(r.summary.size()));
  for (int i = 0; i < static_cast<int>(r.summary.size()); ++i) {
    const auto& s = r.summary[static_cast<std::size_t>(i)];
    table_->setItem(i, 0, new QTableWidgetItem(QString::fromLatin1(planning::toString(s.planner))));
    table_->setItem(i, 1, new QTableWidgetItem(QStringLiteral("%1/%2").arg(s.successes).arg(s.trials)));
    int col = 2;
    for (const auto& m : kMetrics) table_->setItem(i, col++, new QTableWidgetItem(spread(s.*(m.field), m.scale)));
  }
  updatePlot();
}

void ComparisonPanel::updatePlot() {
  const int idx = std::max(0, metric_->currentIndex());
  const auto& m = kMetrics[static_cast<std::size_t>(idx)];
  std::vector<BoxPlotWidget::Box> boxes;
  for (const auto& s : outcome_.result.summary) {
    const auto& v = s.*(m.field);
    boxes.push_back({QString::fromLatin1(planning::toString(s.planner)), v.n, v.min * m.scale, v.p25 * m.scale,
                     v.median * m.scale, v.p75 * m.scale, v.max * m.scale});
  }
  plot_->setTitle(QStringLiteral("%1 [%2]").arg(tr(m.name), QString::fromLatin1(m.unit)));
  plot_->setBoxes(std::move(boxes));
}

}  // namespace weldcell::widgets
