#pragma once
/// @file
/// @brief Joint sliders (jog) with each joint's limits shown; they drive and follow the
/// document's displayed joints. Not undoable: jogging moves the view, not the cell.

#include <QWidget>
#include <vector>

#include "widgets/QtWidgetsFwd.hpp"

class QGridLayout;

namespace weldcell::widgets {

class CellDocument;

class JogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit JogPanel(CellDocument* doc, QWidget* parent = nullptr);
  [[nodiscard]] int jointCount() const { return static_cast<int>(rows_.size()); }
  [[nodiscard]] QSlider* slider(int joint) const;
  [[nodiscard]] QDoubleSpinBox* spinBox(int joint) const;
  /// @brief The TCP readout ("x, y, z mm").
  [[nodiscard]] QString tcpText() const;

 private:
  void rebuild();
  void follow();
  void setJoint(int joint, double rad);

  struct Row {
    QLabel* name;
    QLabel* lower;
    QSlider* slider;
    QLabel* upper;
    QDoubleSpinBox* value;
  };
  CellDocument* doc_;
  QGridLayout* grid_;
  QLabel* tcp_;
  std::vector<Row> rows_;
};

}  // namespace weldcell::widgets
