#include "shell/MainWindow.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include "document/CellDocument.hpp"
#include "flow/FlowDocks.hpp"
#include "shell/AboutDialog.hpp"
#include "shell/LogDock.hpp"
#include "scene/CellScene.hpp"
#include "shell/ProjectOpener.hpp"
#include "shell/SceneTreeDock.hpp"
#include "viewport/Viewport.hpp"

namespace weldcell::widgets {
namespace {

constexpr int kMaxRecent = 8;

QDockWidget* makePlaceholderDock(const QString& title, const QString& objectName, const QString& hint,
                                 QWidget* parent) {
  auto* dock = new QDockWidget(title, parent);
  dock->setObjectName(objectName);
  auto* label = new QLabel(hint, dock);
  label->setAlignment(Qt::AlignCenter);
  label->setWordWrap(true);
  label->setEnabled(false);
  label->setMargin(12);
  dock->setWidget(label);
  return dock;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      viewport_(new Viewport(this)),
      scene_(std::make_unique<CellScene>(viewport_->renderer())),
      undoStack_(new QUndoStack(this)),
      document_(new CellDocument(this)) {
  setObjectName("MainWindow");
  setCentralWidget(viewport_);
  setAcceptDrops(true);
  createDocks();
  createActions();

  fpsLabel_ = new QLabel(this);
  fpsLabel_->setMinimumWidth(90);
  statusBar()->addPermanentWidget(fpsLabel_);
  connect(viewport_, &Viewport::frameRendered, this, [this](double s) {
    fpsLabel_->setText(tr("%1 ms/frame").arg(s * 1e3, 0, 'f', 1));
  });
  connect(logDock_, &LogDock::problemReported, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  statusBar()->showMessage(tr("Ready"));

  QSettings settings;
  resize(1400, 900);
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  updateTitle();
}

MainWindow::~MainWindow() { scene_.reset(); }

void MainWindow::createDocks() {
  setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
  sceneDock_ = new SceneTreeDock(this);
  auto* scene = sceneDock_;
  connect(sceneDock_, &SceneTreeDock::groupVisibilityChanged, this, [this](const QString& group, bool visible) {
    scene_->setGroupVisible(group.toStdString(), visible);
    viewport_->update();
  });
  auto* props = makePlaceholderDock(tr("Properties"), "PropertiesDock", tr("Select an object to edit it."), this);
  auto* reg = makePlaceholderDock(tr("Registration"), "RegistrationDock", tr("Real-to-virtual mapping."), this);
  auto* goals = makePlaceholderDock(tr("Goals"), "GoalsDock", tr("Torch goals and their IK solutions."), this);
  flow_ = new FlowDocks(this, document_, viewport_);
  flow_->followDisplayedJoints(scene_.get());
  logDock_ = new LogDock(this);
  addDockWidget(Qt::LeftDockWidgetArea, scene);
  addDockWidget(Qt::LeftDockWidgetArea, props);
  addDockWidget(Qt::RightDockWidgetArea, reg);
  addDockWidget(Qt::RightDockWidgetArea, goals);
  tabifyDockWidget(reg, goals);
  addDockWidget(Qt::BottomDockWidgetArea, logDock_);
  flow_->arrange(goals, logDock_);
  resizeDocks({scene, reg}, {280, 320}, Qt::Horizontal);
}

void MainWindow::createActions() {
  // File
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open Project…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open WeldCell project"), QString(),
                                                      tr("WeldCell projects (*.wcell);;All files (*)"));
    if (!path.isEmpty()) openProject(path);
  });
  open->setShortcut(QKeySequence::Open);
  open->setToolTip(tr("Open a .wcell project file"));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  updateRecentMenu();
  file->addSeparator();
  QAction* shot = file->addAction(tr("Save &Screenshot…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "weldcell.png", tr("PNG images (*.png)"));
    if (!path.isEmpty()) saveScreenshot(path);
  });
  shot->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  // Edit
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  // View
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  struct ViewEntry {
    QString name;
    Viewport::StandardView view;
    QKeySequence key;
  };
  const ViewEntry views[] = {{tr("&Front"), Viewport::StandardView::Front, QKeySequence(Qt::Key_1)},
                             {tr("&Right"), Viewport::StandardView::Right, QKeySequence(Qt::Key_3)},
                             {tr("&Top"), Viewport::StandardView::Top, QKeySequence(Qt::Key_7)},
                             {tr("&Isometric"), Viewport::StandardView::Iso, QKeySequence(Qt::Key_0)}};
  for (const auto& v : views) {
    QAction* a = viewMenu_->addAction(v.name, this, [this, view = v.view] { viewport_->setStandardView(view); });
    a->setShortcut(v.key);
  }
  QAction* fit = viewMenu_->addAction(tr("Fit to &View"), this, [this] { viewport_->fitToView(); });
  fit->setShortcut(QKeySequence(Qt::Key_F));
  viewMenu_->addSeparator();
  QAction* grid = viewMenu_->addAction(tr("&Grid"));
  grid->setCheckable(true);
  grid->setChecked(true);
  connect(grid, &QAction::toggled, viewport_, &Viewport::setGridVisible);
  QAction* axes = viewMenu_->addAction(tr("&Axes"));
  axes->setCheckable(true);
  axes->setChecked(true);
  connect(axes, &QAction::toggled, viewport_, &Viewport::setAxesVisible);
  viewMenu_->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) viewMenu_->addAction(dock->toggleViewAction());
  flow_->addMenus(viewMenu_);

  // Help
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About WeldCell"), this, [this] { showAboutDialog(this); });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

bool MainWindow::openProject(const QString& path, bool quiet) {
  const ProjectOpenResult r = openProjectFile(path);
  if (!r.ok()) {
    showError(tr("Cannot open project"), r.message, quiet);
    return false;
  }
  model_ = r.model;
  scene_->show(model_);
  document_->reset(model_, QFileInfo(path).absoluteFilePath());
  sceneDock_->setModel(model_);
  viewport_->setStandardView(Viewport::StandardView::Iso);
  projectPath_ = QFileInfo(path).absoluteFilePath();
  addRecentFile(projectPath_);
  updateTitle();
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

bool MainWindow::saveScreenshot(const QString& path) {
  const QImage image = viewport_->grabFramebuffer();
  if (image.isNull() || !image.save(path, "PNG")) {
    showError(tr("Cannot save screenshot"), tr("%1: the image could not be written").arg(path), false);
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  e->accept();
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue("recentFiles", recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& p : recent)
    recentMenu_->addAction(QFileInfo(p).fileName(), this, [this, p] { openProject(p); })->setToolTip(p);
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle() {
  const QString name = projectPath_.isEmpty() ? tr("No project") : QFileInfo(projectPath_).fileName();
  setWindowTitle(tr("%1 — WeldCell").arg(name));
}

void MainWindow::showError(const QString& title, const QString& message, bool quiet) {
  statusBar()->showMessage(message, 10000);
  logDock_->append("error", "gui", message);
  if (!quiet) QMessageBox::warning(this, title, message);
}

}  // namespace weldcell::widgets
