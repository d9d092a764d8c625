#pragma once
/// @file
/// @brief Box plots painted with QPainter: one box (quartiles, median, whiskers to min/max)
/// per category, e.g. a metric of the planner comparison per planner (paper Fig. 5).

#include <QString>
#include <QWidget>
#include <vector>

namespace weldcell::widgets {

class BoxPlotWidget : public QWidget {
  Q_OBJECT

 public:
  struct Box {
    QString name;
    int n = 0;  ///< samples; 0: drawn as "no data"
    double min = 0, p25 = 0, median = 0, p75 = 0, max = 0;
  };

  explicit BoxPlotWidget(QWidget* parent = nullptr);
  void setTitle(const QString& title);
  void setBoxes(std::vector<Box> boxes);
  [[nodiscard]] const std::vector<Box>& boxes() const { return boxes_; }

  QSize sizeHint() const override { return {480, 260}; }
  QSize minimumSizeHint() const override { return {220, 140}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  QString title_;
  std::vector<Box> boxes_;
};

}  // namespace weldcell::widgets
