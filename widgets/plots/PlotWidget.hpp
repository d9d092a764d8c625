#pragma once
/// @file
/// @brief A small line plot painted with QPainter: several named series over a shared x axis,
/// nice ticks, a legend and an optional vertical cursor (the timeline's time). Own painting,
/// not Qt Charts (GPL-only; WeldCell is BSD) — see doc/ARCHITECTURE.md.

#include <QColor>
#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

namespace weldcell::widgets {

class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  struct Series {
    QString name;
    QColor colour;
    std::vector<double> x, y;
  };

  explicit PlotWidget(QWidget* parent = nullptr);
  void setTitle(const QString& title);
  void setAxisLabels(const QString& x, const QString& y);
  void setSeries(std::vector<Series> series);
  void clear();
  /// @brief A vertical line at x (NaN: none).
  void setMarker(double x);
  /// @brief Shaded x spans behind the series (the welds, arc on), with `name` in the legend.
  void setBands(std::vector<std::pair<double, double>> bands, const QString& name = {});
  [[nodiscard]] const std::vector<std::pair<double, double>>& bands() const { return bands_; }
  [[nodiscard]] const std::vector<Series>& series() const { return series_; }
  [[nodiscard]] QString title() const { return title_; }
  /// @brief The data range [xmin, xmax, ymin, ymax] the axes show (padded and rounded).
  [[nodiscard]] QRectF dataRange() const { return range_; }

  /// @brief Colours for the i-th of n series (distinct on light and dark backgrounds).
  static QColor seriesColour(int i);

  QSize sizeHint() const override { return {480, 260}; }
  QSize minimumSizeHint() const override { return {220, 140}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  void updateRange();
  QString title_, xLabel_, yLabel_;
  std::vector<Series> series_;
  std::vector<std::pair<double, double>> bands_;
  QString bandName_;
  QRectF range_{0, 0, 1, 1};
  double cursor_;
};

}  // namespace weldcell::widgets
