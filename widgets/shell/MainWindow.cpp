#include "widgets/shell/MainWindow.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>
#include <QUndoView>

#include "widgets/clouds/CloudPanel.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/flow/FlowDocks.hpp"
#include "widgets/flow/WeldDocks.hpp"
#include "widgets/goals/GoalsPanel.hpp"
#include "widgets/properties/PropertiesPanel.hpp"
#include "widgets/registration/RegistrationPanel.hpp"
#include "widgets/scene/CellScene.hpp"
#include "widgets/shell/AboutDialog.hpp"
#include "widgets/shell/AutosaveController.hpp"
#include "widgets/shell/DockTitles.hpp"
#include "widgets/shell/FileImport.hpp"
#include "widgets/shell/LogDock.hpp"
#include "widgets/shell/ProjectOpener.hpp"
#include "widgets/shell/SceneTreeDock.hpp"
#include "widgets/tasks/BlockingTask.hpp"
#include "widgets/viewport/Viewport.hpp"

namespace weldcell::widgets {
namespace {

constexpr int kMaxRecent = 8;

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      viewport_(new Viewport(this)),
      scene_(std::make_unique<CellScene>(viewport_->renderer())),
      document_(new CellDocument(this)) {
  setObjectName("MainWindow");
  connect(document_, &CellDocument::modelReset, this, [this] {
    showModel();
    viewport_->setStandardView(Viewport::StandardView::Iso);
  });
  connect(document_, &CellDocument::modelChanged, this, &MainWindow::showModel);
  connect(document_, &CellDocument::displayedJointsChanged, this, [this] {
    scene_->setConfiguration(document_->displayedJoints());
    viewport_->requestRender();
  });
  connect(document_, &CellDocument::dirtyChanged, this, &MainWindow::updateTitle);
  connect(document_, &CellDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(document_, &CellDocument::editRejected, this, [this](const QString& reason) {
    showError(tr("Edit refused"), reason, true);
  });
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

  // autosave to the recovery file while there are unsaved edits
  autosave_ = new AutosaveController([this] { return document_->isDirty(); },
                                     [this]() -> std::optional<project::Cell> {
                                       const auto model = document_->model();
                                       if (!model) return std::nullopt;
                                       return model->cell;
                                     },
                                     this);
  connect(autosave_, &AutosaveController::autosaveFailed, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });

  QSettings settings;
  resize(1400, 900);
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  updateTitle();
}

MainWindow::~MainWindow() { scene_.reset(); }

QUndoStack* MainWindow::undoStack() const { return document_->undoStack(); }
QString MainWindow::projectPath() const { return document_->filePath(); }
std::shared_ptr<const project::CellModel> MainWindow::cellModel() const { return document_->model(); }

void MainWindow::showModel() {
  scene_->show(document_->model());
  scene_->setConfiguration(document_->displayedJoints());
  sceneDock_->setModel(document_->model());
  sceneDock_->setCurrentObject(document_->selection()->current());
  scene_->setHighlighted(document_->selection()->current());
  viewport_->requestRender();
}

void MainWindow::createDocks() {
  setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
  sceneDock_ = new SceneTreeDock(this);
  auto* scene = sceneDock_;
  connect(sceneDock_, &SceneTreeDock::groupVisibilityChanged, this, [this](const QString& group, bool visible) {
    scene_->setGroupVisible(group.toStdString(), visible);
    viewport_->requestRender();
  });
  auto* props = new QDockWidget(tr("Properties"), this);
  props->setObjectName("PropertiesDock");
  props->setWidget(new PropertiesPanel(document_, props));
  connect(sceneDock_, &SceneTreeDock::objectSelected, document_->selection(), &CellSelection::setCurrent);
  connect(document_->selection(), &CellSelection::changed, this, [this](const ObjectRef& ref) {
    sceneDock_->setCurrentObject(ref);
    scene_->setHighlighted(ref);
    viewport_->requestRender();
  });
  connect(viewport_, &Viewport::clicked, this, [this](int x, int y) { document_->selection()->setCurrent(scene_->pick(x, y)); });
  // level of detail: big meshes drawn decimated while the camera moves (as clouds: FlowDocks)
  connect(viewport_, &Viewport::cameraMovingChanged, this, [this](bool moving) { scene_->setLowDetail(moving); });
  auto* reg = new QDockWidget(this);
  reg->setObjectName("RegistrationDock");
  setDockTitles(reg, tr("Register", "dock tab"), tr("Registration"));
  auto* regPanel = new RegistrationPanel(document_, viewport_, reg);
  reg->setWidget(regPanel);  // the panel scrolls its forms and keeps its action bar in view
  connect(regPanel, &RegistrationPanel::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  auto* goals = new QDockWidget(this);
  goals->setObjectName("GoalsDock");
  setDockTitles(goals, tr("Goals"), tr("Goals"));
  auto* goalsPanel = new GoalsPanel(document_, scene_.get(), viewport_, goals);
  goals->setWidget(goalsPanel);
  connect(goalsPanel, &GoalsPanel::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  flow_ = new FlowDocks(this, document_, viewport_);  // planning, comparison, clouds, timeline, plots, export
  weld_ = new WeldDocks(this, document_, viewport_, flow_);  // program tree, optimisation map, weld paths
  logDock_ = new LogDock(this);
  addDockWidget(Qt::LeftDockWidgetArea, scene);
  addDockWidget(Qt::LeftDockWidgetArea, props);
  addDockWidget(Qt::RightDockWidgetArea, reg);
  addDockWidget(Qt::RightDockWidgetArea, goals);
  tabifyDockWidget(reg, goals);
  goals->raise();
  addDockWidget(Qt::BottomDockWidgetArea, logDock_);
  auto* history = new QDockWidget(tr("Undo History"), this);
  history->setObjectName("UndoHistoryDock");
  auto* undoView = new QUndoView(document_->undoStack(), history);
  undoView->setEmptyLabel(tr("<opened>"));
  history->setWidget(undoView);
  addDockWidget(Qt::BottomDockWidgetArea, history);
  tabifyDockWidget(logDock_, history);
  logDock_->raise();
  flow_->arrange(goals, logDock_);
  weld_->arrange(flow_->planningDock(), logDock_);
  resizeDocks({scene, reg}, {280, 320}, Qt::Horizontal);
  updateDockTabToolTips(this);
  resizeDocks({logDock_}, {140}, Qt::Vertical);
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
  QAction* save = file->addAction(tr("&Save"), this, &MainWindow::saveProject);
  save->setShortcut(QKeySequence::Save);
  save->setToolTip(tr("Save the project (atomically; the previous file is kept as .bak)"));
  QAction* saveAs = file->addAction(tr("Save &As…"), this, &MainWindow::saveProjectAs);
  saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_S));
  QAction* import = file->addAction(tr("&Import…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import"), QString(), importFilter());
    if (!path.isEmpty()) importFile(path);
  });
  import->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  import->setToolTip(tr("Import a mesh as the workpiece or a fixture, or a point cloud"));
  for (QAction* a : {save, saveAs}) {
    a->setEnabled(false);
    connect(document_, &CellDocument::modelReset, a, [this, a] { a->setEnabled(document_->model() != nullptr); });
  }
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
  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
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
  weld_->addMenus(flow_->planningMenu(), viewMenu_);

