#pragma once
/// @file
/// @brief The main window: a shell that wires the viewport, docks, menus and status bar.
/// Feature logic lives in panels and controllers, never here.

#include <QMainWindow>
#include <QStringList>
#include <memory>

#include "project/CellModel.hpp"

class QLabel;
class QMenu;
class QUndoStack;

namespace weldcell::widgets {

class Viewport;
class LogDock;
class SceneTreeDock;
class CellScene;
class CellDocument;
class FlowDocks;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] Viewport* viewport() const { return viewport_; }
  [[nodiscard]] LogDock* logDock() const { return logDock_; }
  [[nodiscard]] QUndoStack* undoStack() const { return undoStack_; }
  [[nodiscard]] QString projectPath() const { return projectPath_; }
  [[nodiscard]] std::shared_ptr<const project::CellModel> cellModel() const { return model_; }
  [[nodiscard]] CellScene* scene() const { return scene_.get(); }
  [[nodiscard]] SceneTreeDock* sceneDock() const { return sceneDock_; }
  [[nodiscard]] CellDocument* document() const { return document_; }
  /// @brief Planning, timeline, plots, comparison, clouds and export.
  [[nodiscard]] FlowDocks* flowDocks() const { return flow_; }

  /// @brief Opens a project file; on failure shows the reason (dialog unless `quiet`) and
  /// keeps what was open. Returns whether it opened.
  bool openProject(const QString& path, bool quiet = false);
  /// @brief Saves the current view as a PNG.
  bool saveScreenshot(const QString& path);

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void createDocks();
  void createActions();
  void updateRecentMenu();
  void addRecentFile(const QString& path);
  void updateTitle();
  void showError(const QString& title, const QString& message, bool quiet);

  Viewport* viewport_ = nullptr;
  LogDock* logDock_ = nullptr;
  SceneTreeDock* sceneDock_ = nullptr;
  std::unique_ptr<CellScene> scene_;
  std::shared_ptr<const project::CellModel> model_;
  QUndoStack* undoStack_ = nullptr;
  CellDocument* document_ = nullptr;
  FlowDocks* flow_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QString projectPath_;
};

}  // namespace weldcell::widgets
