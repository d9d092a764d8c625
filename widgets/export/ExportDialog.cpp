#include "widgets/export/ExportDialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFileDialog>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

#include "common/AtomicFile.hpp"
#include "export/CsvWriter.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"
#include "export/WeldProgramDocument.hpp"
#include "export/WeldProgramRapid.hpp"
#include "export/WeldProgramTable.hpp"
#include "project/WeldProgramPlanner.hpp"

namespace weldcell::widgets {

ExportDialog::ExportDialog(std::shared_ptr<const PlannedPath> path, QWidget* parent)
    : QDialog(parent),
      path_(std::move(path)),
      format_(new QComboBox(this)),
      module_(new QLineEdit(QStringLiteral("WeldCellPath"), this)),
      speed_(new QLineEdit(QStringLiteral("v500"), this)),
      zone_(new QSpinBox(this)),
      verdict_(new QLabel(this)),
      override_(new QCheckBox(tr("Export although the dense check did not pass (recorded in the file)"), this)),
      preview_(new QPlainTextEdit(this)),
      save_(nullptr) {
  setObjectName("ExportDialog");
  weld_ = path_ && path_->weld;
  setWindowTitle(weld_ ? tr("Export Weld Program") : tr("Export Trajectory"));
  if (path_ && path_->model && path_->hasTrajectory() && !weld_) document_ = path_->document();
  format_->setObjectName("format");
  if (weld_) {
    format_->addItem(tr("ABB RAPID with ArcWelding instructions (.mod)"), static_cast<int>(Format::WeldRapid));
    format_->addItem(tr("CSV: every sample, segment, section, TCP (.csv)"), static_cast<int>(Format::WeldCsv));
    format_->addItem(tr("JSON weld program (.json)"), static_cast<int>(Format::WeldJson));
  } else {
    format_->addItem(tr("ABB RAPID module (.mod)"), static_cast<int>(Format::Rapid));
    format_->addItem(tr("CSV: time, joints, TCP (.csv)"), static_cast<int>(Format::Csv));
    format_->addItem(tr("JSON trajectory (.json)"), static_cast<int>(Format::Json));
  }
  if (weld_) module_->setText(QStringLiteral("WeldCellProgram"));
  format_->setToolTip(tr("The file format to write"));
  module_->setToolTip(tr("RAPID module name: letters, digits and '_', at most 32"));
  speed_->setToolTip(tr("RAPID speeddata of every MoveAbsJ, e.g. v500"));
  zone_->setRange(0, 200);
  zone_->setValue(10);
  zone_->setPrefix(QStringLiteral("z"));
  zone_->setToolTip(tr("RAPID zone between weld-section approach points [mm] (approach points are 'fine')"));
  auto* rapid = new QGroupBox(tr("RAPID"), this);
  auto* rapidForm = new QFormLayout(rapid);
  rapidForm->addRow(tr("Module"), module_);
  rapidForm->addRow(tr("Speed"), speed_);
  rapidForm->addRow(tr("Zone"), zone_);
  verdict_->setObjectName("verdict");
  verdict_->setWordWrap(true);
  override_->setObjectName("override");
  override_->setToolTip(tr("Only for trajectories you have checked otherwise: the file says it was forced"));
  preview_->setObjectName("preview");
  preview_->setReadOnly(true);
  preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
  preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  preview_->setMinimumSize(560, 320);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  save_ = buttons->addButton(tr("&Save…"), QDialogButtonBox::AcceptRole);
  save_->setObjectName("save");
  save_->setToolTip(tr("Choose a file and write the trajectory"));
  auto* form = new QFormLayout;
  form->addRow(tr("Format"), format_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(rapid);
  layout->addWidget(verdict_);
  layout->addWidget(override_);
  layout->addWidget(preview_, 1);
  layout->addWidget(buttons);

  if (weld_) speed_->setToolTip(tr("RAPID speeddata of the transitions (MoveAbsJ), e.g. v500; the welds run at the procedure's speed"));
  connect(format_, &QComboBox::currentIndexChanged, this, [this, rapid] {
    rapid->setEnabled(format() == Format::Rapid || format() == Format::WeldRapid);
    refresh();
  });
  connect(module_, &QLineEdit::textChanged, this, &ExportDialog::refresh);
  connect(speed_, &QLineEdit::textChanged, this, &ExportDialog::refresh);
  connect(zone_, &QSpinBox::valueChanged, this, &ExportDialog::refresh);
  connect(override_, &QCheckBox::toggled, this, &ExportDialog::refresh);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  disconnect(buttons, &QDialogButtonBox::accepted, nullptr, nullptr);
  connect(save_, &QPushButton::clicked, this, &ExportDialog::saveWithDialog);
  refresh();
}

ExportDialog::Format ExportDialog::format() const { return static_cast<Format>(format_->currentData().toInt()); }

void ExportDialog::setFormat(Format f) { format_->setCurrentIndex(format_->findData(static_cast<int>(f))); }

void ExportDialog::setOverride(bool force) { override_->setChecked(force); }

QString ExportDialog::suffix(Format f) {
  switch (f) {
    case Format::Rapid: return QStringLiteral("mod");
    case Format::Csv: return QStringLiteral("csv");
    case Format::Json: return QStringLiteral("json");
    case Format::WeldRapid: return QStringLiteral("mod");
    case Format::WeldCsv: return QStringLiteral("csv");
    case Format::WeldJson: return QStringLiteral("json");
  }
  return {};
}

Result<std::string> ExportDialog::text() const {
  if (!path_ || !path_->hasTrajectory()) return Error::invalid(tr("there is no planned trajectory to export").toStdString());
  const bool force = override_->isChecked();
  switch (format()) {
    case Format::Rapid: {
      exporting::RapidOptions o;
      o.moduleName = module_->text().toStdString();
      o.speed = speed_->text().toStdString();
      o.zone = zone_->value();
      o.force = force;
      return exporting::writeRapid(document_, o);
    }
    case Format::Csv: return exporting::writeCsv(document_, force);
    case Format::Json: return exporting::writeJsonTrajectory(document_, force);
    case Format::WeldRapid:
    case Format::WeldCsv:
    case Format::WeldJson: {
      if (!path_->weld || !path_->model) return Error::invalid(tr("there is no planned weld program to export").toStdString());
      auto doc = exporting::makeWeldProgramDocument(path_->model->robot, path_->weld->program);
      if (format() == Format::WeldCsv) return exporting::writeWeldCsv(std::move(doc), force);
      if (format() == Format::WeldJson) return exporting::writeWeldJson(std::move(doc), force);
      exporting::WeldRapidOptions o;
      o.moduleName = module_->text().toStdString();
      o.transitionSpeed = speed_->text().toStdString();
      o.transitionZone = zone_->value();
      o.force = force;
      return exporting::writeWeldRapid(std::move(doc), o);
    }
  }
  return Error::invalid("unknown format");
}

void ExportDialog::refresh() {
  const bool passed = weld_ ? path_->passed() : document_.check.performed && document_.check.passed;
  QString summary = QString::fromStdString(weld_ ? path_->verdict() : document_.check.summary);
  if (weld_ && !path_->weld->program.speedIssues.empty())
    summary += QStringLiteral("; ") + QString::fromStdString(path_->weld->program.speedIssues.front());
  verdict_->setText(passed ? tr("Dense check passed: %1").arg(summary) : tr("Dense check did not pass: %1").arg(summary));
  verdict_->setStyleSheet(passed ? "color: #2a9a3c;" : "color: #d03030; font-weight: bold;");
  override_->setVisible(!passed);
  const auto t = text();
  if (t) {
    preview_->setPlainText(QString::fromStdString(*t));
  } else {
    preview_->setPlainText(tr("Refused: %1").arg(QString::fromStdString(t.error().message)));
  }
  save_->setEnabled(t.ok());
}

bool ExportDialog::exportTo(const QString& file, QString* error) {
  const auto t = text();
  if (!t) {
    if (error) *error = QString::fromStdString(t.error().message);
    return false;
  }
  if (auto st = writeFileAtomically(file.toStdString(), *t); !st) {
    if (error) *error = QString::fromStdString(st.error().message);
    return false;
  }
  return true;
}

void ExportDialog::saveWithDialog() {
  QSettings settings;
  const QString dir = settings.value("export/lastDir").toString();
  const QString ext = suffix(format());
  const QString file = QFileDialog::getSaveFileName(this, weld_ ? tr("Export weld program") : tr("Export trajectory"),
                                                    dir + (weld_ ? "/weldcell_program." : "/weldcell_path.") + ext,
                                                    tr("%1 files (*.%2)").arg(ext.toUpper(), ext));
  if (file.isEmpty()) return;
  QString error;
  if (!exportTo(file, &error)) {
    QMessageBox::warning(this, tr("Cannot export"), tr("%1: %2").arg(file, error));
    return;
  }
  settings.setValue("export/lastDir", QFileInfo(file).absolutePath());
  accept();
}

}  // namespace weldcell::widgets
