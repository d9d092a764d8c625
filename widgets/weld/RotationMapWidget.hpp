#pragma once
/// @file
/// @brief The optimisation map of one section pass, painted (Robotmaster's map): seam
/// position across, rotation about the torch axis up, each cell coloured reachable, singular,
/// colliding, out of limits or unreachable; the rotation the joint path uses at each point
/// drawn as a line, and the control points of the rotation curve on it. Drag a control point
/// (up and down: its rotation; sideways: its seam position between its neighbours),
/// double-click to add one, right-click one to remove it; hovering names the cell.
/// The widget only proposes curves (signals); its owner follows them on the map and refuses
/// or accepts them.

#include <QWidget>
#include <memory>
#include <vector>

#include "weld/CurveFollowing.hpp"

namespace weldcell::project {
struct SectionWeld;
}

namespace weldcell::widgets {

struct WeldPreview;

class RotationMapWidget : public QWidget {
  Q_OBJECT

 public:
  explicit RotationMapWidget(QWidget* parent = nullptr);

  /// @brief Shows `weld` of `preview` (null: an empty map with `emptyText`). The curve is the
  /// operator's when `operatorCurve` is not empty, else the joint path's (curveOf its first piece).
  void setWeld(std::shared_ptr<const WeldPreview> preview, const project::SectionWeld* weld,
               const weld::RotationCurve& operatorCurve, const QString& emptyText = {});
  /// @brief Replaces the control points (after a refused drag: the last accepted ones).
  void setCurve(const weld::RotationCurve& curve, bool operatorCurve);
  /// @brief The column the joint path uses at each path point (-1: not welded) and the title line.
  void setChosen(std::vector<int> columns, const QString& verdict);

  [[nodiscard]] const project::SectionWeld* weld() const { return weld_; }
  [[nodiscard]] const weld::RotationCurve& curve() const { return curve_; }
  [[nodiscard]] bool isOperatorCurve() const { return operatorCurve_; }
  [[nodiscard]] const std::vector<int>& chosen() const { return chosen_; }
  /// @brief Widget coordinates of seam position s [m] and rotation [rad] (tests, hit testing).
  [[nodiscard]] QPointF toWidget(double s, double rotation) const;
  /// @brief The path point nearest to widget x, or -1 outside the plot.
  [[nodiscard]] int pointAt(double x) const;

  QSize sizeHint() const override { return {520, 300}; }
  QSize minimumSizeHint() const override { return {260, 120}; }

 signals:
  /// @brief A control point is being dragged to make `curve`; `point` is the path point under it.
  void curveDragged(const weld::RotationCurve& curve, int point);
  /// @brief A gesture ended with `curve` (release, add or remove a control point).
  void curveEdited(const weld::RotationCurve& curve);
  /// @brief The mouse is over path point `point` (-1: left the plot).
  void pointHovered(int point);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  [[nodiscard]] QRectF plotRect() const;
  [[nodiscard]] double sAt(double x) const;
  [[nodiscard]] double rotationAt(double y) const;
  [[nodiscard]] int controlPointAt(const QPointF& p) const;
  void rebuildImage();

  std::shared_ptr<const WeldPreview> preview_;
  const project::SectionWeld* weld_ = nullptr;
  weld::RotationCurve curve_;
  bool operatorCurve_ = false;
  std::vector<int> chosen_;
  QString verdict_, emptyText_;
  QImage image_;
  int dragging_ = -1;
  weld::RotationCurve pressed_;  ///< the curve when the drag began: a release that changed nothing stores nothing
  int hover_ = -1;
};

}  // namespace weldcell::widgets
