#include "widgets/weld/RotationMapPanel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "project/WeldProgramPlanner.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/weld/RotationMapWidget.hpp"
#include "widgets/weld/WeldJobs.hpp"
#include "widgets/weld/WeldStatusText.hpp"
#include "widgets/weld/WeldWorkbench.hpp"

namespace weldcell::widgets {
RotationMapPanel::RotationMapPanel(WeldWorkbench* workbench, QWidget* parent)
    : QWidget(parent),
      workbench_(workbench),
      section_(new QComboBox(this)),
      map_(new RotationMapWidget(this)),
      optimise_(new QPushButton(tr("&Optimise"), this)),
      hint_(new QLabel(this)) {
  setObjectName("RotationMapPanel");
  section_->setObjectName("mapSection");
  section_->setToolTip(tr("The section and pass whose map is shown"));
  optimise_->setObjectName("optimise");
  optimise_->setToolTip(tr("Drop the operator's curve: the optimiser chooses the rotation again"));
  hint_->setText(tr("Drag a point to turn the torch; double-click adds one, right-click removes one"));
  hint_->setToolTip(tr("Drag a control point up or down to turn the torch about its axis, sideways to move it "
                       "along the seam; double-click adds a point, right-click removes one."));
  auto* top = new QHBoxLayout;  // one row above the map: the dock shares the plots' height
  top->addWidget(new QLabel(tr("Section"), this));
  top->addWidget(section_, 1);
  top->addWidget(hint_);
  top->addWidget(optimise_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(top);
  layout->addWidget(map_, 1);

  connect(workbench_, &WeldWorkbench::previewChanged, this, &RotationMapPanel::refresh);
  connect(workbench_, &WeldWorkbench::sectionChanged, this, &RotationMapPanel::refresh);
  connect(section_, &QComboBox::activated, this, [this](int i) {
    const QStringList key = section_->itemData(i).toStringList();
    if (key.size() == 2) workbench_->setSection(key[0].toStdString(), key[1].toInt());
  });
  connect(optimise_, &QPushButton::clicked, workbench_, &WeldWorkbench::optimise);
  connect(map_, &RotationMapWidget::curveDragged, this, &RotationMapPanel::onDragged);
  connect(map_, &RotationMapWidget::curveEdited, this, &RotationMapPanel::onEdited);
  connect(map_, &RotationMapWidget::pointHovered, this, &RotationMapPanel::showPoint);
  refresh();
}

void RotationMapPanel::refresh() {
  const auto preview = workbench_->preview();
  {
    const QSignalBlocker block(section_);
    section_->clear();
    if (preview) {
      for (const auto& w : preview->welds) {
        const QString label = tr("%1, pass %2").arg(QString::fromStdString(w.id)).arg(w.pass + 1);
        section_->addItem(label, QStringList{QString::fromStdString(w.id), QString::number(w.pass)});
        if (w.id == workbench_->section() && w.pass == workbench_->pass()) section_->setCurrentIndex(section_->count() - 1);
      }
    }
    if (workbench_->section().empty()) section_->setCurrentIndex(-1);
  }
  const auto* w = workbench_->currentWeld();
  const auto model = workbench_->document()->model();
  weld::RotationCurve stored;
  if (w != nullptr && model) {
    const auto& curves = model->cell.workpiece.rotationCurves;
    if (const auto it = curves.find(w->id); it != curves.end()) stored = it->second;
  }
  QString empty;
  if (!model) empty = tr("Open a project to program its welds.");
  else if (preview && !preview->message.empty() && preview->welds.empty()) empty = QString::fromStdString(preview->message);
  else if (!workbench_->section().empty() && !w) empty = tr("Computing the map of %1…").arg(QString::fromStdString(workbench_->section()));
  else empty = tr("Double-click a section in the Program dock to see its optimisation map.");
  map_->setWeld(preview, w, stored, empty);
  accepted_ = map_->curve();
  acceptedIsOperator_ = map_->isOperatorCurve();
  optimise_->setEnabled(!stored.empty());
}

void RotationMapPanel::showPoint(int point) {
  const auto* w = map_->weld();
  if (w == nullptr) return;
  emit torchAt(QString::fromStdString(w->id), w->pass, point);
  if (point < 0) return;
  for (const auto& piece : w->solution.pieces)
    if (point >= piece.first && point <= piece.last)
      workbench_->document()->setDisplayedJoints(piece.q[static_cast<std::size_t>(point - piece.first)]);
}

void RotationMapPanel::onDragged(const weld::RotationCurve& curve, int point) {
  const auto* w = map_->weld();
  if (w == nullptr) return;
  const auto followed = workbench_->follow(curve);
  if (!followed) {
    map_->setCurve(accepted_, acceptedIsOperator_);
    emit statusMessage(tr("Rotation curve refused: %1").arg(QString::fromStdString(followed.error().message)));
    return;
  }
  accepted_ = curve;
  acceptedIsOperator_ = true;
  map_->setChosen(followed->columns(static_cast<int>(w->path.points.size())), weldSolutionText(followed->message));
  if (point >= 0 && !followed->pieces.empty()) {
    const auto& piece = followed->pieces.front();
    if (point >= piece.first && point <= piece.last)
      workbench_->document()->setDisplayedJoints(piece.q[static_cast<std::size_t>(point - piece.first)]);
    emit torchAt(QString::fromStdString(w->id), w->pass, point);
  }
}

void RotationMapPanel::onEdited(const weld::RotationCurve& curve) {
  if (!workbench_->commitCurve(curve)) {
    map_->setCurve(accepted_, acceptedIsOperator_);
    const auto* w = map_->weld();
    if (w != nullptr) {  // back to what the stored curve (or the optimiser) welds
      const auto model = workbench_->document()->model();
      const auto& curves = model->cell.workpiece.rotationCurves;
      const auto it = curves.find(w->id);
      if (it != curves.end()) {
        if (const auto f = workbench_->follow(it->second)) map_->setChosen(f->columns(static_cast<int>(w->path.points.size())), weldSolutionText(f->message));
      } else {
        map_->setChosen(w->solution.columns(static_cast<int>(w->path.points.size())), weldSolutionText(w->solution.message));
      }
    }
  }
}

}  // namespace weldcell::widgets
