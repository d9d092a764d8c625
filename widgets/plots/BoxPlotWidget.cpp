#include "widgets/plots/BoxPlotWidget.hpp"

#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/NiceTicks.hpp"
#include "widgets/plots/PlotWidget.hpp"

namespace weldcell::widgets {

BoxPlotWidget::BoxPlotWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void BoxPlotWidget::setTitle(const QString& title) {
  title_ = title;
  update();
}

void BoxPlotWidget::setBoxes(std::vector<Box> boxes) {
  boxes_ = std::move(boxes);
  update();
}

void BoxPlotWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  p.fillRect(rect(), pal.color(QPalette::Base));
  const QFontMetrics fm(font());
  const int left = fm.horizontalAdvance(QStringLiteral("-0000.00")) + 8;
  const int top = fm.height() + 8;
  const int bottom = fm.height() + 10;
  const QRectF plot(left, top, std::max(10, width() - left - 12), std::max(10, height() - top - bottom));
  p.setPen(pal.color(QPalette::Text));
  p.drawText(QRectF(0, 2, width(), fm.height() + 2), Qt::AlignHCenter, title_);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& b : boxes_)
    if (b.n > 0) {
      lo = std::min(lo, b.min);
      hi = std::max(hi, b.max);
    }
  if (boxes_.empty() || !std::isfinite(lo)) {
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(plot, Qt::AlignCenter, tr("No successful trials yet"));
    return;
  }
  if (hi - lo < 1e-12) {
    lo -= 0.5 * std::max(1e-6, std::abs(lo));
    hi += 0.5 * std::max(1e-6, std::abs(hi));
  }
  const double pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
  auto Y = [&](double v) { return plot.bottom() - (v - lo) / (hi - lo) * plot.height(); };
  QColor grid = pal.color(QPalette::Text);
  grid.setAlpha(40);
  const double step = niceStep(hi - lo, 5);  // common/NiceTicks
  for (double t : ticksIn(lo, hi, step)) {
    p.setPen(grid);
    p.drawLine(QPointF(plot.left(), Y(t)), QPointF(plot.right(), Y(t)));
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(0, Y(t) - fm.height() / 2.0, left - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               QString::fromStdString(formatTick(t, step)));
  }
  p.setPen(pal.color(QPalette::Mid));
  p.drawRect(plot);
  const double slot = plot.width() / static_cast<double>(boxes_.size());
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const auto& b = boxes_[i];
    const double cx = plot.left() + (static_cast<double>(i) + 0.5) * slot;
    const double w = std::min(60.0, slot * 0.5);
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(cx - slot / 2, plot.bottom() + 2, slot, fm.height() + 2), Qt::AlignHCenter,
               b.n > 0 ? b.name : tr("%1 (none)").arg(b.name));
    if (b.n == 0) continue;
    const QColor c = PlotWidget::seriesColour(static_cast<int>(i));
    p.setPen(QPen(pal.color(QPalette::Text), 1.2));
    p.drawLine(QPointF(cx, Y(b.min)), QPointF(cx, Y(b.p25)));
    p.drawLine(QPointF(cx, Y(b.p75)), QPointF(cx, Y(b.max)));
    p.drawLine(QPointF(cx - w / 4, Y(b.min)), QPointF(cx + w / 4, Y(b.min)));
    p.drawLine(QPointF(cx - w / 4, Y(b.max)), QPointF(cx + w / 4, Y(b.max)));
    QColor fill = c;
    fill.setAlpha(150);
    p.setBrush(fill);
    p.drawRect(QRectF(QPointF(cx - w / 2, Y(b.p75)), QPointF(cx + w / 2, Y(b.p25))));
    p.setPen(QPen(pal.color(QPalette::Text), 2.2));
    p.drawLine(QPointF(cx - w / 2, Y(b.median)), QPointF(cx + w / 2, Y(b.median)));
    p.setBrush(Qt::NoBrush);
  }
}

}  // namespace weldcell::widgets
