#include "widgets/flow/FlowDocks.hpp"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>

#include "project/WeldProgramPlanner.hpp"
#include "widgets/clouds/CloudPanel.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/export/ExportDialog.hpp"
#include "widgets/planning/ComparisonPanel.hpp"
#include "widgets/planning/PlanStatusText.hpp"
#include "widgets/planning/PlanningPanel.hpp"
#include "widgets/plots/TrajectoryPlotsPanel.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/scene/CloudLayer.hpp"
#include "widgets/scene/RobotActors.hpp"
#include "widgets/scene/TrailLayer.hpp"
#include "widgets/shell/Appearance.hpp"
#include "widgets/shell/DockTitles.hpp"
#include "widgets/timeline/TimelinePanel.hpp"
#include "widgets/viewport/Viewport.hpp"

namespace weldcell::widgets {
namespace {

QDockWidget* dock(QMainWindow* w, const QString& title, const QString& objectName, QWidget* content) {
  auto* d = new QDockWidget(title, w);
  d->setObjectName(objectName);
  d->setWidget(content);
  return d;
}

/// The panel in a scroll area: a tall panel scrolls instead of making the window taller than
/// the screen (the main window's minimum height is its docks' minimum heights stacked).
QWidget* scrollable(QWidget* content) {
  auto* area = new QScrollArea;
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setWidget(content);
  return area;
}

}  // namespace

FlowDocks::FlowDocks(QMainWindow* window, CellDocument* document, Viewport* viewport)
    : QObject(window),
      window_(window),
      document_(document),
      viewport_(viewport),
      trail_(std::make_unique<TrailLayer>(viewport->renderer())),
      cloudLayer_(std::make_unique<CloudLayer>(viewport->renderer())),
      planning_(new PlanningPanel(document, window)),
      timeline_(new TimelinePanel(document, window)),
      plots_(new TrajectoryPlotsPanel(window)),
      comparison_(new ComparisonPanel(document, window)),
      clouds_(new CloudPanel(document, cloudLayer_.get(), window)) {
  planningDock_ = dock(window, tr("Planning"), "PlanningDock", scrollable(planning_));
  setDockTitles(planningDock_, tr("Plan", "dock tab"), tr("Planning"));
  comparisonDock_ = dock(window, tr("Planner Comparison"), "ComparisonDock", scrollable(comparison_));
  setDockTitles(comparisonDock_, tr("Compare", "dock tab"), tr("Planner Comparison"));
  plotsDock_ = dock(window, tr("Plots"), "PlotsDock", plots_);
  timelineDock_ = dock(window, tr("Timeline"), "TimelineDock", timeline_);
  cloudsDock_ = dock(window, tr("Point Clouds"), "CloudsDock", scrollable(clouds_));
  setDockTitles(cloudsDock_, tr("Clouds", "dock tab"), tr("Point Clouds"));
  timelineDock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable);
  window->addDockWidget(Qt::RightDockWidgetArea, planningDock_);
  window->addDockWidget(Qt::RightDockWidgetArea, comparisonDock_);
  window->addDockWidget(Qt::RightDockWidgetArea, cloudsDock_);
  window->tabifyDockWidget(planningDock_, comparisonDock_);
  window->tabifyDockWidget(comparisonDock_, cloudsDock_);
  window->addDockWidget(Qt::BottomDockWidgetArea, timelineDock_, Qt::Vertical);
  window->addDockWidget(Qt::BottomDockWidgetArea, plotsDock_, Qt::Vertical);
  planningDock_->raise();

  connect(planning_, &PlanningPanel::pathPlanned, this, &FlowDocks::showPath);
  connect(planning_, &PlanningPanel::exportRequested, this, &FlowDocks::openExportDialog);
  connect(planning_, &PlanningPanel::compareRequested, this, [this] {
    comparisonDock_->show();
    comparisonDock_->raise();
  });
  connect(timeline_, &TimelinePanel::timeChanged, this, [this](double t) {
    trail_->setTime(t);
    plots_->setTime(t);
    viewport_->requestRender();
  });
  connect(clouds_, &CloudPanel::changed, viewport_, &Viewport::requestRender);
  // level of detail: big clouds thin out while the camera moves (the view repaints on the stop)
  connect(viewport_, &Viewport::cameraMovingChanged, this, [this](bool moving) { cloudLayer_->setLowDetail(moving); });
  connect(clouds_, &CloudPanel::problem, this, [this](const QString& m) { window_->statusBar()->showMessage(m, 10000); });
  connect(document_, &CellDocument::modelReset, this, [this] { showPath(nullptr); });
}

FlowDocks::~FlowDocks() = default;

void FlowDocks::arrange(QDockWidget* tabWith, QDockWidget* besidePlots) {
  if (tabWith != nullptr) {
    window_->tabifyDockWidget(tabWith, planningDock_);
    window_->tabifyDockWidget(planningDock_, comparisonDock_);
    window_->tabifyDockWidget(comparisonDock_, cloudsDock_);
  }
  if (besidePlots != nullptr) window_->splitDockWidget(plotsDock_, besidePlots, Qt::Horizontal);
  window_->resizeDocks({timelineDock_, plotsDock_}, {50, 240}, Qt::Vertical);
  planningDock_->raise();
}

