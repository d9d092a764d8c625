#include "widgets/flow/WeldDocks.hpp"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QStatusBar>

#include "widgets/flow/FlowDocks.hpp"
#include "widgets/planning/PlanStatusText.hpp"
#include "widgets/scene/WeldPathLayer.hpp"
#include "widgets/shell/DockTitles.hpp"
#include "widgets/viewport/Viewport.hpp"
#include "widgets/weld/ProgramPanel.hpp"
#include "widgets/weld/RotationMapPanel.hpp"
#include "widgets/weld/WeldJobs.hpp"
#include "widgets/weld/WeldWorkbench.hpp"

namespace weldcell::widgets {

WeldDocks::WeldDocks(QMainWindow* window, CellDocument* document, Viewport* viewport, FlowDocks* flow)
    : QObject(window),
      window_(window),
      viewport_(viewport),
      flow_(flow),
      workbench_(new WeldWorkbench(document, this)),
      paths_(std::make_unique<WeldPathLayer>(viewport->renderer())),
      program_(new ProgramPanel(workbench_, window)),
      map_(new RotationMapPanel(workbench_, window)),
      programDock_(new QDockWidget(tr("Program"), window)),
      mapDock_(new QDockWidget(tr("Optimisation Map"), window)) {
  programDock_->setObjectName("ProgramDock");
  programDock_->setWidget(program_);
  setDockTitles(programDock_, tr("Program", "dock tab"), tr("Weld Program"));
  mapDock_->setObjectName("RotationMapDock");
  mapDock_->setWidget(map_);
  setDockTitles(mapDock_, tr("Map", "dock tab"), tr("Optimisation Map"));
  window->addDockWidget(Qt::RightDockWidgetArea, programDock_);
  window->addDockWidget(Qt::BottomDockWidgetArea, mapDock_);

  const auto status = [this](const QString& m) { window_->statusBar()->showMessage(m, 10000); };
  connect(workbench_, &WeldWorkbench::statusMessage, this, status);
  connect(map_, &RotationMapPanel::statusMessage, this, status);
  connect(workbench_, &WeldWorkbench::previewChanged, this, [this] {
    paths_->setPreview(workbench_->preview());
    paths_->setTorch({}, 0, -1);
    viewport_->requestRender();
  });
  connect(workbench_, &WeldWorkbench::sectionChanged, this, [this] {
    paths_->setSelectedSection(workbench_->section());
    viewport_->requestRender();
    if (!workbench_->section().empty()) {
      mapDock_->show();
      mapDock_->raise();
    }
  });
  connect(program_, &ProgramPanel::colouringChanged, this, [this](int mode) {
    paths_->setColouring(mode == 1 ? WeldPathLayer::Colouring::Zone : WeldPathLayer::Colouring::Feasibility);
    viewport_->requestRender();
  });
  connect(map_, &RotationMapPanel::torchAt, this, [this](const QString& id, int pass, int point) {
    paths_->setTorch(id.toStdString(), pass, point);
    viewport_->requestRender();
  });
  connect(workbench_, &WeldWorkbench::programPlanned, this, [this](const std::shared_ptr<const PlannedPath>& path) {
    flow_->showPath(path);
    if (path && !path->hasTrajectory())
      window_->statusBar()->showMessage(tr("Weld program not planned: %1").arg(QString::fromStdString(path->result.message)), 15000);
  });
}

WeldDocks::~WeldDocks() = default;

void WeldDocks::arrange(QDockWidget* tabWith, QDockWidget* mapWith) {
  if (tabWith != nullptr) window_->tabifyDockWidget(tabWith, programDock_);
  // beside the plots, as a tab of the log's group (a tab bar of its own would take the view's height)
  if (mapWith != nullptr) window_->tabifyDockWidget(mapWith, mapDock_);
  if (mapWith != nullptr) mapWith->raise();
}

void WeldDocks::addMenus(QMenu* planning, QMenu* view) {
  if (planning != nullptr) {
    planning->addSeparator();
    QAction* plan = planning->addAction(tr("Plan &Program"), workbench_, &WeldWorkbench::planProgram);
    plan->setObjectName("planProgramAction");
    plan->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
    plan->setToolTip(tr("Plan the whole weld program: every ticked section welded, the transitions between, timed and checked"));
    QAction* cancel = planning->addAction(tr("Cancel Program &Planning"), workbench_, &WeldWorkbench::cancelProgram);
    cancel->setToolTip(tr("Stop the weld program's planning"));
  }
  if (view != nullptr) {
    QAction* paths = view->addAction(tr("&Weld Paths"));
    paths->setCheckable(true);
    paths->setChecked(true);
    paths->setToolTip(tr("Show the weld paths on the seams"));
    connect(paths, &QAction::toggled, this, [this](bool on) {
      paths_->setVisible(on);
      viewport_->requestRender();
    });
  }
}

}  // namespace weldcell::widgets
