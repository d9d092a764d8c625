#include "widgets/properties/PropertiesPanel.hpp"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include "common/Units.hpp"
#include "project/WorkpiecePose.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/properties/FieldForm.hpp"
#include "widgets/properties/ProcedureFields.hpp"

namespace weldcell::widgets {
namespace {

using project::Cell;
using Kind = ObjectRef::Kind;
constexpr double kMm = 1e3;
const double kDeg = units::radToDeg(1.0);

std::size_t at(int i) { return static_cast<std::size_t>(i); }

}  // namespace

PropertiesPanel::PropertiesPanel(CellDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), title_(new QLabel(this)), scroll_(new QScrollArea(this)), form_(new FieldForm(doc, this)) {
  setObjectName("PropertiesPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  title_->setWordWrap(true);
  title_->setMargin(4);
  layout->addWidget(title_);
  scroll_->setWidget(form_);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  layout->addWidget(scroll_, 1);
  connect(doc_->selection(), &CellSelection::changed, this, &PropertiesPanel::rebuild);
  connect(doc_, &CellDocument::modelReset, this, &PropertiesPanel::rebuild);
  connect(doc_, &CellDocument::modelChanged, this, &PropertiesPanel::onModelChanged);
  rebuild();
}

QString PropertiesPanel::title() const { return title_->text(); }

QString PropertiesPanel::structureKey() const {
  const auto model = doc_->model();
  const ObjectRef& s = doc_->selection()->current();
  if (!model) return {};
  QString key = QString("%1/%2").arg(static_cast<int>(s.kind)).arg(s.index);
  if (s.kind == Kind::Workpiece && model->cell.workpiece.joint)
    key += QString("/joint%1/%2").arg(static_cast<int>(model->cell.workpiece.joint->type)).arg(model->cell.workpiece.joint->braces.size());
  if (s.kind == Kind::Workpiece) key += procedureStructureKey(*doc_, {});
  if (s.kind == Kind::Section && s.validIn(model->cell) && s.index < static_cast<int>(model->sections.size()))
    key += procedureStructureKey(*doc_, project::sectionId(model->sections[at(s.index)]));
  if (s.kind == Kind::Fixture && s.validIn(model->cell)) key += QString("/shape%1").arg(static_cast<int>(model->cell.fixtures[at(s.index)].shape));
  return key;
}

void PropertiesPanel::onModelChanged() {
  if (structureKey() != shownKey_) {
    rebuild();
    return;
  }
  form_->refresh();
}

void PropertiesPanel::rebuild() {
  form_->clear();
  shownKey_ = structureKey();
  const auto model = doc_->model();
  const ObjectRef s = doc_->selection()->current();
  if (!model || s.isNone() || !s.validIn(model->cell)) {
    title_->setText(model ? tr("Select an object in the scene tree or the 3D view.") : tr("Open a project to edit its cell."));
    title_->setEnabled(false);
    return;
  }
  title_->setEnabled(true);
  const Cell& cell = model->cell;
  switch (s.kind) {
    case Kind::Robot:
      title_->setText(tr("<b>Robot</b> %1").arg(QString::fromStdString(model->robot.name)));
      form_->addHeading(tr("Base pose"));
      form_->addPose(tr("Move robot base"), [](const Cell& c) { return c.robot.T_world_base; },
                     [](Cell& c, const geometry::Pose& T) { c.robot.T_world_base = T; });
      if (cell.robot.pedestal) {
        form_->addHeading(tr("Pedestal"));
        const QString axes[3] = {tr("length x"), tr("width y"), tr("height z")};
        for (int k = 0; k < 3; ++k)
          form_->addField(axes[k], tr("mm"), 10, 1e4, 0, kMm, [k](const Cell& c) { return c.robot.pedestal.value_or(Eigen::Vector3d::Zero())[k]; },
                          [k](Cell& c, double v) {
                            if (c.robot.pedestal) (*c.robot.pedestal)[k] = v;
                          },
                          tr("Resize pedestal"));
      }
      break;
    case Kind::Workbench: {
      title_->setText(tr("<b>Workbench</b>"));
      form_->addHeading(tr("Pose of the box centre"));
      form_->addPose(tr("Move workbench"), [](const Cell& c) { return c.workbench.T_world_bench; },
                     [](Cell& c, const geometry::Pose& T) { c.workbench.T_world_bench = T; });
      form_->addHeading(tr("Size"));
      const QString axes[3] = {tr("length x"), tr("width y"), tr("height z")};
      for (int k = 0; k < 3; ++k)
        form_->addField(axes[k], tr("mm"), 10, 1e4, 0, kMm, [k](const Cell& c) { return c.workbench.size[k]; },
                        [k](Cell& c, double v) { c.workbench.size[k] = v; }, tr("Resize workbench"));
      break;
    }
    case Kind::Workpiece: buildWorkpiece(); break;
    case Kind::Fixture: buildFixture(s.index); break;
    case Kind::Sensor: buildSensor(s.index); break;
    case Kind::Goal: {
      const int i = s.index;
      title_->setText(tr("<b>Goal</b> %1").arg(QString::fromStdString(cell.goals[at(i)].name).toHtmlEscaped()));
      if (const auto& src = cell.goals[at(i)].source)
        form_->addText(tr("From"), tr("brace %1, section %2").arg(src->brace).arg(src->section));
      form_->addHeading(tr("TCP pose"));
      form_->addPose(tr("Move goal"), [i](const Cell& c) { return c.goals[at(i)].T_world_tcp; },
                     [i](Cell& c, const geometry::Pose& T) { c.goals[at(i)].T_world_tcp = T; });
      break;
    }
    case Kind::Section: buildSection(s.index); break;
    case Kind::None: break;
  }
}

void PropertiesPanel::buildSection(int i) {
  const auto model = doc_->model();
  if (i < 0 || i >= static_cast<int>(model->sections.size())) return;
  const auto& section = model->sections[at(i)];
  const std::string id = project::sectionId(section);
  title_->setText(tr("<b>Weld section</b> %1").arg(QString::fromStdString(id).toHtmlEscaped()));
  form_->addText(tr("Brace"), QString::number(section.brace));
  addProcedureFields(form_, doc_, id);
}

void PropertiesPanel::buildWorkpiece() {
  const Cell& cell = doc_->model()->cell;
  title_->setText(tr("<b>Workpiece</b> %1").arg(QString::fromStdString(cell.workpiece.name).toHtmlEscaped()));
  form_->addHeading(tr("Pose"));
  form_->addPose(tr("Move workpiece"), [](const Cell& c) { return c.workpiece.T_world_part; },
                 [](Cell& c, const geometry::Pose& T) { project::setWorkpiecePose(c, T); });
  if (!cell.workpiece.joint) {
    form_->addText(tr("Mesh"), QString::fromStdString(cell.workpiece.mesh.string()));
    return;
  }
  const auto& joint = *cell.workpiece.joint;
  form_->addHeading(tr("Tubular %1 joint: chord").arg(QString::fromUtf8(geometry::toString(joint.type).data())));
  const QString jointEdit = tr("Edit joint parameters");
  using J = geometry::TubularJointParameters;
  auto jointField = [&](const QString& label, double min, double max, double J::*member) {
    form_->addField(label, tr("mm"), min, max, 1, kMm, [member](const Cell& c) { return (*c.workpiece.joint).*member; },
                    [member](Cell& c, double v) { (*c.workpiece.joint).*member = v; }, jointEdit);
  };
  jointField(tr("outer diameter D"), 10, 5000, &J::chordOuterDiameter);
  jointField(tr("wall T"), 1, 500, &J::chordWallThickness);
  jointField(tr("length L"), 50, 20000, &J::chordLength);
  if (joint.type == geometry::TubularJointType::K) jointField(tr("gap g"), 1, 2000, &J::gap);
  using B = geometry::BraceParameters;
  for (std::size_t b = 0; b < joint.braces.size(); ++b) {
    form_->addHeading(tr("Brace %1").arg(b));
    auto braceField = [&](const QString& label, const QString& unit, double min, double max, double scale, double B::*member) {
      form_->addField(label, unit, min, max, 1, scale, [b, member](const Cell& c) { return c.workpiece.joint->braces[b].*member; },
                      [b, member](Cell& c, double v) { c.workpiece.joint->braces[b].*member = v; }, jointEdit);
    };
    braceField(tr("outer diameter d"), tr("mm"), 10, 5000, kMm, &B::outerDiameter);
    braceField(tr("wall t"), tr("mm"), 1, 500, kMm, &B::wallThickness);
    braceField(tr("length"), tr("mm"), 50, 20000, kMm, &B::length);
    braceField(tr("angle θ"), tr("°"), 10, 90, kDeg, &B::angle);
    if (joint.type != geometry::TubularJointType::K) braceField(tr("position x"), tr("mm"), -10000, 10000, kMm, &B::position);
  }
  form_->addHeading(tr("Weld sections"));
  const QString sectionEdit = tr("Edit weld sections");
  form_->addField(tr("sections per brace"), {}, 1, 64, 0, 1.0,
                  [](const Cell& c) { return static_cast<double>(c.workpiece.sections.sectionsPerBrace); },
                  [](Cell& c, double v) { c.workpiece.sections.sectionsPerBrace = static_cast<int>(std::lround(v)); }, sectionEdit);
  using S = geometry::WeldSectionSettings;
  auto sectionField = [&](const QString& label, const QString& unit, double min, double max, double scale, double S::*member) {
    form_->addField(label, unit, min, max, 1, scale, [member](const Cell& c) { return c.workpiece.sections.*member; },
                    [member](Cell& c, double v) { c.workpiece.sections.*member = v; }, sectionEdit);
  };
  sectionField(tr("stand-off"), tr("mm"), 0, 200, kMm, &S::standoff);
  sectionField(tr("work angle"), tr("°"), -89, 89, kDeg, &S::workAngle);
  sectionField(tr("travel angle"), tr("°"), -89, 89, kDeg, &S::travelAngle);
  addProcedureFields(form_, doc_, {});
}

void PropertiesPanel::buildFixture(int i) {
  const auto& f = doc_->model()->cell.fixtures[at(i)];
  title_->setText(tr("<b>Fixture</b> %1").arg(QString::fromStdString(f.name).toHtmlEscaped()));
  form_->addHeading(tr("Pose"));
  form_->addPose(tr("Move fixture"), [i](const Cell& c) { return c.fixtures[at(i)].T_world_fixture; },
                 [i](Cell& c, const geometry::Pose& T) { c.fixtures[at(i)].T_world_fixture = T; });
  if (f.shape == project::Fixture::Shape::Mesh) {
    form_->addText(tr("Mesh"), QString::fromStdString(f.mesh.string()));
    return;
  }
  form_->addHeading(tr("Box size"));
  const QString axes[3] = {tr("size x"), tr("size y"), tr("size z")};
  for (int k = 0; k < 3; ++k)
    form_->addField(axes[k], tr("mm"), 1, 1e4, 1, kMm, [i, k](const Cell& c) { return c.fixtures[at(i)].boxSize[k]; },
                    [i, k](Cell& c, double v) { c.fixtures[at(i)].boxSize[k] = v; }, tr("Resize fixture"));
}

void PropertiesPanel::buildSensor(int i) {
  const auto& s = doc_->model()->cell.sensors[at(i)];
  title_->setText(tr("<b>Sensor</b> %1").arg(QString::fromStdString(s.name).toHtmlEscaped()));
  form_->addHeading(tr("Pose (optical frame: z forward, y down)"));
  form_->addPose(tr("Move sensor"), [i](const Cell& c) { return c.sensors[at(i)].T_world_sensor; },
                 [i](Cell& c, const geometry::Pose& T) { c.sensors[at(i)].T_world_sensor = T; });
  form_->addHeading(tr("Intrinsics"));
  const QString edit = tr("Edit sensor intrinsics");
  using I = perception::Intrinsics;
  auto px = [&](const QString& label, double I::*member) {
    form_->addField(label, tr("px"), 1, 1e5, 1, 1.0, [i, member](const Cell& c) { return c.sensors[at(i)].intrinsics.*member; },
                    [i, member](Cell& c, double v) { c.sensors[at(i)].intrinsics.*member = v; }, edit);
  };
  auto size = [&](const QString& label, int I::*member) {
    form_->addField(label, tr("px"), 8, 8192, 0, 1.0,
                    [i, member](const Cell& c) { return static_cast<double>(c.sensors[at(i)].intrinsics.*member); },
                    [i, member](Cell& c, double v) { c.sensors[at(i)].intrinsics.*member = static_cast<int>(std::lround(v)); },
                    edit);
  };
  size(tr("width"), &I::width);
  size(tr("height"), &I::height);
  px(tr("fx"), &I::fx);
  px(tr("fy"), &I::fy);
  px(tr("cx"), &I::cx);
  px(tr("cy"), &I::cy);
  auto range = [&](const QString& label, double I::*member) {
    form_->addField(label, tr("m"), 0.05, 50, 2, 1.0, [i, member](const Cell& c) { return c.sensors[at(i)].intrinsics.*member; },
                    [i, member](Cell& c, double v) { c.sensors[at(i)].intrinsics.*member = v; }, edit);
  };
  range(tr("min range"), &I::minRange);
  range(tr("max range"), &I::maxRange);
}

}  // namespace weldcell::widgets
