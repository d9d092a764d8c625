#pragma once
/// @file
/// @brief The main window: a shell that wires the viewport, docks, menus and status bar.
/// Feature logic lives in panels and controllers, never here.

#include <QMainWindow>
#include <QPixmap>
#include <QStringList>
#include <memory>

#include "project/CellModel.hpp"

class QLabel;
class QMenu;
class QUndoStack;

namespace weldcell::widgets {

class Viewport;
class AutosaveController;
class CellDocument;
class FlowDocks;
class WeldDocks;
class LogDock;
class SceneTreeDock;
class CellScene;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] Viewport* viewport() const { return viewport_; }
  [[nodiscard]] LogDock* logDock() const { return logDock_; }
  [[nodiscard]] CellDocument* document() const { return document_; }
  [[nodiscard]] AutosaveController* autosave() const { return autosave_; }
  /// @brief Planning, timeline, plots, comparison, clouds and export.
  [[nodiscard]] FlowDocks* flowDocks() const { return flow_; }
  [[nodiscard]] WeldDocks* weldDocks() const { return weld_; }
  [[nodiscard]] QUndoStack* undoStack() const;
  [[nodiscard]] QString projectPath() const;
  [[nodiscard]] std::shared_ptr<const project::CellModel> cellModel() const;
  [[nodiscard]] CellScene* scene() const { return scene_.get(); }
  [[nodiscard]] SceneTreeDock* sceneDock() const { return sceneDock_; }

  /// @brief Opens a project file, loading it off the GUI thread (progress dialog with Cancel
  /// unless `quiet`); on failure shows the reason (dialog unless `quiet`) and keeps what was
  /// open. Asks to save unsaved changes first (unless `quiet`). Returns whether it opened.
  bool openProject(const QString& path, bool quiet = false);
  /// @brief Saves to the project's file (Save As when it has none). Returns whether it saved.
  bool saveProject();
  bool saveProjectAs();
  /// @brief Opens, imports or routes a dropped file by its extension (.wcell: open; mesh: ask
  /// workpiece or fixture; .pcd: the cloud layer; .ply: ask). `as` skips the question and the
  /// error dialog (errors still go to the log and status bar): "workpiece", "fixture" or "cloud".
  bool importFile(const QString& path, const QString& as = {});

  /// @brief Saves the current view as a PNG.
  bool saveScreenshot(const QString& path);
  /// @brief The whole window as on screen, the 3D view in it (QWidget::grab alone leaves the
  /// view's native window out).
  [[nodiscard]] QPixmap grabWindow();

 signals:
  /// @brief A point cloud file was dropped or imported and is now in the cloud layer.
  void cloudDropped(const QString& path);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createDocks();
  void createActions();
  void updateRecentMenu();
  void addRecentFile(const QString& path);
  void updateTitle();
  void showError(const QString& title, const QString& message, bool quiet);
  /// @brief Unsaved changes: asks Save/Discard/Cancel; true when it may go on.
  bool maybeSave();
  void showModel();

  Viewport* viewport_ = nullptr;
  LogDock* logDock_ = nullptr;
  SceneTreeDock* sceneDock_ = nullptr;
  std::unique_ptr<CellScene> scene_;
  CellDocument* document_ = nullptr;
  AutosaveController* autosave_ = nullptr;
  FlowDocks* flow_ = nullptr;
  WeldDocks* weld_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
};

}  // namespace weldcell::widgets