  // Help
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About WeldCell"), this, [this] { showAboutDialog(this); });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

bool MainWindow::openProject(const QString& path, bool quiet) {
  if (!quiet && !maybeSave()) return false;
  const auto recovered = quiet ? std::nullopt : AutosaveController::offerRecovery(this, path);
  const ProjectOpenResult r =
      recovered ? openRecoveredProject(*recovered)
                : runBlocking<ProjectOpenResult>(this, tr("Opening %1").arg(QFileInfo(path).fileName()), quiet,
                                                 [path](const Progress& progress) { return openProjectFile(path, progress); });
  if (!r.ok()) {
    showError(tr("Cannot open project"), r.message, quiet);
    return false;
  }
  document_->reset(r.model, path);
  // recovered edits are unsaved edits: one undo step, the document dirty
  if (recovered) document_->applyCellEdit(tr("Recover autosaved changes"), r.model->cell);
  autosave_->setProjectPath(document_->filePath());
  addRecentFile(document_->filePath());
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

bool MainWindow::saveProject() {
  if (!document_->model()) return false;
  if (document_->filePath().isEmpty()) return saveProjectAs();
  QString error;
  if (!document_->save(&error)) {
    showError(tr("Cannot save project"), error, false);
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 5000);
  return true;
}

bool MainWindow::saveProjectAs() {
  if (!document_->model()) return false;
  QString path = QFileDialog::getSaveFileName(this, tr("Save project as"), document_->filePath(),
                                              tr("WeldCell projects (*.wcell)"));
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += ".wcell";
  QString error;
  if (!document_->saveAs(path, &error)) {
    showError(tr("Cannot save project"), error, false);
    return false;
  }
  addRecentFile(document_->filePath());
  statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 5000);
  return true;
}

bool MainWindow::maybeSave() {
  if (!document_->isDirty()) return true;
  const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                           tr("The cell has unsaved changes. Save them?"),
                                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return saveProject();
  return answer == QMessageBox::Discard;
}

bool MainWindow::importFile(const QString& path, const QString& as) {
  const ImportKind kind = importKindOf(path);
  if (kind == ImportKind::Project) return openProject(path, !as.isEmpty());
  if (kind == ImportKind::Unknown) {
    showError(tr("Cannot import"), tr("%1: not a project, part (STEP, STL, OBJ, PLY, DAE) or cloud (PCD, PLY)").arg(path), !as.isEmpty());
    return false;
  }
  const QString role = kind == ImportKind::Cloud ? QString("cloud") : askImportRole(this, path, kind, as);
  if (role.isEmpty()) return false;
  if (role == "cloud") {
    QString error;
    if (!flow_->clouds()->loadFile(path, &error)) {
      showError(tr("Cannot load cloud"), error, !as.isEmpty());
      return false;
    }
    emit cloudDropped(path);
    statusBar()->showMessage(tr("Point cloud %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
  }
  QString error;
  if (!importMesh(document_, path, role, &error, this, !as.isEmpty())) {
    showError(tr("Cannot import"), error, !as.isEmpty());
    return false;
  }
  statusBar()->showMessage(tr("Imported %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  for (const QUrl& url : e->mimeData()->urls())
    if (url.isLocalFile() && importKindOf(url.toLocalFile()) != ImportKind::Unknown) {
      e->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* e) {
  const QList<QUrl> urls = e->mimeData()->urls();
  e->acceptProposedAction();
  for (const QUrl& url : urls)
    if (url.isLocalFile()) importFile(url.toLocalFile());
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

QPixmap MainWindow::grabWindow() {
  QPixmap shot = grab();
  const QImage view = viewport_->grabFramebuffer();
  if (!view.isNull() && viewport_->isVisible()) {
    QPainter painter(&shot);
    painter.drawImage(QRect(viewport_->mapTo(this, QPoint(0, 0)), viewport_->size()), view);
  }
  return shot;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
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
  const QString path = document_->filePath();
  const QString name = path.isEmpty() ? (document_->model() ? tr("Untitled") : tr("No project")) : QFileInfo(path).fileName();
  setWindowTitle(tr("%1[*] — WeldCell").arg(name));
  setWindowModified(document_->isDirty());
}

void MainWindow::showError(const QString& title, const QString& message, bool quiet) {
  statusBar()->showMessage(message, 10000);
  logDock_->append("error", "gui", message);
  if (!quiet) QMessageBox::warning(this, title, message);
}

}  // namespace weldcell::widgets
