#include "widgets/goals/GoalsPanel.hpp"

#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <sstream>

#include "common/Units.hpp"
#include "project/CellEdits.hpp"
#include "project/SectionGoals.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/goals/CollisionCache.hpp"
#include "widgets/goals/GoalHandle.hpp"
#include "widgets/goals/JogPanel.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/scene/RobotActors.hpp"
#include "widgets/viewport/Viewport.hpp"

namespace weldcell::widgets {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

std::string reachKey(const project::Goal& g) {
  std::ostringstream o;
  o.precision(17);
  for (double v : geometry::toRowMajor(g.T_world_tcp)) o << v << ',';
  if (g.preferredConfiguration) o << g.preferredConfiguration->transpose();
  return o.str();
}

QString degrees(const kinematics::JointVector& q) {
  QStringList parts;
  for (int j = 0; j < q.size(); ++j) parts << QString::number(units::radToDeg(q[j]), 'f', 0);
  return parts.join(" ");
}

QString pairText(const collision::CollisionPair& p) {
  return QString("%1 – %2").arg(QString::fromStdString(p.first), QString::fromStdString(p.second));
}

}  // namespace

GoalsPanel::GoalsPanel(CellDocument* doc, CellScene* scene, Viewport* viewport, QWidget* parent)
    : QWidget(parent),
      doc_(doc),
      scene_(scene),
      viewport_(viewport),
      collisions_(std::make_unique<CollisionCache>()),
      list_(new QListWidget(this)),
      fromSections_(new QPushButton(tr("From Seams"), this)),
      addAtTcp_(new QPushButton(tr("Add at TCP"), this)),
      up_(new QPushButton(tr("Up"), this)),
      down_(new QPushButton(tr("Down"), this)),
      delete_(new QPushButton(tr("Delete"), this)),
      solutions_(new QComboBox(this)),
      prefer_(new QPushButton(tr("Prefer"), this)),
      status_(new QLabel(this)),
      jog_(new JogPanel(doc, this)) {
  setObjectName("GoalsPanel");
  if (scene_ && viewport_) handle_ = std::make_unique<GoalHandle>(doc_, viewport_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  list_->setObjectName("GoalList");
  list_->setToolTip(tr("Torch goals in their welding order; double-click to rename"));
  layout->addWidget(list_, 2);
  auto* buttons = new QHBoxLayout;
  fromSections_->setToolTip(tr("Add a goal at each weld section start of the seams that has none"));
  addAtTcp_->setToolTip(tr("Add a goal at the robot's current TCP pose"));
  up_->setToolTip(tr("Move the goal earlier in the sequence"));
  down_->setToolTip(tr("Move the goal later in the sequence"));
  delete_->setToolTip(tr("Delete the selected goal"));
  for (QPushButton* b : {fromSections_, addAtTcp_, up_, down_, delete_}) buttons->addWidget(b);
  layout->addLayout(buttons);

  auto* ik = new QGroupBox(tr("IK solution"), this);
  auto* ikLayout = new QVBoxLayout(ik);
  auto* row = new QHBoxLayout;
  solutions_->setObjectName("IkSolutions");
  solutions_->setToolTip(tr("Every IK solution of the selected goal: within limits first, nearest the preferred one"));
  solutions_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  prefer_->setToolTip(tr("Make the shown solution the goal's preferred one (saved with the cell)"));
  row->addWidget(solutions_, 1);
  row->addWidget(prefer_);
  ikLayout->addLayout(row);
  status_->setWordWrap(true);
  status_->setObjectName("GoalStatus");
  ikLayout->addWidget(status_);
  layout->addWidget(ik);

  auto* jogBox = new QGroupBox(tr("Jog"), this);
  auto* jogLayout = new QVBoxLayout(jogBox);
  jogLayout->addWidget(jog_);
  layout->addWidget(jogBox);

  connect(fromSections_, &QPushButton::clicked, this, &GoalsPanel::addFromSections);
  connect(addAtTcp_, &QPushButton::clicked, this, &GoalsPanel::addAtTcp);
  connect(up_, &QPushButton::clicked, this, [this] { moveSelected(-1); });
  connect(down_, &QPushButton::clicked, this, [this] { moveSelected(+1); });
  connect(delete_, &QPushButton::clicked, this, &GoalsPanel::deleteSelected);
  connect(prefer_, &QPushButton::clicked, this, &GoalsPanel::preferSelectedSolution);
  connect(solutions_, &QComboBox::currentIndexChanged, this, &GoalsPanel::showSolution);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int rowIndex) {
    doc_->selection()->setCurrent(rowIndex < 0 ? ObjectRef{} : ObjectRef{ObjectRef::Kind::Goal, rowIndex});
  });
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    const int i = list_->row(item);
    const auto model = doc_->model();
    if (!model || i < 0 || at(i) >= model->cell.goals.size()) return;
    const std::string name = item->text().trimmed().toStdString();
    if (name == model->cell.goals[at(i)].name) return;
    auto edited = project::renameGoal(model->cell, i, name);
    if (!edited) {
      emit statusMessage(QString::fromStdString(edited.error().message));
      const QSignalBlocker block(list_);
      item->setText(QString::fromStdString(model->cell.goals[at(i)].name));
      return;
    }
    doc_->applyCellEdit(tr("Rename goal %1").arg(QString::fromStdString(name)), std::move(edited).value());
  });
  connect(doc_, &CellDocument::modelReset, this, [this] {
    collisions_->clear();
    reach_.clear();
    refreshList();
  });
  connect(doc_, &CellDocument::modelChanged, this, &GoalsPanel::refreshList);
  connect(doc_->selection(), &CellSelection::changed, this, &GoalsPanel::onSelectionChanged);
  connect(doc_, &CellDocument::displayedJointsChanged, this, &GoalsPanel::updateCollisions);
  refreshList();
}

