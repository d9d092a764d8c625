#include "widgets/weld/ProgramPanel.hpp"

#include <QAbstractItemModel>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

#include "project/CellEdits.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/planning/PlannedPath.hpp"
#include "widgets/tasks/BackgroundTask.hpp"
#include "widgets/weld/WeldJobs.hpp"
#include "widgets/weld/WeldStatusText.hpp"
#include "widgets/weld/WeldWorkbench.hpp"

namespace weldcell::widgets {
namespace {

constexpr int kIdRole = Qt::UserRole;
constexpr int kPassRole = Qt::UserRole + 1;

QString mm(double m) { return QString::number(1e3 * m, 'f', 0); }

QString seconds(double s) { return QString::number(s, 'f', 1); }

}  // namespace

ProgramPanel::ProgramPanel(WeldWorkbench* workbench, QWidget* parent)
    : QWidget(parent),
      workbench_(workbench),
      tree_(new QTreeWidget(this)),
      plan_(new QPushButton(tr("Plan &Program"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      up_(new QPushButton(tr("Move Up"), this)),
      down_(new QPushButton(tr("Move Down"), this)),
      progress_(new QProgressBar(this)),
      colouring_(new QComboBox(this)),
      summary_(new QLabel(this)) {
  setObjectName("ProgramPanel");
  tree_->setObjectName("programTree");
  tree_->setColumnCount(5);
  tree_->setHeaderLabels({tr("Section"), tr("Status"), tr("Weld [mm]"), tr("Weld [s]"), tr("Transition [s]")});
  tree_->setRootIsDecorated(true);
  tree_->setUniformRowHeights(true);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  tree_->setDragDropMode(QAbstractItemView::InternalMove);
  tree_->setDefaultDropAction(Qt::MoveAction);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(Name, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(Status, QHeaderView::Stretch);
  for (int c : {WeldLength, WeldTime, TransitionTime}) tree_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  tree_->setToolTip(tr("Drag to reorder, untick to leave a section out, double-click to show it"));
  plan_->setObjectName("planProgram");
  plan_->setToolTip(tr("Plan the whole weld program: welds, transitions, timing and the dense check (Ctrl+Shift+P)"));
  cancel_->setObjectName("cancelProgram");
  cancel_->setEnabled(false);
  up_->setObjectName("moveUp");
  down_->setObjectName("moveDown");
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  progress_->setFormat(QString());
  progress_->setValue(0);
  colouring_->setObjectName("colouring");
  colouring_->addItems({tr("Colour by feasibility"), tr("Colour by AWS zone")});
  colouring_->setToolTip(tr("Feasibility: welded green, unreachable spans red. Zones: toe orange, side blue, "
                            "transition purple, heel teal"));
  summary_->setObjectName("programSummary");
  summary_->setWordWrap(true);

  auto* moves = new QHBoxLayout;
  moves->addWidget(up_);
  moves->addWidget(down_);
  moves->addStretch(1);
  moves->addWidget(colouring_);
  auto* run = new QHBoxLayout;
  run->addWidget(plan_);
  run->addWidget(cancel_);
  run->addWidget(progress_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(tree_, 1);
  layout->addLayout(moves);
  layout->addLayout(run);
  layout->addWidget(summary_);

  connect(plan_, &QPushButton::clicked, workbench_, &WeldWorkbench::planProgram);
  connect(cancel_, &QPushButton::clicked, workbench_, &WeldWorkbench::cancelProgram);
  connect(up_, &QPushButton::clicked, this, [this] { moveSelected(-1); });
  connect(down_, &QPushButton::clicked, this, [this] { moveSelected(+1); });
  connect(colouring_, &QComboBox::currentIndexChanged, this, &ProgramPanel::colouringChanged);
  connect(workbench_, &WeldWorkbench::programStarted, this, [this] {
    plan_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    progress_->setFormat(tr("planning…"));
  });
  connect(workbench_, &WeldWorkbench::programProgressed, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(1000 * f));
    progress_->setFormat(stage);
  });
  connect(workbench_->programTask(), &BackgroundTask::finished, this, [this] {
    plan_->setEnabled(true);
    cancel_->setEnabled(false);
    progress_->setValue(0);
    progress_->setFormat(QString());
  });
  connect(workbench_, &WeldWorkbench::programPlanned, this, &ProgramPanel::onProgram);
  connect(workbench_, &WeldWorkbench::previewChanged, this, &ProgramPanel::updateStatus);
  connect(workbench_, &WeldWorkbench::sectionChanged, this, [this] {
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
      auto* item = tree_->topLevelItem(i);
      if (item->data(Name, kIdRole).toString().toStdString() == workbench_->section()) {
        const QSignalBlocker block(tree_);
        tree_->setCurrentItem(item);
      }
    }
  });
  CellDocument* doc = workbench_->document();
  connect(doc, &CellDocument::modelReset, this, &ProgramPanel::rebuild);
  connect(doc, &CellDocument::modelChanged, this, &ProgramPanel::rebuild);
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    // after the item's own change has returned: applying rebuilds the tree, deleting the item
    if (!rebuilding_ && column == Name && item->parent() == nullptr) QTimer::singleShot(0, this, &ProgramPanel::applyTree);
  });
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    const int pass = item->parent() ? item->data(Name, kPassRole).toInt() : 0;
    if (item->parent()) item = item->parent();
    workbench_->setSection(item->data(Name, kIdRole).toString().toStdString(), pass);
  });
  // a drop moves rows; the order is read back once the view has finished the move
  connect(tree_->model(), &QAbstractItemModel::rowsMoved, this, [this] {
    if (!rebuilding_) QTimer::singleShot(0, this, &ProgramPanel::applyTree);
  });
  connect(tree_->model(), &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex& under) {
    if (!rebuilding_ && !under.isValid()) QTimer::singleShot(0, this, &ProgramPanel::applyTree);
  });
  rebuild();
}

