#pragma once
/// @file
/// @brief The planning-and-preview half of the main window, created in one place: the
/// planning, comparison and clouds docks, the timeline under the view, the plots, the TCP
/// trail and point clouds in the 3D view, the export dialog, and their menu actions.

#include <QObject>
#include <memory>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace weldcell::widgets {

class CellDocument;
class CellScene;
class CloudLayer;
class CloudPanel;
class ComparisonPanel;
class PlanningPanel;
class TimelinePanel;
class TrailLayer;
class TrajectoryPlotsPanel;
class Viewport;
struct PlannedPath;

class FlowDocks : public QObject {
  Q_OBJECT

 public:
  /// @brief Creates the docks (object names for saveState) and adds them to `window`.
  FlowDocks(QMainWindow* window, CellDocument* document, Viewport* viewport);
  ~FlowDocks() override;

  /// @brief Tabs the planning, comparison and clouds docks with `tabWith` (a right-hand dock)
  /// and puts the plots beside `besidePlots` (the log) under the timeline.
  void arrange(QDockWidget* tabWith, QDockWidget* besidePlots);
  /// @brief Adds the Planning menu and the View entries (dark palette, trail).
  void addMenus(QMenu* viewMenu);
  /// @brief Moves the robot of `scene` whenever the document's displayed joints change.
  void followDisplayedJoints(CellScene* scene);

  [[nodiscard]] PlanningPanel* planning() const { return planning_; }
  [[nodiscard]] TimelinePanel* timeline() const { return timeline_; }
  [[nodiscard]] TrajectoryPlotsPanel* plots() const { return plots_; }
  [[nodiscard]] ComparisonPanel* comparison() const { return comparison_; }
  [[nodiscard]] CloudPanel* clouds() const { return clouds_; }
  [[nodiscard]] TrailLayer* trail() const { return trail_.get(); }
  [[nodiscard]] CloudLayer* cloudLayer() const { return cloudLayer_.get(); }
  [[nodiscard]] QDockWidget* planningDock() const { return planningDock_; }
  [[nodiscard]] QDockWidget* plotsDock() const { return plotsDock_; }
  /// @brief The Planning menu (after addMenus), for the weld docks' entries.
  [[nodiscard]] QMenu* planningMenu() const { return planningMenu_; }

  /// @brief Opens the export dialog on the path shown last (a transition, a sequence or the weld program).
  void openExportDialog();
  /// @brief Plays `path` on the timeline, the trail and the plots (null: clears them).
  void showPath(const std::shared_ptr<const PlannedPath>& path);
  [[nodiscard]] std::shared_ptr<const PlannedPath> shownPath() const { return shown_; }

 private:

  QMainWindow* window_;
  CellDocument* document_;
  Viewport* viewport_;
  std::unique_ptr<TrailLayer> trail_;
  std::unique_ptr<CloudLayer> cloudLayer_;
  PlanningPanel* planning_;
  TimelinePanel* timeline_;
  TrajectoryPlotsPanel* plots_;
  ComparisonPanel* comparison_;
  CloudPanel* clouds_;
  QDockWidget* planningDock_ = nullptr;
  QDockWidget* comparisonDock_ = nullptr;
  QDockWidget* plotsDock_ = nullptr;
  QDockWidget* timelineDock_ = nullptr;
  QDockWidget* cloudsDock_ = nullptr;
  std::shared_ptr<const PlannedPath> shown_;
  QMenu* planningMenu_ = nullptr;
};

}  // namespace weldcell::widgets
