#include "widgets/goals/JogPanel.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <cmath>

#include "common/Units.hpp"
#include "widgets/document/CellDocument.hpp"

namespace weldcell::widgets {
namespace {
constexpr double kSliderSteps = 10.0;  // slider ticks per degree
}

JogPanel::JogPanel(CellDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc), grid_(new QGridLayout(this)), tcp_(new QLabel(this)) {
  setObjectName("JogPanel");
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setHorizontalSpacing(4);
  grid_->setVerticalSpacing(2);
  grid_->setColumnStretch(2, 1);
  connect(doc_, &CellDocument::modelReset, this, &JogPanel::rebuild);
  connect(doc_, &CellDocument::modelChanged, this, [this] {
    if (doc_->model() && doc_->model()->robot.dof() != jointCount()) rebuild();
    follow();
  });
  connect(doc_, &CellDocument::displayedJointsChanged, this, &JogPanel::follow);
  rebuild();
}

QSlider* JogPanel::slider(int joint) const { return rows_.at(static_cast<std::size_t>(joint)).slider; }
QDoubleSpinBox* JogPanel::spinBox(int joint) const { return rows_.at(static_cast<std::size_t>(joint)).value; }
QString JogPanel::tcpText() const { return tcp_->text(); }

void JogPanel::rebuild() {
  for (const Row& r : rows_) {
    delete r.name;
    delete r.lower;
    delete r.slider;
    delete r.upper;
    delete r.value;
  }
  rows_.clear();
  grid_->removeWidget(tcp_);
  const auto model = doc_->model();
  if (!model) {
    tcp_->clear();
    return;
  }
  const auto& robot = model->robot;
  for (int j = 0; j < robot.dof(); ++j) {
    const auto& l = robot.limits(j);
    const double lo = units::radToDeg(l.lower);
    const double hi = units::radToDeg(l.upper);
    Row r;
    r.name = new QLabel(QString::fromStdString(robot.activeJointNames()[static_cast<std::size_t>(j)]), this);
    r.lower = new QLabel(QString("%1°").arg(lo, 0, 'f', 0), this);
    r.upper = new QLabel(QString("%1°").arg(hi, 0, 'f', 0), this);
    r.lower->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    for (QLabel* lim : {r.lower, r.upper}) lim->setEnabled(false);  // greyed: limits, not values
    r.slider = new QSlider(Qt::Horizontal, this);
    r.slider->setObjectName(QString("joint%1").arg(j + 1));
    r.slider->setRange(static_cast<int>(std::ceil(lo * kSliderSteps)), static_cast<int>(std::floor(hi * kSliderSteps)));
    r.slider->setToolTip(tr("Jog %1 between its limits %2° and %3°").arg(r.name->text()).arg(lo, 0, 'f', 1).arg(hi, 0, 'f', 1));
    r.value = new QDoubleSpinBox(this);
    r.value->setRange(lo, hi);
    r.value->setDecimals(1);
    r.value->setSuffix("°");
    r.value->setKeyboardTracking(false);
    connect(r.slider, &QSlider::valueChanged, this, [this, j](int v) { setJoint(j, units::degToRad(v / kSliderSteps)); });
    connect(r.value, &QDoubleSpinBox::valueChanged, this, [this, j](double v) { setJoint(j, units::degToRad(v)); });
    grid_->addWidget(r.name, j, 0);
    grid_->addWidget(r.lower, j, 1);
    grid_->addWidget(r.slider, j, 2);
    grid_->addWidget(r.upper, j, 3);
    grid_->addWidget(r.value, j, 4);
    rows_.push_back(r);
  }
  grid_->addWidget(tcp_, robot.dof(), 0, 1, 5);
  follow();
}

void JogPanel::setJoint(int joint, double rad) {
  kinematics::JointVector q = doc_->displayedJoints();
  if (joint >= q.size()) return;
  q[joint] = rad;
  doc_->setDisplayedJoints(q);
}

void JogPanel::follow() {
  const auto model = doc_->model();
  const kinematics::JointVector& q = doc_->displayedJoints();
  if (!model || q.size() != jointCount()) return;
  for (int j = 0; j < jointCount(); ++j) {
    const Row& r = rows_[static_cast<std::size_t>(j)];
    const double deg = units::radToDeg(q[j]);
    const QSignalBlocker b1(r.slider);
    const QSignalBlocker b2(r.value);
    if (std::lround(deg * kSliderSteps) != r.slider->value()) r.slider->setValue(static_cast<int>(std::lround(deg * kSliderSteps)));
    if (std::abs(r.value->value() - deg) > 0.05) r.value->setValue(deg);
    const auto& l = model->robot.limits(j);
    const bool outside = q[j] < l.lower - 1e-9 || q[j] > l.upper + 1e-9;
    r.value->setStyleSheet(outside ? "color: #c01010" : "");
  }
  const Eigen::Vector3d p = model->tcpInWorld(q).translation() * 1e3;
  tcp_->setText(tr("TCP %1, %2, %3 mm").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(p.z(), 0, 'f', 1));
}

}  // namespace weldcell::widgets