std::vector<std::string> ProgramPanel::order() const {
  std::vector<std::string> ids;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    ids.push_back(tree_->topLevelItem(i)->data(Name, kIdRole).toString().toStdString());
  return ids;
}

void ProgramPanel::rebuild() {
  const auto model = workbench_->document()->model();
  const std::string current = workbench_->section();
  rebuilding_ = true;
  tree_->clear();
  if (model) {
    const auto& wp = model->cell.workpiece;
    for (const auto& id : project::orderedSections(*model)) {
      auto* item = new QTreeWidgetItem(tree_);
      item->setText(Name, QString::fromStdString(id));
      item->setData(Name, kIdRole, QString::fromStdString(id));
      item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsDragEnabled);
      item->setCheckState(Name, wp.skippedSections.count(id) ? Qt::Unchecked : Qt::Checked);
      QStringList notes;
      if (wp.sectionProcedures.count(id)) notes << tr("own procedure");
      if (wp.rotationCurves.count(id)) notes << tr("operator's rotation");
      if (!notes.isEmpty()) item->setToolTip(Name, notes.join(", "));
      const auto passes = wp.procedureFor(id).passes.size();
      if (passes > 1) {
        for (std::size_t k = 0; k < passes; ++k) {
          auto* child = new QTreeWidgetItem(item);
          child->setText(Name, tr("pass %1").arg(k + 1));
          child->setData(Name, kPassRole, static_cast<int>(k));
          child->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
        }
        item->setExpanded(true);
      }
      if (id == current) tree_->setCurrentItem(item);
    }
  }
  rebuilding_ = false;
  updateStatus();
}