GoalsPanel::~GoalsPanel() = default;

QString GoalsPanel::statusText() const { return status_->text(); }

int GoalsPanel::selectedGoal() const { return doc_->selection()->goal(); }

project::CollisionCheck GoalsPanel::collisionCheck() {
  const auto model = doc_->model();
  if (!model) return {};
  std::string error;
  const auto world = collisions_->worldFor(*model, &error);
  if (!world) {
    if (!error.empty()) emit statusMessage(tr("Collisions are not checked: %1").arg(QString::fromStdString(error)));
    return {};
  }
  if (world.get() != reachWorld_) {  // another environment: every cached reach is stale
    reach_.clear();
    reachWorld_ = world.get();
  }
  return [world](const kinematics::JointVector& q) { return !world->firstCollision(q).has_value(); };
}

const project::GoalReach& GoalsPanel::reachOf(int index) {
  const auto model = doc_->model();
  const project::Goal& goal = model->cell.goals.at(at(index));
  const auto check = collisionCheck();
  const std::string key = goal.name + "|" + reachKey(goal);
  auto it = reach_.find(index);
  if (it == reach_.end() || it->second.key != key) {
    it = reach_.insert_or_assign(index, CachedReach{key, project::solveGoal(*model, goal, check)}).first;
  }
  return it->second.reach;
}

void GoalsPanel::refreshList() {
  const auto model = doc_->model();
  {
    // Items are updated in place, never all deleted: this runs inside the list's own
    // itemChanged when a rename is applied.
    const QSignalBlocker block(list_);
    const int n = model ? static_cast<int>(model->cell.goals.size()) : 0;
    while (list_->count() > n) delete list_->takeItem(list_->count() - 1);
    while (list_->count() < n) {
      auto* item = new QListWidgetItem(list_);
      item->setFlags(item->flags() | Qt::ItemIsEditable);
    }
    for (int i = 0; i < n; ++i) list_->item(i)->setText(QString::fromStdString(model->cell.goals[at(i)].name));
    list_->setCurrentRow(selectedGoal());
  }
  for (QPushButton* b : {fromSections_, addAtTcp_}) b->setEnabled(model != nullptr);
  flagGoals();
  onSelectionChanged();
}

