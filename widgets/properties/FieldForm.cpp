#include "widgets/properties/FieldForm.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <cmath>
#include <memory>

#include "common/Units.hpp"
#include "widgets/document/CellDocument.hpp"

namespace weldcell::widgets {

FieldForm::FieldForm(CellDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc), layout_(new QFormLayout(this)) {
  layout_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  layout_->setLabelAlignment(Qt::AlignRight);
  layout_->setContentsMargins(6, 6, 6, 6);
  layout_->setVerticalSpacing(3);
}

void FieldForm::clear() {
  fields_.clear();
  choices_.clear();
  while (layout_->rowCount() > 0) layout_->removeRow(0);
}

void FieldForm::addHeading(const QString& title) {
  auto* label = new QLabel(QString("<b>%1</b>").arg(title.toHtmlEscaped()), this);
  label->setContentsMargins(0, layout_->rowCount() > 0 ? 8 : 0, 0, 0);
  layout_->addRow(label);
}

void FieldForm::addText(const QString& label, const QString& text) {
  auto* value = new QLabel(text, this);
  value->setTextInteractionFlags(Qt::TextSelectableByMouse);
  value->setWordWrap(true);
  layout_->addRow(label, value);
}

QDoubleSpinBox* FieldForm::addField(const QString& label, const QString& unit, double min, double max, int decimals,
                                    double scale, Getter get, Setter set, const QString& undoText) {
  auto* box = new QDoubleSpinBox(this);
  box->setObjectName(label);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSingleStep(decimals == 0 ? 1.0 : std::pow(10.0, -std::min(decimals, 1)));
  if (!unit.isEmpty()) box->setSuffix(" " + unit);
  box->setKeyboardTracking(false);  // typed values commit on Enter or focus-out
  box->setAccelerated(true);
  box->setToolTip(undoText);
  auto merge = std::make_shared<int>(-1);  // one undo step per gesture on this box
  connect(box, &QDoubleSpinBox::valueChanged, this, [this, set, scale, merge, undoText](double shown) {
    const auto model = doc_->model();
    if (!model) return;
    project::Cell cell = model->cell;
    set(cell, shown / scale);
    if (*merge < 0) *merge = doc_->newMergeId();
    if (!doc_->applyCellEdit(undoText, std::move(cell), *merge)) refresh();
  });
  connect(box, &QDoubleSpinBox::editingFinished, this, [merge] { *merge = -1; });
  layout_->addRow(label, box);
  fields_.push_back({label, box, scale, std::move(get)});
  if (const auto model = doc_->model()) {
    const QSignalBlocker block(box);
    box->setValue(scale * fields_.back().get(model->cell));
  }
  return box;
}

QComboBox* FieldForm::addChoice(const QString& label, const QStringList& items, ChoiceGetter get, ChoiceSetter set,
                                const QString& undoText) {
  auto* box = new QComboBox(this);
  box->setObjectName(label);
  box->addItems(items);
  box->setToolTip(undoText);
  connect(box, &QComboBox::activated, this, [this, set, undoText](int index) {
    const auto model = doc_->model();
    if (!model) return;
    project::Cell cell = model->cell;
    set(cell, index);
    if (!doc_->applyCellEdit(undoText, std::move(cell))) refresh();
  });
  layout_->addRow(label, box);
  choices_.push_back({box, std::move(get)});
  refresh();
  return box;
}

void FieldForm::addWidget(const QString& label, QWidget* widget) {
  widget->setParent(this);
  if (label.isEmpty())
    layout_->addRow(widget);
  else
    layout_->addRow(label, widget);
}

void FieldForm::addPose(const QString& undoText, PoseGetter get, PoseSetter set) {
  const QString names[6] = {tr("x"), tr("y"), tr("z"), tr("roll"), tr("pitch"), tr("yaw")};
  for (int k = 0; k < 6; ++k) {
    const bool angle = k >= 3;
    const auto component = [get, k](const project::Cell& c) {
      const geometry::Pose T = get(c);
      if (k < 3) return T.translation()[k];
      return geometry::rpyFromRotation(T.linear())[k - 3];
    };
    const auto setComponent = [get, set, k](project::Cell& c, double v) {
      const geometry::Pose T = get(c);
      Eigen::Vector3d xyz = T.translation();
      Eigen::Vector3d rpy = geometry::rpyFromRotation(T.linear());
      (k < 3 ? xyz[k] : rpy[k - 3]) = v;
      set(c, geometry::poseFromXyzRpy(xyz, rpy));
    };
    if (angle)
      addField(names[k], tr("°"), -180.0, 180.0, 2, units::radToDeg(1.0), component, setComponent, undoText)->setWrapping(true);
    else
      addField(names[k], tr("mm"), -1e5, 1e5, 1, 1e3, component, setComponent, undoText);
  }
}

void FieldForm::refresh() {
  const auto model = doc_->model();
  if (!model) return;
  for (const Field& f : fields_) {
    const double v = f.scale * f.get(model->cell);
    if (std::abs(f.box->value() - v) < 0.5 * std::pow(10.0, -f.box->decimals())) continue;
    const QSignalBlocker block(f.box);
    f.box->setValue(v);
  }
  for (const Choice& c : choices_) {
    const QSignalBlocker block(c.box);
    c.box->setCurrentIndex(c.get(model->cell));
  }
}

QDoubleSpinBox* FieldForm::field(const QString& label) const {
  for (const Field& f : fields_)
    if (f.label == label) return f.box;
  return nullptr;
}

}  // namespace weldcell::widgets
