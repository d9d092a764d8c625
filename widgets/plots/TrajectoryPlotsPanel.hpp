#pragma once
/// @file
/// @brief Plots of a planned path: joint positions and velocities over time, and the TCP
/// costs c_pos and c_orient along it (paper eq. 3-4), the TCP speed with the weld speed the
/// procedure asks for; the welds (arc on) shaded in every plot; a marker follows the timeline.

#include <QWidget>
#include <memory>

#include "widgets/planning/PlannedPath.hpp"

class QTabWidget;

namespace weldcell::widgets {

class PlotWidget;

class TrajectoryPlotsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TrajectoryPlotsPanel(QWidget* parent = nullptr);
  void setPath(std::shared_ptr<const PlannedPath> path);
  void setTime(double t);
  [[nodiscard]] PlotWidget* positions() const { return positions_; }
  [[nodiscard]] PlotWidget* velocities() const { return velocities_; }
  [[nodiscard]] PlotWidget* cPos() const { return cPos_; }
  [[nodiscard]] PlotWidget* cOrient() const { return cOrient_; }
  [[nodiscard]] PlotWidget* tcpSpeed() const { return speed_; }
  [[nodiscard]] QTabWidget* tabs() const { return tabs_; }

 private:
  QTabWidget* tabs_;
  PlotWidget* positions_;
  PlotWidget* velocities_;
  PlotWidget* cPos_;
  PlotWidget* cOrient_;
  PlotWidget* speed_;
};

}  // namespace weldcell::widgets