void ProgramPanel::updateStatus() {
  const auto preview = workbench_->preview();
  const auto program = workbench_->program();
  const bool programCurrent = program && program->model == workbench_->document()->model() && program->weld;
  rebuilding_ = true;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    auto* item = tree_->topLevelItem(i);
    const std::string id = item->data(Name, kIdRole).toString().toStdString();
    QString status;
    QColor colour = palette().text().color();
    if (item->checkState(Name) == Qt::Unchecked) {
      status = tr("left out");
      colour = palette().placeholderText().color();
    } else if (const auto* w = preview ? preview->find(id, 0) : nullptr) {
      status = weldSolutionText(w->solution.message);
      if (!w->solution.gaps.empty()) colour = QColor(0xd0, 0x30, 0x30);
      item->setText(WeldLength, mm(w->path.length()));
      const double speed = workbench_->document()->model()->cell.workpiece.procedureFor(id).travelSpeed;
      const auto passes = static_cast<double>(workbench_->document()->model()->cell.workpiece.procedureFor(id).passes.size());
      item->setText(WeldTime, seconds(passes * w->path.length() / speed));
      for (int k = 0; k < item->childCount(); ++k)
        if (const auto* pw = preview->find(id, k)) item->child(k)->setText(Status, weldSolutionText(pw->solution.message));
    } else if (workbench_->previewRunning()) {
      status = tr("computing…");
    }
    item->setText(TransitionTime, QString());
    if (programCurrent) {  // times of the planned program
      const auto& prog = program->weld->program;
      double weldTime = 0.0, into = 0.0;
      bool found = false;
      for (std::size_t s = 0; s < prog.segments.size(); ++s) {
        const auto& seg = prog.segments[s];
        if (seg.section < 0 || prog.sections[static_cast<std::size_t>(seg.section)].name != id) continue;
        if (seg.kind == weld::SegmentKind::Weld) weldTime += seg.tEnd - seg.tStart;
        if (!found && seg.kind == weld::SegmentKind::Approach && s > 0 &&
            prog.segments[s - 1].kind == weld::SegmentKind::Transition)
          into = prog.segments[s - 1].tEnd - prog.segments[s - 1].tStart;
        found = true;
      }
      if (found) {
        item->setText(WeldTime, seconds(weldTime));
        item->setText(TransitionTime, seconds(into));
      }
    }
    item->setText(Status, status);
    item->setForeground(Status, colour);
    item->setToolTip(Status, status);
  }
  rebuilding_ = false;
  if (!programCurrent) {
    summary_->setText(program ? tr("The cell changed since the program was planned: plan it again.")
                              : tr("Plan Program welds every ticked section in this order."));
  }
}

void ProgramPanel::onProgram(const std::shared_ptr<const PlannedPath>& path) {
  updateStatus();
  if (!path || !path->weld) {
    summary_->setText(tr("Not planned: %1").arg(QString::fromStdString(path ? path->result.message : std::string())));
    return;
  }
  const auto& prog = path->weld->program;
  const QString verdict = path->passed() ? tr("dense check passed") : QString::fromStdString(path->verdict());
  summary_->setText(tr("%1 sections, %2 mm welded in %3 s, program %4 s: %5")
                        .arg(prog.sections.size())
                        .arg(mm(prog.weldLength()))
                        .arg(seconds(prog.weldTime()))
                        .arg(seconds(prog.trajectory.duration()))
                        .arg(path->weld->message.empty() ? verdict : QString::fromStdString(path->weld->message)));
}

void ProgramPanel::moveSelected(int by) {
  auto* item = tree_->currentItem();
  if (item == nullptr) return;
  if (item->parent()) item = item->parent();
  const int from = tree_->indexOfTopLevelItem(item);
  const int to = from + by;
  if (to < 0 || to >= tree_->topLevelItemCount()) return;
  std::vector<std::string> ids = order();
  std::swap(ids[static_cast<std::size_t>(from)], ids[static_cast<std::size_t>(to)]);
  const auto model = workbench_->document()->model();
  if (!model) return;
  if (auto cell = project::setProgramOrder(model->cell, ids))
    workbench_->document()->applyCellEdit(tr("Reorder weld program"), std::move(*cell));
}

void ProgramPanel::applyTree() {
  const auto model = workbench_->document()->model();
  if (!model) return;
  project::Cell cell = model->cell;
  std::set<std::string> skipped;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    auto* item = tree_->topLevelItem(i);
    if (item->checkState(Name) == Qt::Unchecked) skipped.insert(item->data(Name, kIdRole).toString().toStdString());
  }
  const auto ids = order();
  if (ids.size() != project::orderedSections(*model).size()) {  // a drop onto a row nested it: undo the drop
    rebuild();
    return;
  }
  const bool reordered = ids != project::orderedSections(*model);
  const bool reticked = skipped != model->cell.workpiece.skippedSections;
  if (!reordered && !reticked) return;
  if (reordered) {
    auto ordered = project::setProgramOrder(cell, ids);
    if (!ordered) return rebuild();
    cell = std::move(*ordered);
  }
  for (const auto& id : ids) {
    auto ticked = project::setSectionSkipped(cell, id, skipped.count(id) > 0);
    if (!ticked) return rebuild();
    cell = std::move(*ticked);
  }
  workbench_->document()->applyCellEdit(reordered ? tr("Reorder weld program") : tr("Leave sections out of the program"),
                                        std::move(cell));
}

}  // namespace weldcell::widgets
