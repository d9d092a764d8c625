#include "widgets/properties/ProcedureFields.hpp"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "common/Units.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/properties/FieldForm.hpp"

namespace weldcell::widgets {
namespace {

using project::Cell;
constexpr double kMm = 1e3;
const double kDeg = units::radToDeg(1.0);

/// The translation context of the procedure rows (free functions have no ProcedureFields::tr()).
class ProcedureFields {
  Q_DECLARE_TR_FUNCTIONS(ProcedureFields)
};

/// The procedure an edit changes: the section's override (made from the workpiece's on the
/// first edit) or the workpiece's.
weld::WeldProcedure& edited(Cell& c, const std::string& section) {
  if (section.empty()) return c.workpiece.procedure;
  auto it = c.workpiece.sectionProcedures.find(section);
  if (it == c.workpiece.sectionProcedures.end()) it = c.workpiece.sectionProcedures.emplace(section, c.workpiece.procedure).first;
  return it->second;
}

const weld::WeldProcedure& shown(const Cell& c, const std::string& section) {
  return section.empty() ? c.workpiece.procedure : c.workpiece.procedureFor(section);
}

}  // namespace

QString procedureStructureKey(const CellDocument& doc, const std::string& section) {
  const auto model = doc.model();
  if (!model) return {};
  const auto& wp = model->cell.workpiece;
  return QString("/proc%1/%2").arg(shown(model->cell, section).passes.size()).arg(wp.sectionProcedures.count(section));
}

void addProcedureFields(FieldForm* form, CellDocument* doc, const std::string& section) {
  const auto model = doc->model();
  if (!model) return;
  const bool overridden = !section.empty() && model->cell.workpiece.sectionProcedures.count(section) > 0;
  const QString undo = section.empty() ? ProcedureFields::tr("Edit weld procedure")
                                       : ProcedureFields::tr("Edit weld procedure of %1").arg(QString::fromStdString(section));
  form->addHeading(section.empty() ? ProcedureFields::tr("Weld procedure (every section)") : ProcedureFields::tr("Weld procedure"));
  if (!section.empty()) {
    auto* row = new QWidget;
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto* note = new QLabel(overridden ? ProcedureFields::tr("<b>Override</b> of this section") : ProcedureFields::tr("The workpiece's (an edit overrides it here)"));
    note->setObjectName("procedureSource");
    note->setWordWrap(true);
    h->addWidget(note, 1);
    if (overridden) {
      auto* reset = new QPushButton(ProcedureFields::tr("Use the Workpiece's"));
      reset->setObjectName("resetProcedure");
      reset->setToolTip(ProcedureFields::tr("Remove this section's override"));
      QObject::connect(reset, &QPushButton::clicked, form, [doc, section] {
        const auto m = doc->model();
        if (!m) return;
        Cell c = m->cell;
        c.workpiece.sectionProcedures.erase(section);
        doc->applyCellEdit(ProcedureFields::tr("Use the workpiece's procedure for %1").arg(QString::fromStdString(section)), std::move(c));
      });
      h->addWidget(reset);
    }
    form->addWidget(ProcedureFields::tr("Source"), row);
  }
  using P = weld::WeldProcedure;
  auto field = [&](const QString& label, const QString& unit, double min, double max, int decimals, double scale, double P::*member) {
    form->addField(label, unit, min, max, decimals, scale, [section, member](const Cell& c) { return shown(c, section).*member; },
                   [section, member](Cell& c, double v) { edited(c, section).*member = v; }, undo);
  };
  field(ProcedureFields::tr("travel speed"), ProcedureFields::tr("mm/s"), 0.1, 100, 1, kMm, &P::travelSpeed);
  field(ProcedureFields::tr("torch stand-off"), ProcedureFields::tr("mm"), 1, 60, 1, kMm, &P::standoff);
  form->addText(ProcedureFields::tr("work angle rule"), ProcedureFields::tr("bisector of the local dihedral angle Ψ"));
  field(ProcedureFields::tr("work angle offset"), ProcedureFields::tr("°"), -45, 45, 1, kDeg, &P::workAngleOffset);
  field(ProcedureFields::tr("torch travel angle"), ProcedureFields::tr("°"), -44, 44, 1, kDeg, &P::travelAngle);
  field(ProcedureFields::tr("approach distance"), ProcedureFields::tr("mm"), 1, 500, 0, kMm, &P::approachDistance);
  field(ProcedureFields::tr("retract distance"), ProcedureFields::tr("mm"), 1, 500, 0, kMm, &P::retractDistance);
  field(ProcedureFields::tr("approach speed"), ProcedureFields::tr("mm/s"), 1, 2000, 0, kMm, &P::approachSpeed);
  field(ProcedureFields::tr("path spacing"), ProcedureFields::tr("mm"), 0.5, 50, 1, kMm, &P::pathSpacing);

  form->addHeading(ProcedureFields::tr("Weave"));
  form->addChoice(ProcedureFields::tr("weave shape"), {ProcedureFields::tr("none"), ProcedureFields::tr("zigzag"), ProcedureFields::tr("triangle")},
                  [section](const Cell& c) { return static_cast<int>(shown(c, section).weave.shape); },
                  [section](Cell& c, int i) {
                    auto& w = edited(c, section).weave;
                    w.shape = static_cast<weld::WeaveShape>(i);
                    if (w.shape != weld::WeaveShape::None && w.frequency <= 0.0) w.frequency = 1.0;  // valid at once
                    if (w.shape != weld::WeaveShape::None && w.width <= 0.0) w.width = 0.004;
                  },
                  undo);
  using W = weld::Weave;
  auto weave = [&](const QString& label, const QString& unit, double max, int decimals, double scale, double W::*member) {
    form->addField(label, unit, 0, max, decimals, scale, [section, member](const Cell& c) { return shown(c, section).weave.*member; },
                   [section, member](Cell& c, double v) { edited(c, section).weave.*member = v; }, undo);
  };
  weave(ProcedureFields::tr("weave width"), ProcedureFields::tr("mm"), 50, 1, kMm, &W::width);
  weave(ProcedureFields::tr("weave frequency"), ProcedureFields::tr("Hz"), 20, 1, 1.0, &W::frequency);
  weave(ProcedureFields::tr("weave dwell"), ProcedureFields::tr("s"), 5, 2, 1.0, &W::dwell);

  const auto& passes = shown(model->cell, section).passes;
  using Pass = weld::WeldPass;
  for (std::size_t k = 0; k < passes.size(); ++k) {
    form->addHeading(ProcedureFields::tr("Pass %1").arg(k + 1));
    auto pass = [&](const QString& label, const QString& unit, double min, double max, double scale, double Pass::*member) {
      form->addField(ProcedureFields::tr("pass %1 %2").arg(k + 1).arg(label), unit, min, max, 1, scale,
                     [section, k, member](const Cell& c) {
                       const auto& ps = shown(c, section).passes;
                       return k < ps.size() ? ps[k].*member : 0.0;
                     },
                     [section, k, member](Cell& c, double v) {
                       auto& ps = edited(c, section).passes;
                       if (k < ps.size()) ps[k].*member = v;
                     },
                     undo);
    };
    pass(ProcedureFields::tr("lateral offset"), ProcedureFields::tr("mm"), -50, 50, kMm, &Pass::lateralOffset);
    pass(ProcedureFields::tr("normal offset"), ProcedureFields::tr("mm"), 0, 50, kMm, &Pass::normalOffset);
    pass(ProcedureFields::tr("work angle offset"), ProcedureFields::tr("°"), -45, 45, kDeg, &Pass::workAngleOffset);
  }
  auto* buttons = new QWidget;
  auto* h = new QHBoxLayout(buttons);
  h->setContentsMargins(0, 0, 0, 0);
  auto* add = new QPushButton(ProcedureFields::tr("Add Pass"));
  add->setObjectName("addPass");
  add->setToolTip(ProcedureFields::tr("A pass over the last one: 2 mm further out of the groove"));
  auto* remove = new QPushButton(ProcedureFields::tr("Remove Last Pass"));
  remove->setObjectName("removePass");
  remove->setEnabled(passes.size() > 1);
  h->addWidget(add);
  h->addWidget(remove);
  h->addStretch(1);
  QObject::connect(add, &QPushButton::clicked, form, [doc, section, undo] {
    const auto m = doc->model();
    if (!m) return;
    Cell c = m->cell;
    auto& ps = edited(c, section).passes;
    weld::WeldPass next = ps.empty() ? weld::WeldPass{} : ps.back();
    next.normalOffset += 0.002;
    ps.push_back(next);
    doc->applyCellEdit(ProcedureFields::tr("Add weld pass"), std::move(c));
  });
  QObject::connect(remove, &QPushButton::clicked, form, [doc, section] {
    const auto m = doc->model();
    if (!m) return;
    Cell c = m->cell;
    auto& ps = edited(c, section).passes;
    if (ps.size() <= 1) return;
    ps.pop_back();
    doc->applyCellEdit(ProcedureFields::tr("Remove weld pass"), std::move(c));
  });
  form->addWidget(QString(), buttons);
}

}  // namespace weldcell::widgets
