#include "widgets/timeline/TimelineBar.hpp"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace weldcell::widgets {

TimelineBar::TimelineBar(QWidget* parent) : QWidget(parent) {
  setObjectName("TimelineBar");
  setMouseTracking(false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setMinimumHeight(36);
  setToolTip(tr("Click or drag to scrub the trajectory; red: the dense check fails there"));
}

void TimelineBar::setContent(double duration, std::vector<Span> failing, std::vector<Mark> marks,
                             std::vector<double> legStarts, std::vector<Span> arcOn) {
  duration_ = std::max(0.0, duration);
  failing_ = std::move(failing);
  arcOn_ = std::move(arcOn);
  marks_ = std::move(marks);
  legStarts_ = std::move(legStarts);
  cursor_ = std::clamp(cursor_, 0.0, duration_);
  update();
}

void TimelineBar::setCursorTime(double t) {
  cursor_ = std::clamp(t, 0.0, duration_);
  update();
}

QRectF TimelineBar::track() const { return QRectF(8, 14, std::max(1, width() - 16), height() - 22); }

double TimelineBar::timeAt(double x) const {
  const QRectF r = track();
  if (duration_ <= 0) return 0.0;
  return std::clamp((x - r.left()) / r.width() * duration_, 0.0, duration_);
}

double TimelineBar::xOf(double t) const {
  const QRectF r = track();
  return duration_ <= 0 ? r.left() : r.left() + t / duration_ * r.width();
}

void TimelineBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF r = track();
  const QPalette& pal = palette();
  p.setPen(Qt::NoPen);
  p.setBrush(pal.color(QPalette::Base));
  p.drawRoundedRect(r, 3, 3);
  if (duration_ <= 0) {
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(r, Qt::AlignCenter, tr("No trajectory: plan one in the Planning panel"));
    return;
  }
  // planned motion in a calm colour, failing spans red on top
  p.setBrush(QColor(70, 140, 200, 110));
  p.drawRoundedRect(r.adjusted(0, r.height() * 0.3, 0, -r.height() * 0.3), 2, 2);
  p.setBrush(QColor(255, 130, 20));
  for (const auto& s : arcOn_) {  // welds: the full height of the band, under the failures
    const double x0 = xOf(s.t0), x1 = std::max(xOf(s.t1), x0 + 2.0);
    p.drawRect(QRectF(x0, r.top() + r.height() * 0.15, x1 - x0, r.height() * 0.7));
  }
  p.setBrush(QColor(220, 40, 40));
  for (const auto& s : failing_) {
    const double x0 = xOf(s.t0), x1 = std::max(xOf(s.t1), x0 + 2.0);
    p.drawRect(QRectF(x0, r.top(), x1 - x0, r.height()));
  }
  // leg boundaries and approach points
  p.setPen(QPen(pal.color(QPalette::Mid), 1));
  for (double t : legStarts_) p.drawLine(QPointF(xOf(t), r.top()), QPointF(xOf(t), r.bottom()));
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * 0.8);
  p.setFont(f);
  for (const auto& m : marks_) {
    const double x = xOf(m.t);
    p.setPen(Qt::NoPen);
    p.setBrush(m.approach ? QColor(40, 170, 80) : pal.color(QPalette::Text));
    p.drawEllipse(QPointF(x, r.center().y()), 3.0, 3.0);
  }
  // time ticks above the track
  p.setPen(pal.color(QPalette::Text));
  // labels at least ~44 px apart: a 1-2-5 step for the track's width (a weld program runs minutes)
  const double fit = duration_ * 44.0 / std::max(1.0, r.width());
  double step = 0.5;
  for (double decade = 1.0; step < fit; decade *= 10.0)
    for (double m : {1.0, 2.0, 5.0})
      if (step < fit) step = m * decade;
  for (double t = 0; t <= duration_ + 1e-9; t += step) {
    const double x = xOf(t);
    p.drawLine(QPointF(x, r.top() - 3), QPointF(x, r.top()));
    p.drawText(QRectF(x - 20, 0, 40, r.top() - 2), Qt::AlignHCenter | Qt::AlignBottom, QString::number(t));
  }
  // cursor
  const double x = xOf(cursor_);
  p.setPen(QPen(pal.color(QPalette::Highlight), 2));
  p.drawLine(QPointF(x, r.top() - 4), QPointF(x, r.bottom() + 3));
  p.setBrush(pal.color(QPalette::Highlight));
  p.setPen(Qt::NoPen);
  const QPointF tri[3] = {{x - 5, r.top() - 6}, {x + 5, r.top() - 6}, {x, r.top() + 1}};
  p.drawPolygon(tri, 3);
}

void TimelineBar::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton && duration_ > 0) emit scrubbed(timeAt(e->position().x()));
}

void TimelineBar::mouseMoveEvent(QMouseEvent* e) {
  if ((e->buttons() & Qt::LeftButton) && duration_ > 0) emit scrubbed(timeAt(e->position().x()));
}

bool TimelineBar::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(e);
    const double t = timeAt(help->pos().x());
    for (const auto& s : failing_)
      if (t >= s.t0 - 0.02 * duration_ && t <= s.t1 + 0.02 * duration_) {
        QToolTip::showText(help->globalPos(), tr("%1–%2 s: %3").arg(s.t0, 0, 'f', 2).arg(s.t1, 0, 'f', 2).arg(s.text), this);
        return true;
      }
    for (const auto& m : marks_)
      if (std::abs(xOf(m.t) - help->pos().x()) < 5 && !m.label.isEmpty()) {
        QToolTip::showText(help->globalPos(), tr("%1 at %2 s").arg(m.label).arg(m.t, 0, 'f', 2), this);
        return true;
      }
    for (const auto& s : arcOn_)
      if (t >= s.t0 && t <= s.t1) {
        QToolTip::showText(help->globalPos(), tr("%1–%2 s: arc on, %3").arg(s.t0, 0, 'f', 1).arg(s.t1, 0, 'f', 1).arg(s.text), this);
        return true;
      }
  }
  return QWidget::event(e);
}

}  // namespace weldcell::widgets
