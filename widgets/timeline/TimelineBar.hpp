#pragma once
/// @file
/// @brief The painted track of the timeline: the trajectory's duration with its legs, the
/// weld-section approach points, the welds (arc on, orange), the spans where the dense check
/// fails (red) and the play cursor; press and drag to scrub.

#include <QWidget>
#include <vector>

namespace weldcell::widgets {

class TimelineBar : public QWidget {
  Q_OBJECT

 public:
  struct Span {
    double t0 = 0.0, t1 = 0.0;  ///< [s]
    QString text;
  };
  struct Mark {
    double t = 0.0;  ///< [s]
    QString label;
    bool approach = false;
  };

  explicit TimelineBar(QWidget* parent = nullptr);
  void setContent(double duration, std::vector<Span> failing, std::vector<Mark> marks, std::vector<double> legStarts,
                  std::vector<Span> arcOn = {});
  void setCursorTime(double t);
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] const std::vector<Span>& failing() const { return failing_; }
  /// @brief The spans welded with the arc on (orange).
  [[nodiscard]] const std::vector<Span>& arcOn() const { return arcOn_; }
  /// @brief The time under x (widget coordinates), clamped to [0, duration].
  [[nodiscard]] double timeAt(double x) const;
  /// @brief The x of time t.
  [[nodiscard]] double xOf(double t) const;

  QSize sizeHint() const override { return {600, 44}; }
  QSize minimumSizeHint() const override { return {200, 36}; }

 signals:
  void scrubbed(double t);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  bool event(QEvent* e) override;

 private:
  [[nodiscard]] QRectF track() const;
  double duration_ = 0.0;
  double cursor_ = 0.0;
  std::vector<Span> failing_;
  std::vector<Span> arcOn_;
  std::vector<Mark> marks_;
  std::vector<double> legStarts_;
};

}  // namespace weldcell::widgets