void GoalsPanel::flagGoals() {
  const auto model = doc_->model();
  if (!model) return;
  for (int i = 0; i < static_cast<int>(model->cell.goals.size()); ++i) {
    const bool ok = reachOf(i).reachable();
    if (scene_) scene_->setGoalFlagged(i, !ok);
    if (QListWidgetItem* item = list_->item(i)) {
      const QSignalBlocker block(list_);
      item->setForeground(ok ? palette().text() : QBrush(QColor(200, 20, 20)));
      item->setToolTip(ok ? tr("Reachable, collision-free") : QString::fromStdString(reachOf(i).message));
    }
  }
  if (viewport_) viewport_->requestRender();
}

void GoalsPanel::onSelectionChanged() {
  const int g = selectedGoal();
  {
    const QSignalBlocker block(list_);
    list_->setCurrentRow(g);
  }
  up_->setEnabled(g > 0);
  down_->setEnabled(g >= 0 && g + 1 < list_->count());
  delete_->setEnabled(g >= 0);
  if (handle_) handle_->setGoal(g);
  const QSignalBlocker block(solutions_);
  solutions_->clear();
  const auto model = doc_->model();
  if (g < 0 || !model) {
    prefer_->setEnabled(false);
    status_->setText(model ? tr("Select a goal to see its IK solutions.") : QString());
    updateCollisions();
    return;
  }
  const project::GoalReach& reach = reachOf(g);
  for (std::size_t k = 0; k < reach.solutions.size(); ++k) {
    const auto& c = reach.solutions[k];
    QString flags = c.withinLimits ? (c.collisionFree.value_or(true) ? tr("ok") : tr("collides")) : tr("outside limits");
    solutions_->addItem(tr("%1: %2 (%3°)").arg(k + 1).arg(flags, degrees(c.q)));
  }
  prefer_->setEnabled(!reach.solutions.empty());
  const int shown = reach.chosen >= 0 ? reach.chosen : (reach.solutions.empty() ? -1 : 0);
  solutions_->setCurrentIndex(shown);
  showSolution(shown);
}

void GoalsPanel::showSolution(int solution) {
  const int g = selectedGoal();
  const auto model = doc_->model();
  if (g < 0 || !model) return;
  const project::GoalReach& reach = reachOf(g);
  const QString name = QString::fromStdString(reach.goal);
  if (solution < 0 || at(solution) >= reach.solutions.size()) {
    status_->setText(tr("<span style='color:#c01010'>%1 is unreachable: %2</span>")
                         .arg(name.toHtmlEscaped(), QString::fromStdString(reach.message).toHtmlEscaped()));
    emit statusMessage(tr("%1 is unreachable: %2").arg(name, QString::fromStdString(reach.message)));
    updateCollisions();
    return;
  }
  const auto& c = reach.solutions[at(solution)];
  doc_->setDisplayedJoints(c.q);  // updateCollisions follows
  QString text;
  if (!c.withinLimits) {
    text = tr("%1: this solution is outside the joint limits").arg(name);
  } else if (!c.collisionFree.value_or(true)) {
    const auto contacts = collisions_->contacts(*model, c.q);
    text = tr("%1: in collision: %2").arg(name, contacts.empty() ? tr("?") : pairText(contacts.front()));
  } else if (!reach.reachable()) {
    text = tr("%1 is unreachable: %2").arg(name, QString::fromStdString(reach.message));
  }
  if (text.isEmpty()) {
    status_->setText(tr("%1: reachable, collision-free (%2 of %3 solutions usable)")
                         .arg(name.toHtmlEscaped())
                         .arg(std::count_if(reach.solutions.begin(), reach.solutions.end(), [](const auto& s) { return s.usable(); }))
                         .arg(reach.solutions.size()));
  } else {
    status_->setText(QString("<span style='color:#c01010'>%1</span>").arg(text.toHtmlEscaped()));
    emit statusMessage(text);
  }
}

