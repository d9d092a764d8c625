#pragma once
/// @file
/// @brief The optimisation-map dock: the current section pass's map (RotationMapWidget) with
/// its rotation curve. Dragging a control point follows the curve on the map live — the
/// chosen rotations and the robot in the view move with it; a curve the map cannot weld is
/// refused with the reason in the status bar and the point goes back. Releasing stores the
/// curve (one undo step, saved in the project); Optimise restores the optimiser's curve.

#include <QWidget>

#include "weld/CurveFollowing.hpp"
#include "widgets/QtWidgetsFwd.hpp"

namespace weldcell::widgets {

class RotationMapWidget;
class WeldWorkbench;

class RotationMapPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RotationMapPanel(WeldWorkbench* workbench, QWidget* parent = nullptr);

  [[nodiscard]] RotationMapWidget* map() const { return map_; }
  [[nodiscard]] QComboBox* sectionBox() const { return section_; }
  [[nodiscard]] QPushButton* optimiseButton() const { return optimise_; }

  /// @brief What a drag at `curve` would do (the widget's signal; public for tests).
  void onDragged(const weld::RotationCurve& curve, int point);
  /// @brief A finished gesture: store `curve` or refuse it.
  void onEdited(const weld::RotationCurve& curve);

 signals:
  /// @brief Show the torch at point `point` of the shown pass (-1: hide).
  void torchAt(const QString& section, int pass, int point);
  void statusMessage(const QString& text);

 private:
  void refresh();
  void showPoint(int point);

  WeldWorkbench* workbench_;
  QComboBox* section_;
  RotationMapWidget* map_;
  QPushButton* optimise_;
  QLabel* hint_;
  weld::RotationCurve accepted_;  ///< the last curve the map could weld (what a refused drag returns to)
  bool acceptedIsOperator_ = false;
};

}  // namespace weldcell::widgets
