#include "widgets/plots/PlotWidget.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/NiceTicks.hpp"

namespace weldcell::widgets {

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent), cursor_(std::numeric_limits<double>::quiet_NaN()) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

QColor PlotWidget::seriesColour(int i) {
  static const QColor c[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                             {148, 103, 189}, {23, 190, 207}, {188, 189, 34}, {227, 119, 194}};
  return c[static_cast<std::size_t>(i) % (sizeof(c) / sizeof(c[0]))];
}

void PlotWidget::setTitle(const QString& title) {
  title_ = title;
  update();
}

void PlotWidget::setAxisLabels(const QString& x, const QString& y) {
  xLabel_ = x;
  yLabel_ = y;
  update();
}

void PlotWidget::setSeries(std::vector<Series> series) {
  series_ = std::move(series);
  updateRange();
  update();
}

void PlotWidget::clear() {
  bands_.clear();
  setSeries({});
}

void PlotWidget::setMarker(double x) {
  cursor_ = x;
  update();
}

void PlotWidget::updateRange() {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series_)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (!std::isfinite(x0)) {
    range_ = QRectF(0, 0, 1, 1);
    return;
  }
  if (x1 - x0 < 1e-12) x1 = x0 + 1.0;
  if (y1 - y0 < 1e-12) {
    y0 -= 0.5 * std::max(1e-3, std::abs(y0));
    y1 += 0.5 * std::max(1e-3, std::abs(y1));
  }
  const double pad = 0.05 * (y1 - y0);
  range_ = QRectF(QPointF(x0, y0 - pad), QPointF(x1, y1 + pad));
}

void PlotWidget::setBands(std::vector<std::pair<double, double>> bands, const QString& name) {
  bands_ = std::move(bands);
  bandName_ = name;
  update();
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  p.fillRect(rect(), pal.color(QPalette::Base));
  const QFontMetrics fm(font());
  const int left = fm.horizontalAdvance(QStringLiteral("-0000.0")) + fm.height() + 6;
  const int top = fm.height() + 8;
  const int bottom = 2 * fm.height() + 8;
  const QRectF plot(left, top, std::max(10, width() - left - 12), std::max(10, height() - top - bottom));
  p.setPen(pal.color(QPalette::Text));
  p.drawText(QRectF(0, 2, width(), fm.height() + 2), Qt::AlignHCenter, title_);
  if (series_.empty()) {
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(plot, Qt::AlignCenter, tr("No data"));
    return;
  }
  const double x0 = range_.left(), x1 = range_.right(), y0 = range_.top(), y1 = range_.bottom();
  auto X = [&](double x) { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); };
  auto Y = [&](double y) { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); };
  // bands (welds) behind everything
  for (const auto& [b0, b1] : bands_) {
    const double xa = std::clamp(X(b0), plot.left(), plot.right()), xb = std::clamp(X(b1), plot.left(), plot.right());
    if (xb > xa) p.fillRect(QRectF(xa, plot.top(), xb - xa, plot.height()), QColor(255, 140, 30, 55));
  }
  if (!bands_.empty() && !bandName_.isEmpty()) {
    p.fillRect(QRectF(plot.left() + 4, plot.top() + 4, 10, 10), QColor(255, 140, 30, 110));
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QPointF(plot.left() + 18, plot.top() + 4 + fm.ascent() * 0.85), bandName_);
  }
  // grid and ticks
  QColor grid = pal.color(QPalette::Text);
  grid.setAlpha(40);
  const double xStep = niceStep(x1 - x0, 6), yStep = niceStep(y1 - y0, 5);  // common/NiceTicks
  for (double t : ticksIn(x0, x1, xStep)) {
    p.setPen(grid);
    p.drawLine(QPointF(X(t), plot.top()), QPointF(X(t), plot.bottom()));
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(X(t) - 40, plot.bottom() + 2, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
               QString::fromStdString(formatTick(t, xStep)));
  }
  for (double t : ticksIn(y0, y1, yStep)) {
    p.setPen(grid);
    p.drawLine(QPointF(plot.left(), Y(t)), QPointF(plot.right(), Y(t)));
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(0, Y(t) - fm.height() / 2.0, left - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               QString::fromStdString(formatTick(t, yStep)));
  }
  p.setPen(pal.color(QPalette::Mid));
  p.drawRect(plot);
  p.setPen(pal.color(QPalette::Text));
  p.drawText(QRectF(plot.left(), plot.bottom() + fm.height() + 2, plot.width(), fm.height() + 2), Qt::AlignHCenter, xLabel_);
  p.save();
  p.translate(2, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, 0, plot.height(), fm.height() + 2), Qt::AlignHCenter, yLabel_);
  p.restore();
  // series, clipped to the plot
  p.save();
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  for (const auto& s : series_) {
    QPainterPath path;
    bool started = false;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    // at most ~2 vertices per horizontal pixel
    const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(std::max(1.0, plot.width() * 2)));
    for (std::size_t i = 0; i < n; i += stride) {
      if (!std::isfinite(s.y[i])) {
        started = false;
        continue;
      }
      const QPointF pt(X(s.x[i]), Y(s.y[i]));
      if (started) path.lineTo(pt); else path.moveTo(pt);
      started = true;
    }
    if (n > 0 && (n - 1) % stride != 0 && std::isfinite(s.y[n - 1])) path.lineTo(QPointF(X(s.x[n - 1]), Y(s.y[n - 1])));
    p.setPen(QPen(s.colour, 1.6));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
  }
  if (std::isfinite(cursor_) && cursor_ >= x0 && cursor_ <= x1) {
    p.setPen(QPen(pal.color(QPalette::Highlight), 1.5, Qt::DashLine));
    p.drawLine(QPointF(X(cursor_), plot.top()), QPointF(X(cursor_), plot.bottom()));
  }
  p.restore();
  // legend, top right inside the plot
  int y = static_cast<int>(plot.top()) + 4;
  int w = 0;
  for (const auto& s : series_) w = std::max(w, fm.horizontalAdvance(s.name));
  const int lx = static_cast<int>(plot.right()) - w - 30;
  QColor bg = pal.color(QPalette::Base);
  bg.setAlpha(200);
  p.fillRect(QRect(lx - 4, y - 2, w + 32, static_cast<int>(series_.size()) * fm.height() + 4), bg);
  for (const auto& s : series_) {
    p.setPen(QPen(s.colour, 2.5));
    p.drawLine(lx, y + fm.height() / 2, lx + 18, y + fm.height() / 2);
    p.setPen(pal.color(QPalette::Text));
    p.drawText(lx + 22, y + fm.ascent(), s.name);
    y += fm.height();
  }
}

}  // namespace weldcell::widgets
