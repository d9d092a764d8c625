#pragma once
/// @file
/// @brief The planner comparison study (paper Figs. 5 and 7; core ComparisonStudy): planners x
/// the cell's transitions x trials off the GUI thread with progress and Cancel; a summary
/// table (median [p25, p75] per planner) and box plots of the chosen metric.

#include <QWidget>
#include <memory>

#include "planning/ComparisonStudy.hpp"
#include "project/CellModel.hpp"
#include "widgets/QtWidgetsFwd.hpp"

namespace weldcell::widgets {

class BackgroundTask;
class BoxPlotWidget;
class CellDocument;

/// @brief What a comparison run gives: the core's result, or why it could not start.
struct ComparisonOutcome {
  planning::ComparisonResult result;
  std::string error;
  bool cancelled = false;
  int transitions = 0;
};

/// @brief The study on a cell snapshot: collision world, the transitions home -> a -> ...
/// (project::comparisonTransitions), runComparison. Qt-free; runs on the worker thread.
[[nodiscard]] ComparisonOutcome runComparisonJob(const std::shared_ptr<const project::CellModel>& model,
                                                 planning::ComparisonSpec spec, const Progress& progress);

class ComparisonPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ComparisonPanel(CellDocument* document, QWidget* parent = nullptr);

  /// @brief The spec the controls describe (transitions are filled in by the job).
  [[nodiscard]] planning::ComparisonSpec spec() const;
  bool run();
  void cancel();
  [[nodiscard]] BackgroundTask* task() const { return task_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] BoxPlotWidget* plot() const { return plot_; }
  [[nodiscard]] const ComparisonOutcome& outcome() const { return outcome_; }
  void setTrials(int n);
  void setTimeLimit(double seconds);
  void setPlanners(const std::vector<planning::PlannerType>& planners);

 private:
  void showOutcome();
  void updatePlot();
  void setRunning(bool running);

  CellDocument* document_;
  BackgroundTask* task_;
  ComparisonOutcome outcome_;
  std::vector<QCheckBox*> planners_;
  QSpinBox* trials_;
  QDoubleSpinBox* time_;
  QSpinBox* seed_;
  QComboBox* objective_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  QComboBox* metric_;
  BoxPlotWidget* plot_;
};

}  // namespace weldcell::widgets
