#include "widgets/weld/RotationMapWidget.hpp"

#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "common/NiceTicks.hpp"
#include "common/Units.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "widgets/weld/WeldJobs.hpp"
#include "widgets/weld/WeldStatusText.hpp"

namespace weldcell::widgets {
namespace {

constexpr double kLeft = 52, kRight = 14, kTop = 26, kBottom = 54;
constexpr double kHit = 9.0;  // [px] a control point's grab radius

QColor stateColour(weld::CellState s) {
  switch (s) {  // as the SVG report (core/weld/RotationMapReport)
    case weld::CellState::Reachable: return QColor(0x4c, 0xaf, 0x50);
    case weld::CellState::Singular: return QColor(0xff, 0xb3, 0x00);
    case weld::CellState::Colliding: return QColor(0xe5, 0x39, 0x35);
    case weld::CellState::OutOfLimits: return QColor(0x8e, 0x24, 0xaa);
    case weld::CellState::Unreachable: return QColor(0x9e, 0x9e, 0x9e);
  }
  return Qt::gray;
}

}  // namespace

RotationMapWidget::RotationMapWidget(QWidget* parent) : QWidget(parent) {
  setObjectName("RotationMap");
  setMouseTracking(true);
  setMinimumSize(minimumSizeHint());
  setToolTip(tr("Drag a control point to change the torch rotation; double-click adds one, right-click removes it"));
}

void RotationMapWidget::setWeld(std::shared_ptr<const WeldPreview> preview, const project::SectionWeld* weld,
                                const weld::RotationCurve& operatorCurve, const QString& emptyText) {
  preview_ = std::move(preview);
  weld_ = weld;
  emptyText_ = emptyText;
  dragging_ = -1;
  chosen_.clear();
  curve_ = {};
  operatorCurve_ = false;
  verdict_.clear();
  if (weld_ != nullptr) {
    chosen_ = weld_->solution.columns(static_cast<int>(weld_->path.points.size()));
    verdict_ = weldSolutionText(weld_->solution.message);
    if (!operatorCurve.empty()) {
      curve_ = operatorCurve;
      operatorCurve_ = true;
    } else if (!weld_->solution.pieces.empty()) {
      curve_ = weld::curveOf(weld_->path, weld_->map, weld_->solution.pieces.front(), 5);
    }
  }
  rebuildImage();
  update();
}

void RotationMapWidget::setCurve(const weld::RotationCurve& curve, bool operatorCurve) {
  curve_ = curve;
  operatorCurve_ = operatorCurve;
  update();
}

void RotationMapWidget::setChosen(std::vector<int> columns, const QString& verdict) {
  chosen_ = std::move(columns);
  verdict_ = verdict;
  update();
}

QRectF RotationMapWidget::plotRect() const {
  return QRectF(kLeft, kTop, std::max(10.0, width() - kLeft - kRight), std::max(10.0, height() - kTop - kBottom));
}

QPointF RotationMapWidget::toWidget(double s, double rotation) const {
  const QRectF r = plotRect();
  if (weld_ == nullptr || weld_->map.rotations.empty()) return r.center();
  const auto& rot = weld_->map.rotations;
  const double step = rot.size() > 1 ? rot[1] - rot[0] : 1.0;
  const double lo = rot.front() - 0.5 * step, hi = rot.back() + 0.5 * step;
  const double len = std::max(1e-9, weld_->path.length());
  return {r.left() + r.width() * s / len, r.bottom() - r.height() * (rotation - lo) / (hi - lo)};
}

double RotationMapWidget::sAt(double x) const {
  const QRectF r = plotRect();
  if (weld_ == nullptr) return 0.0;
  return std::clamp((x - r.left()) / r.width(), 0.0, 1.0) * weld_->path.length();
}

double RotationMapWidget::rotationAt(double y) const {
  const QRectF r = plotRect();
  if (weld_ == nullptr || weld_->map.rotations.empty()) return 0.0;
  const auto& rot = weld_->map.rotations;
  const double step = rot.size() > 1 ? rot[1] - rot[0] : 1.0;
  const double lo = rot.front() - 0.5 * step, hi = rot.back() + 0.5 * step;
  return std::clamp(lo + (r.bottom() - y) / r.height() * (hi - lo), rot.front(), rot.back());
}

int RotationMapWidget::pointAt(double x) const {
  const QRectF r = plotRect();
  if (weld_ == nullptr || weld_->path.points.empty() || x < r.left() || x > r.right()) return -1;
  const double s = sAt(x);
  const auto& pts = weld_->path.points;
  int best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (std::abs(pts[i].station.arcLength - s) < std::abs(pts[static_cast<std::size_t>(best)].station.arcLength - s))
      best = static_cast<int>(i);
  return best;
}

int RotationMapWidget::controlPointAt(const QPointF& p) const {
  for (std::size_t k = 0; k < curve_.points.size(); ++k) {
    const QPointF c = toWidget(curve_.points[k].arcLength, curve_.points[k].rotation);
    if (std::hypot(c.x() - p.x(), c.y() - p.y()) <= kHit) return static_cast<int>(k);
  }
  return -1;
}

void RotationMapWidget::rebuildImage() {
  image_ = QImage();
  if (weld_ == nullptr || weld_->map.pointCount == 0 || weld_->map.rotations.empty()) return;
  const auto& map = weld_->map;
  image_ = QImage(map.pointCount, map.rotationCount(), QImage::Format_RGB32);
  for (int i = 0; i < map.pointCount; ++i)
    for (int j = 0; j < map.rotationCount(); ++j)
      image_.setPixelColor(i, map.rotationCount() - 1 - j, stateColour(map.at(i, j).state));
}

void RotationMapWidget::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  update();
}

void RotationMapWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QRectF r = plotRect();
  const QColor text = palette().text().color();
  p.setPen(text);
  if (weld_ == nullptr || image_.isNull()) {
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               emptyText_.isEmpty() ? tr("Select a weld section to see its optimisation map.") : emptyText_);
    return;
  }
  // title: the section, the pass, the verdict
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  const QString title = tr("%1, pass %2").arg(QString::fromStdString(weld_->id)).arg(weld_->pass + 1);
  p.drawText(QRectF(kLeft, 4, r.width(), kTop - 6), Qt::AlignLeft | Qt::AlignVCenter,
             title + (verdict_.isEmpty() ? QString() : QStringLiteral(" — ") + verdict_));
  p.setFont(font());
  // cells: the image has one pixel per cell; edges at the path points' arc lengths are close
  // enough to evenly spaced (the last interval may be shorter) for a one-image draw
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);
  p.drawImage(r, image_);
  p.setPen(QPen(text, 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(r);
  // axes with nice ticks: seam position [mm], rotation [deg]
  const QFontMetricsF fm(font());
  const double lenMm = 1e3 * weld_->path.length();
  for (double v : niceTicks(0.0, lenMm, 6)) {
    const double x = r.left() + r.width() * v / std::max(1e-9, lenMm);
    p.drawLine(QPointF(x, r.bottom()), QPointF(x, r.bottom() + 4));
    p.drawText(QRectF(x - 30, r.bottom() + 5, 60, fm.height()), Qt::AlignHCenter, QString::number(v));
  }
  for (double v : niceTicks(-180.0, 180.0, 5)) {
    const double y = toWidget(0.0, units::degToRad(v)).y();
    if (y < r.top() - 1 || y > r.bottom() + 1) continue;
    p.drawLine(QPointF(r.left() - 4, y), QPointF(r.left(), y));
    p.drawText(QRectF(0, y - fm.height() / 2, r.left() - 6, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v));
  }
  p.drawText(QRectF(r.left(), r.bottom() + 4 + fm.height(), r.width(), fm.height()), Qt::AlignHCenter,
             tr("seam position [mm]"));
  const QString yTitle = tr("rotation [°]");
  if (fm.horizontalAdvance(yTitle) < r.height()) {  // a short map (a low dock) leaves it out
    p.save();
    p.translate(12, r.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-r.height() / 2, -fm.height() / 2 - 2, r.height(), fm.height()), Qt::AlignCenter, yTitle);
    p.restore();
  }
  // the joint path's rotation, point by point (breaks where not welded)
  const auto& pts = weld_->path.points;
  const auto& rot = weld_->map.rotations;
  QPainterPath line;
  bool open = false;
  for (std::size_t i = 0; i < pts.size() && i < chosen_.size(); ++i) {
    const int c = chosen_[i];
    if (c < 0 || c >= static_cast<int>(rot.size())) {
      open = false;
      continue;
    }
    const QPointF q = toWidget(pts[i].station.arcLength, rot[static_cast<std::size_t>(c)]);
    if (open)
      line.lineTo(q);
    else
      line.moveTo(q);
    open = true;
  }
  p.setPen(QPen(Qt::black, 2.5));
  p.drawPath(line);
  // the curve's control points and the segments between them
  if (!curve_.empty()) {
    QPen dashed(QColor(255, 255, 255, 220), 1.2, Qt::DashLine);
    p.setPen(dashed);
    for (std::size_t k = 1; k < curve_.points.size(); ++k)
      p.drawLine(toWidget(curve_.points[k - 1].arcLength, curve_.points[k - 1].rotation),
                 toWidget(curve_.points[k].arcLength, curve_.points[k].rotation));
    for (std::size_t k = 0; k < curve_.points.size(); ++k) {
      const QPointF c = toWidget(curve_.points[k].arcLength, curve_.points[k].rotation);
      p.setPen(QPen(Qt::black, 1.5));
      p.setBrush(operatorCurve_ ? QColor(255, 170, 0) : QColor(255, 255, 255));
      p.drawEllipse(c, static_cast<int>(k) == dragging_ ? 7.0 : 5.5, static_cast<int>(k) == dragging_ ? 7.0 : 5.5);
    }
  }
  // the hovered point
  if (hover_ >= 0 && hover_ < static_cast<int>(pts.size())) {
    const double x = toWidget(pts[static_cast<std::size_t>(hover_)].station.arcLength, 0.0).x();
    p.setPen(QPen(QColor(255, 255, 255, 200), 1, Qt::DotLine));
    p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
  }
  // legend under the axis title
  const struct {
    weld::CellState s;
    QString name;
  } legend[] = {{weld::CellState::Reachable, tr("reachable")},
                {weld::CellState::Singular, tr("singular")},
                {weld::CellState::Colliding, tr("colliding")},
                {weld::CellState::OutOfLimits, tr("out of limits")},
                {weld::CellState::Unreachable, tr("unreachable")}};
  double x = r.left();
  const double y = height() - fm.height() - 3;
  p.setPen(text);
  for (const auto& l : legend) {
    p.fillRect(QRectF(x, y + 2, 10, 10), stateColour(l.s));
    p.drawText(QPointF(x + 14, y + fm.ascent()), l.name);
    x += 14 + fm.horizontalAdvance(l.name) + 12;
  }
  p.setPen(QPen(Qt::black, 2.5));
  p.drawLine(QPointF(x, y + 7), QPointF(x + 16, y + 7));
  p.setPen(text);
  p.drawText(QPointF(x + 20, y + fm.ascent()), operatorCurve_ ? tr("operator's curve") : tr("optimised"));
}