void GoalsPanel::updateCollisions() {
  const auto model = doc_->model();
  if (!model || !scene_ || !scene_->robot()) return;
  std::vector<std::string> bodies;
  for (const auto& p : collisions_->contacts(*model, doc_->displayedJoints())) {
    bodies.push_back(p.first);
    if (p.selfCollision) bodies.push_back(p.second);
  }
  scene_->robot()->setHighlightedBodies(bodies);
  if (viewport_) viewport_->requestRender();
}

void GoalsPanel::addFromSections() {
  const auto model = doc_->model();
  if (!model) return;
  if (model->sections.empty()) {
    emit statusMessage(tr("The workpiece has no weld sections (a parametric joint, or a part imported with its seams, has them)"));
    return;
  }
  project::SectionGoalOptions options;
  options.collisionFree = collisionCheck();
  project::Cell cell = model->cell;
  int added = 0;
  for (auto& g : project::goalsFromSections(*model, options)) {
    if (cell.goalIndex(g.name) >= 0) continue;
    auto next = project::addGoal(cell, std::move(g));
    if (!next) continue;
    cell = std::move(next).value();
    ++added;
  }
  if (added == 0) {
    emit statusMessage(tr("Every weld section has its goal already"));
    return;
  }
  doc_->applyCellEdit(tr("Add %n goal(s) from the seams", "", added), std::move(cell));
}

void GoalsPanel::addAtTcp() {
  const auto model = doc_->model();
  if (!model || doc_->displayedJoints().size() != model->robot.dof()) return;
  project::Goal g;
  g.name = project::uniqueGoalName(model->cell, "goal");
  g.T_world_tcp = model->tcpInWorld(doc_->displayedJoints());
  g.preferredConfiguration = doc_->displayedJoints();
  const int index = selectedGoal() >= 0 ? selectedGoal() + 1 : -1;
  auto edited = project::addGoal(model->cell, g, index);
  if (!edited) return;
  const int newIndex = index >= 0 ? index : static_cast<int>(model->cell.goals.size());
  if (doc_->applyCellEdit(tr("Add goal %1").arg(QString::fromStdString(g.name)), std::move(edited).value()))
    doc_->selection()->setCurrent({ObjectRef::Kind::Goal, newIndex});
}

void GoalsPanel::moveSelected(int delta) {
  const auto model = doc_->model();
  const int g = selectedGoal();
  if (!model || g < 0) return;
  auto edited = project::moveGoal(model->cell, g, g + delta);
  if (!edited) return;
  const QString name = QString::fromStdString(model->cell.goals[at(g)].name);
  if (doc_->applyCellEdit(tr("Reorder goal %1").arg(name), std::move(edited).value()))
    doc_->selection()->setCurrent({ObjectRef::Kind::Goal, g + delta});
}

void GoalsPanel::deleteSelected() {
  const auto model = doc_->model();
  const int g = selectedGoal();
  if (!model || g < 0) return;
  auto edited = project::removeGoal(model->cell, g);
  if (!edited) return;
  const QString name = QString::fromStdString(model->cell.goals[at(g)].name);
  doc_->selection()->setCurrent({});
  doc_->applyCellEdit(tr("Delete goal %1").arg(name), std::move(edited).value());
}

void GoalsPanel::preferSelectedSolution() {
  const auto model = doc_->model();
  const int g = selectedGoal();
  const int s = solutions_->currentIndex();
  if (!model || g < 0 || s < 0) return;
  const auto& reach = reachOf(g);
  if (at(s) >= reach.solutions.size()) return;
  auto edited = project::setGoalPreferredConfiguration(model->cell, g, reach.solutions[at(s)].q);
  if (!edited) return;
  doc_->applyCellEdit(tr("Prefer IK solution %1 for %2").arg(s + 1).arg(QString::fromStdString(reach.goal)), std::move(edited).value());
}

}  // namespace weldcell::widgets
