#include "widgets/shell/SceneTreeDock.hpp"

#include <QHeaderView>
#include <QScrollBar>
#include <QTreeWidgetItemIterator>
#include <QTreeWidget>

#include "common/Units.hpp"

namespace weldcell::widgets {
namespace {

constexpr int kRefRole = Qt::UserRole + 1;

void setRef(QTreeWidgetItem* item, ObjectRef::Kind kind, int index = -1) {
  item->setData(0, kRefRole, QPoint(static_cast<int>(kind), index));
}

ObjectRef refOf(const QTreeWidgetItem* item) {
  const QVariant v = item->data(0, kRefRole);
  if (!v.isValid()) return {};
  const QPoint p = v.toPoint();
  return {static_cast<ObjectRef::Kind>(p.x()), p.y()};
}

QString mm(const Eigen::Vector3d& p) {
  return QString("%1, %2, %3 mm").arg(p.x() * 1e3, 0, 'f', 0).arg(p.y() * 1e3, 0, 'f', 0).arg(p.z() * 1e3, 0, 'f', 0);
}

}  // namespace

SceneTreeDock::SceneTreeDock(QWidget* parent) : QDockWidget(tr("Scene"), parent), tree_(new QTreeWidget(this)) {
  setObjectName("SceneDock");
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Object"), tr("Details")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  tree_->setToolTip(tr("Objects of the cell; untick a group to hide it in the 3D view"));
  setWidget(tree_);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, [this] {
    const auto items = tree_->selectedItems();
    emit objectSelected(items.isEmpty() ? ObjectRef{} : refOf(items.first()));
  });
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (column != 0 || item->parent() != nullptr) return;
    emit groupVisibilityChanged(item->data(0, Qt::UserRole).toString(), item->checkState(0) == Qt::Checked);
  });
}

void SceneTreeDock::setModel(const std::shared_ptr<const project::CellModel>& model) {
  const QSignalBlocker block(tree_);
  QStringList collapsed;  // keep what the user folded across edits
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (!tree_->topLevelItem(i)->isExpanded()) collapsed << tree_->topLevelItem(i)->data(0, Qt::UserRole).toString();
  const bool first = tree_->topLevelItemCount() == 0;
  QStringList hidden;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->checkState(0) != Qt::Checked) hidden << tree_->topLevelItem(i)->data(0, Qt::UserRole).toString();
  const int scroll = tree_->verticalScrollBar()->value();
  tree_->clear();
  if (!model) return;
  const auto& m = *model;
  auto group = [&, this](const QString& key, const QString& label, const QString& details) {
    auto* item = new QTreeWidgetItem(tree_, {label, details});
    item->setData(0, Qt::UserRole, key);
    item->setCheckState(0, hidden.contains(key) ? Qt::Unchecked : Qt::Checked);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    return item;
  };
  auto* robot = group("robot", tr("Robot"), QString::fromStdString(m.robot.name));
  setRef(robot, ObjectRef::Kind::Robot);
  for (int i = 0; i < m.robot.dof(); ++i) {
    const auto& l = m.robot.limits(i);
    new QTreeWidgetItem(robot, {QString::fromStdString(m.robot.activeJointNames()[static_cast<std::size_t>(i)]),
                                tr("%1° … %2°").arg(units::radToDeg(l.lower), 0, 'f', 0).arg(units::radToDeg(l.upper), 0, 'f', 0)});
  }
  new QTreeWidgetItem(robot, {tr("Tool"), QString::fromStdString(m.tool.name)});
  setRef(group("workbench", tr("Workbench"), mm(m.cell.workbench.size)), ObjectRef::Kind::Workbench);
  auto* workpiece = group("workpiece", tr("Workpiece"), QString::fromStdString(m.cell.workpiece.name));
  workpiece->setToolTip(1, mm(m.cell.workpiece.T_world_part.translation()));
  setRef(workpiece, ObjectRef::Kind::Workpiece);
  auto* fixtures = group("fixtures", tr("Fixtures"), QString::number(m.cell.fixtures.size()));
  for (std::size_t i = 0; i < m.cell.fixtures.size(); ++i) {
    const auto& f = m.cell.fixtures[i];
    setRef(new QTreeWidgetItem(fixtures, {QString::fromStdString(f.name), mm(f.T_world_fixture.translation())}),
           ObjectRef::Kind::Fixture, static_cast<int>(i));
  }
  auto* sensors = group("sensors", tr("Sensors"), QString::number(m.cell.sensors.size()));
  for (std::size_t i = 0; i < m.cell.sensors.size(); ++i) {
    const auto& s = m.cell.sensors[i];
    setRef(new QTreeWidgetItem(sensors, {QString::fromStdString(s.name), tr("%1×%2 px").arg(s.intrinsics.width).arg(s.intrinsics.height)}),
           ObjectRef::Kind::Sensor, static_cast<int>(i));
  }
  auto* goals = group("goals", tr("Goals"), QString::number(m.cell.goals.size()));
  for (std::size_t i = 0; i < m.cell.goals.size(); ++i) {
    const auto& g = m.cell.goals[i];
    setRef(new QTreeWidgetItem(goals, {QString::fromStdString(g.name), mm(g.T_world_tcp.translation())}), ObjectRef::Kind::Goal,
           static_cast<int>(i));
  }
  group("seams", tr("Seams"), QString::number(m.sections.size()) + " " + tr("sections"));
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = tree_->topLevelItem(i);
    const QString key = item->data(0, Qt::UserRole).toString();
    item->setExpanded(first ? (key == "goals" || key == "fixtures") : !collapsed.contains(key));
  }
  tree_->verticalScrollBar()->setValue(scroll);
}

QTreeWidgetItem* SceneTreeDock::itemOf(const ObjectRef& ref) const {
  if (ref.isNone()) return nullptr;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if (refOf(*it) == ref) return *it;
  return nullptr;
}

void SceneTreeDock::setCurrentObject(const ObjectRef& ref) {
  const QSignalBlocker block(tree_);
  tree_->clearSelection();
  if (QTreeWidgetItem* item = itemOf(ref)) {
    item->setSelected(true);
    tree_->setCurrentItem(item);
    tree_->scrollToItem(item);
  }
}

}  // namespace weldcell::widgets