void RotationMapWidget::mousePressEvent(QMouseEvent* e) {
  const QPointF pos = e->position();
  const int k = controlPointAt(pos);
  if (e->button() == Qt::RightButton && k >= 0 && curve_.points.size() > 1) {
    weld::RotationCurve c = curve_;
    c.points.erase(c.points.begin() + k);
    emit curveEdited(c);
    return;
  }
  if (e->button() == Qt::LeftButton && k >= 0) {
    dragging_ = k;
    pressed_ = curve_;
    update();
  }
}

void RotationMapWidget::mouseMoveEvent(QMouseEvent* e) {
  const QPointF pos = e->position();
  const int point = pointAt(pos.x());
  if (point != hover_) {
    hover_ = point;
    emit pointHovered(point);
    update();
  }
  if (weld_ != nullptr && point >= 0 && dragging_ < 0) {
    const int col = weld::nearestColumn(weld_->map, rotationAt(pos.y()));
    const auto& cell = weld_->map.at(point, col);
    const auto& st = weld_->path.points[static_cast<std::size_t>(point)].station;
    setToolTip(tr("s = %1 mm, rotation %2°: %3")
                   .arg(1e3 * st.arcLength, 0, 'f', 0)
                   .arg(units::radToDeg(weld_->map.rotations[static_cast<std::size_t>(col)]), 0, 'f', 0)
                   .arg(QString::fromUtf8(weld::toString(cell.state).data())) +
               (cell.contact.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(cell.contact))));
  }
  if (dragging_ < 0 || weld_ == nullptr) return;
  weld::RotationCurve c = curve_;
  auto& cp = c.points[static_cast<std::size_t>(dragging_)];
  // sideways between the neighbours (1 mm apart), up and down over the map's rotations
  const double lo = dragging_ > 0 ? c.points[static_cast<std::size_t>(dragging_ - 1)].arcLength + 1e-3 : 0.0;
  const double hi = dragging_ + 1 < static_cast<int>(c.points.size())
                        ? c.points[static_cast<std::size_t>(dragging_ + 1)].arcLength - 1e-3
                        : weld_->path.length();
  cp.arcLength = lo <= hi ? std::clamp(sAt(pos.x()), lo, hi) : cp.arcLength;
  cp.rotation = rotationAt(pos.y());
  curve_ = c;
  operatorCurve_ = true;
  update();
  emit curveDragged(c, pointAt(toWidget(cp.arcLength, cp.rotation).x()));
}

void RotationMapWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || dragging_ < 0) return;
  dragging_ = -1;
  update();
  if (!(curve_ == pressed_)) emit curveEdited(curve_);  // a refused drag put the curve back: nothing to store
}

void RotationMapWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  if (weld_ == nullptr || !plotRect().contains(e->position()) || controlPointAt(e->position()) >= 0) return;
  weld::RotationCurve c = curve_;
  const weld::CurvePoint added{sAt(e->position().x()), rotationAt(e->position().y())};
  const auto at = std::find_if(c.points.begin(), c.points.end(), [&](const weld::CurvePoint& q) { return q.arcLength > added.arcLength; });
  if (at != c.points.begin() && std::abs(std::prev(at)->arcLength - added.arcLength) < 1e-3) return;  // on top of one
  c.points.insert(at, added);
  emit curveEdited(c);
}

void RotationMapWidget::leaveEvent(QEvent* e) {
  QWidget::leaveEvent(e);
  if (hover_ != -1) {
    hover_ = -1;
    emit pointHovered(-1);
    update();
  }
}

}  // namespace weldcell::widgets
