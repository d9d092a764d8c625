#pragma once
/// @file
/// @brief The planning panel: planner, objective, time limit and seed; plan one transition
/// (from home or a goal to a goal) or the whole sequence home -> goal 1 -> ... off the GUI
/// thread with progress and Cancel; per-transition status, planning time, IC values and
/// duration in a table; the dense check's verdict.

#include <QWidget>
#include <memory>

#include "widgets/QtWidgetsFwd.hpp"
#include "widgets/planning/PlanJob.hpp"

namespace weldcell::widgets {

class BackgroundTask;
class CellDocument;

class PlanningPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlanningPanel(CellDocument* document, QWidget* parent = nullptr);
  ~PlanningPanel() override;

  /// @brief The last planned path (null before the first plan).
  [[nodiscard]] std::shared_ptr<const PlannedPath> path() const { return path_; }
  [[nodiscard]] BackgroundTask* task() const { return task_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  /// @brief The request the controls describe (with the cell's other planner settings).
  [[nodiscard]] planning::PlanRequest request() const;

  /// @brief Plans the transition chosen in From/To; false when one is running or no cell.
  bool planTransition();
  /// @brief Plans home -> goal 1 -> ... (-> home when "return home" is ticked).
  bool planSequence();
  void cancel();

 signals:
  void pathPlanned(std::shared_ptr<const PlannedPath> path);
  void exportRequested();
  void compareRequested();

 private:
  void rebuildStops();
  void loadDefaults();
  bool start(PlanJobSpec spec);
  void setRunning(bool running);
  void showPath(std::shared_ptr<const PlannedPath> path);

  CellDocument* document_;
  BackgroundTask* task_;
  std::shared_ptr<const PlannedPath> path_;
  QComboBox* planner_ = nullptr;
  QComboBox* objective_ = nullptr;
  QDoubleSpinBox* time_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QComboBox* from_ = nullptr;
  QComboBox* to_ = nullptr;
  QCheckBox* returnHome_ = nullptr;
  QPushButton* planOne_ = nullptr;
  QPushButton* planAll_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stage_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* verdict_ = nullptr;
};

}  // namespace weldcell::widgets
