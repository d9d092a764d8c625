#include "widgets/registration/CropBoxEditor.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "project/CellPerception.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/registration/CropBoxActor.hpp"
#include "widgets/registration/CropBoxHandle.hpp"
#include "widgets/viewport/Viewport.hpp"

namespace weldcell::widgets {

CropBoxEditor::CropBoxEditor(CellDocument* doc, Viewport* viewport, QWidget* parent)
    : QGroupBox(tr("Crop box"), parent), doc_(doc), viewport_(viewport) {
  if (viewport_) {
    actor_ = std::make_unique<CropBoxActor>(viewport_->renderer());
    handle_ = std::make_unique<CropBoxHandle>(viewport_, [this](const Eigen::AlignedBox3d& box) { setBox(box); });
  }
  auto* form = new QFormLayout(this);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts the fields under their labels
  show_ = new QCheckBox(tr("Show crop box"), this);
  show_->setChecked(false);  // ticked by the first capture or load: the cell's view stays clean until then
  show_->setToolTip(tr("In the 3D view, drag a sphere to move that face of the box, the cube to move the whole box"));
  auto* resetButton = new QPushButton(tr("Reset"), this);
  resetButton->setToolTip(tr("The default crop: 350 mm around the virtual workpiece, above the bench"));
  auto* head = new QHBoxLayout;
  head->addWidget(show_, 1);
  head->addWidget(resetButton);
  form->addRow(head);
  const QString axes[3] = {tr("x"), tr("y"), tr("z")};
  for (int k = 0; k < 3; ++k) {
    auto* row = new QHBoxLayout;
    for (int e = 0; e < 2; ++e) {
      auto* s = new QDoubleSpinBox(this);
      s->setRange(-1e4, 1e4);
      s->setDecimals(0);
      s->setSuffix(tr(" mm"));
      s->setSingleStep(10);
      s->setKeyboardTracking(false);
      extent_[2 * k + e] = s;
      connect(s, &QDoubleSpinBox::valueChanged, this, [this] {
        update3d();
        emit changed();
      });
    }
    row->addWidget(extent_[2 * k]);
    row->addWidget(new QLabel(tr("to"), this));
    row->addWidget(extent_[2 * k + 1]);
    form->addRow(tr("%1 (work frame)").arg(axes[k]), row);
  }
  connect(show_, &QCheckBox::toggled, this, &CropBoxEditor::update3d);
  connect(resetButton, &QPushButton::clicked, this, &CropBoxEditor::reset);
}

CropBoxEditor::~CropBoxEditor() = default;

perception::CropBox CropBoxEditor::crop() const {
  perception::CropBox c;
  if (const auto model = doc_->model()) c.T_world_work = model->cell.T_world_work;
  c.box = Eigen::AlignedBox3d(Eigen::Vector3d(extent_[0]->value(), extent_[2]->value(), extent_[4]->value()) * 1e-3,
                              Eigen::Vector3d(extent_[1]->value(), extent_[3]->value(), extent_[5]->value()) * 1e-3);
  return c;
}

void CropBoxEditor::setBox(const Eigen::AlignedBox3d& box_work) {
  bool moved = false;
  for (int k = 0; k < 3; ++k)
    for (int e = 0; e < 2; ++e) {
      QDoubleSpinBox* s = extent_[2 * k + e];
      const double mm = (e == 0 ? box_work.min()[k] : box_work.max()[k]) * 1e3;
      const QSignalBlocker block(s);  // one update for the six
      const double before = s->value();
      s->setValue(mm);
      moved = moved || s->value() != before;
    }
  if (!moved) return;
  update3d();
  emit changed();
}

void CropBoxEditor::reset() {
  if (const auto model = doc_->model()) setBox(project::defaultCropBox(model->cell, model->workpiece, 0.35).box);
  update3d();
}

void CropBoxEditor::setShown(bool shown) { show_->setChecked(shown); }

void CropBoxEditor::setViewActive(bool active) {
  viewActive_ = active;
  update3d();
}

bool CropBoxEditor::isDrawn() const { return doc_->model() != nullptr && show_->isChecked() && viewActive_; }

void CropBoxEditor::update3d() {
  if (!actor_) return;
  const bool drawn = isDrawn();
  if (doc_->model()) {
    const perception::CropBox c = crop();
    actor_->setBox(c);
    handle_->setBox(c);
  }
  actor_->setVisible(drawn);
  if (handle_->isVisible() != drawn) handle_->setVisible(drawn);
  viewport_->requestRender();
}

}  // namespace weldcell::widgets