void FlowDocks::followDisplayedJoints(CellScene* scene) {
  connect(document_, &CellDocument::displayedJointsChanged, this, [this, scene] {
    if (scene->robot() != nullptr) scene->robot()->setConfiguration(document_->displayedJoints());
    viewport_->requestRender();
  });
}

void FlowDocks::showPath(const std::shared_ptr<const PlannedPath>& path) {
  shown_ = path;
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> t;
  std::vector<bool> failing, arcOn;
  if (path && path->hasTrajectory()) {
    pts = path->tcpWorld;
    for (const auto& p : path->trajectory().points) {
      t.push_back(p.t);
      bool bad = false;
      for (const auto& s : path->spans) bad = bad || (p.t >= s.t0 && p.t <= s.t1);
      failing.push_back(bad);
      arcOn.push_back(path->arcAt(p.t) != nullptr);
    }
  }
  trail_->setPath(pts, t, failing, arcOn);
  plots_->setPath(path);
  timeline_->setPath(path);
  viewport_->requestRender();
  if (path && path->weld) {
    window_->statusBar()->showMessage(path->passed() ? tr("Weld program planned: %1").arg(checkVerdictText(*path))
                                                     : tr("Weld program: %1").arg(path->weld->message.empty()
                                                                                      ? checkVerdictText(*path)
                                                                                      : QString::fromStdString(path->weld->message)),
                                      10000);
  } else if (path) {
    window_->statusBar()->showMessage(path->passed() ? tr("Planned: %1").arg(planOutcomeText(*path))
                                                     : tr("Planning: %1").arg(planOutcomeText(*path)),
                                      10000);
  }
}

void FlowDocks::openExportDialog() {
  const auto path = shown_ && shown_->hasTrajectory() ? shown_ : planning_->path();
  if (!path || !path->hasTrajectory()) {
    window_->statusBar()->showMessage(tr("Plan a trajectory first (Planning panel)"), 8000);
    return;
  }
  ExportDialog dialog(path, window_);
  dialog.exec();
}

void FlowDocks::addMenus(QMenu* viewMenu) {
  QMenu* menu = window_->menuBar()->addMenu(tr("&Planning"));
  planningMenu_ = menu;
  QAction* one = menu->addAction(tr("Plan &Transition"), planning_, &PlanningPanel::planTransition);
  one->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  one->setToolTip(tr("Plan the transition chosen in the Planning panel"));
  QAction* all = menu->addAction(tr("Plan &Sequence"), planning_, &PlanningPanel::planSequence);
  all->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_P));
  all->setToolTip(tr("Plan the transitions home → goal 1 → … across every weld section (no welds)"));
  QAction* cancel = menu->addAction(tr("&Cancel Planning"), planning_, &PlanningPanel::cancel);
  cancel->setToolTip(tr("Stop the planning that is running"));
  menu->addSeparator();
  QAction* play = menu->addAction(tr("&Play / Pause"), timeline_, &TimelinePanel::togglePlay);
  play->setShortcut(QKeySequence(Qt::Key_Space));
  play->setToolTip(tr("Play the planned trajectory in the view"));
  QAction* rewind = menu->addAction(tr("&Rewind"), timeline_, [this] { timeline_->setTime(0.0); });
  rewind->setShortcut(QKeySequence(Qt::Key_Home));
  menu->addSeparator();
  QAction* exp = menu->addAction(tr("&Export…"), this, &FlowDocks::openExportDialog);
  exp->setObjectName("exportAction");
  exp->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  exp->setToolTip(tr("Write what the timeline plays (the weld program, a sequence or a transition) as RAPID, CSV or JSON"));
  QAction* compare = menu->addAction(tr("Compare &Planners…"), this, [this] {
    comparisonDock_->show();
    comparisonDock_->raise();
  });
  compare->setToolTip(tr("The planner comparison study"));
  menu->addSeparator();
  QAction* load = menu->addAction(tr("&Load Point Cloud…"), clouds_, &CloudPanel::loadWithDialog);
  load->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  QAction* capture = menu->addAction(tr("Capture from &Sensors"), clouds_, &CloudPanel::capture);
  capture->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
  capture->setToolTip(tr("Capture a cloud from each virtual sensor of the cell"));

  if (viewMenu == nullptr) return;
  viewMenu->addSeparator();
  QAction* trail = viewMenu->addAction(tr("TCP &Trail"));
  trail->setCheckable(true);
  trail->setChecked(true);
  trail->setToolTip(tr("Show the planned TCP path in the view"));
  connect(trail, &QAction::toggled, this, [this](bool on) {
    trail_->setVisible(on);
    viewport_->requestRender();
  });
  QAction* dark = viewMenu->addAction(tr("&Dark Palette"));
  dark->setObjectName("darkPalette");
  dark->setCheckable(true);
  dark->setChecked(darkPaletteSetting());
  dark->setToolTip(tr("Dark colours for the whole application (kept between runs)"));
  connect(dark, &QAction::toggled, this, [](bool on) { setDarkPaletteSetting(on); });
}

}  // namespace weldcell::widgets
