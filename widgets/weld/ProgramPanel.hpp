#pragma once
/// @file
/// @brief The program tree: the weld sections in program order with their passes — drag (or
/// Move Up/Down) to reorder, untick to leave a section out, double-click to select it in the
/// view and the map — each row's status, weld length, weld time and the transition time into
/// it; Plan Program with progress and Cancel; the paths' colouring (feasibility or AWS zone).

#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "widgets/QtWidgetsFwd.hpp"

class QTreeWidget;
class QTreeWidgetItem;

namespace weldcell::widgets {

class WeldWorkbench;
struct PlannedPath;

class ProgramPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column { Name, Status, WeldLength, WeldTime, TransitionTime };

  explicit ProgramPanel(WeldWorkbench* workbench, QWidget* parent = nullptr);

  [[nodiscard]] QTreeWidget* tree() const { return tree_; }
  [[nodiscard]] QPushButton* planButton() const { return plan_; }
  [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }
  [[nodiscard]] QComboBox* colouringBox() const { return colouring_; }
  [[nodiscard]] QLabel* summary() const { return summary_; }
  /// @brief The section ids in the tree's order (ticked or not).
  [[nodiscard]] std::vector<std::string> order() const;
  /// @brief Moves the selected section one row up (-1) or down (+1): one undo step.
  void moveSelected(int by);
  /// @brief Applies the tree's order and ticks to the cell (after a drop): one undo step.
  void applyTree();

 signals:
  /// @brief The paths' colouring changed: 0 feasibility, 1 AWS zone.
  void colouringChanged(int mode);

 private:
  void rebuild();
  void updateStatus();
  void onProgram(const std::shared_ptr<const PlannedPath>& path);

  WeldWorkbench* workbench_;
  QTreeWidget* tree_;
  QPushButton* plan_;
  QPushButton* cancel_;
  QPushButton* up_;
  QPushButton* down_;
  QProgressBar* progress_;
  QComboBox* colouring_;
  QLabel* summary_;
  bool rebuilding_ = false;
};

}  // namespace weldcell::widgets
