#pragma once
/// @file
/// @brief The timeline under the 3D view: scrub and play the planned trajectory (speed
/// 0.25x-4x, loop); the document's displayed joints follow, so the robot moves in the view.

#include <QElapsedTimer>
#include <QWidget>
#include <memory>

#include "widgets/QtWidgetsFwd.hpp"
#include "widgets/planning/PlannedPath.hpp"

class QTimer;

namespace weldcell::widgets {

class CellDocument;
class TimelineBar;

class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TimelinePanel(CellDocument* document, QWidget* parent = nullptr);

  void setPath(std::shared_ptr<const PlannedPath> path);
  [[nodiscard]] std::shared_ptr<const PlannedPath> path() const { return path_; }
  /// @brief Moves to time t [s] (clamped) and shows the trajectory's state there.
  void setTime(double t);
  [[nodiscard]] double time() const { return t_; }
  void play();
  void pause();
  void togglePlay();
  [[nodiscard]] bool isPlaying() const;
  /// @brief Playback speed, one of 0.25, 0.5, 1, 2, 4.
  void setSpeed(double factor);
  [[nodiscard]] double speed() const { return speed_; }
  void setLoop(bool loop);
  [[nodiscard]] bool loops() const;
  /// @brief Advances playback by `wallSeconds` of real time (what the play timer does).
  void advance(double wallSeconds);
  [[nodiscard]] TimelineBar* bar() const { return bar_; }

 signals:
  void timeChanged(double t);

 private:
  void tick();
  void updateLabel();

  CellDocument* document_;
  std::shared_ptr<const PlannedPath> path_;
  double t_ = 0.0;
  double speed_ = 1.0;
  TimelineBar* bar_;
  QToolButton* play_;
  QToolButton* rewind_;
  QComboBox* speedBox_;
  QCheckBox* loop_;
  QLabel* label_;
  QTimer* timer_;
  QElapsedTimer clock_;
};

}  // namespace weldcell::widgets
