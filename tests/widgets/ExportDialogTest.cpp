// The export dialog writes what the core writers write, previews the RAPID text and refuses a
// trajectory that failed the dense check unless the override is ticked (recorded in the file).
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "export/CsvWriter.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"
#include "widgets/export/ExportDialog.hpp"
#include "widgets/planning/PlanJob.hpp"

using namespace weldcell;
using weldcell::widgets::ExportDialog;
using weldcell::widgets::PlannedPath;

namespace {

std::shared_ptr<const PlannedPath> path(double j2) {
  const auto model = test::demoCellModel();
  kinematics::JointVector back = model->home;  // tilted back, away from the workpiece
  back[1] -= units::degToRad(35.0);
  kinematics::JointVector q = back;
  q[0] += units::degToRad(30.0);
  q[1] += units::degToRad(j2);
  return std::make_shared<const PlannedPath>(widgets::pathThroughWaypoints(model, {model->home, back, q}, "home", "g1"));
}

std::string read(const std::filesystem::path& p) { return readFile(p).value(); }

}  // namespace

class ExportDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void writesAPassingTrajectoryAsTheCoreWritersDo() {
    const auto p = path(0.0);
    QVERIFY2(p->passed(), p->verdict().c_str());
    const auto doc = p->document();
    test::TempDir dir;
    ExportDialog dialog(p);
    QVERIFY(dialog.verdictLabel()->text().contains("passed"));
    QVERIFY(dialog.saveButton()->isEnabled());
    // RAPID is the default and previewed
    const auto rapid = exporting::writeRapid(doc);
    QVERIFY(rapid.ok());
    QCOMPARE(dialog.preview()->toPlainText(), QString::fromStdString(*rapid));
    QVERIFY(dialog.preview()->toPlainText().contains("MODULE WeldCellPath"));
    QString error;
    const auto mod = dir / "path.mod";
    QVERIFY2(dialog.exportTo(QString::fromStdString(mod.string()), &error), qPrintable(error));
    QCOMPARE(read(mod), *rapid);
    dialog.setFormat(ExportDialog::Format::Csv);
    const auto csv = dir / "path.csv";
    QVERIFY(dialog.exportTo(QString::fromStdString(csv.string()), &error));
    QCOMPARE(read(csv), exporting::writeCsv(doc).value());
    dialog.setFormat(ExportDialog::Format::Json);
    const auto json = dir / "path.json";
    QVERIFY(dialog.exportTo(QString::fromStdString(json.string()), &error));
    QCOMPARE(read(json), exporting::writeJsonTrajectory(doc).value());
    // the JSON reads back with the verdict
    const auto back = exporting::loadJsonTrajectory(json);
    QVERIFY(back.ok());
    QVERIFY(back->check.passed);
    QCOMPARE(back->trajectory.points.size(), p->trajectory().points.size());
  }

  void refusesAFailingTrajectoryUnlessOverridden() {
    const auto model = test::demoCellModel();
    const auto p = path(units::radToDeg(model->robot.limits(1).upper - (model->home[1] - units::degToRad(35.0))) + 10.0);
    QVERIFY(!p->passed());
    test::TempDir dir;
    ExportDialog dialog(p);
    QVERIFY(dialog.verdictLabel()->text().contains("did not pass"));
    QVERIFY(!dialog.text().ok());
    QVERIFY(!dialog.saveButton()->isEnabled());
    QVERIFY(dialog.preview()->toPlainText().startsWith("Refused"));
    QString error;
    const auto mod = dir / "refused.mod";
    QVERIFY(!dialog.exportTo(QString::fromStdString(mod.string()), &error));
    QVERIFY(error.contains("dense check"));
    QVERIFY(!std::filesystem::exists(mod));

    dialog.setOverride(true);
    QVERIFY(dialog.saveButton()->isEnabled());
    QVERIFY2(dialog.exportTo(QString::fromStdString(mod.string()), &error), qPrintable(error));
    exporting::RapidOptions forced;
    forced.force = true;
    const std::string text = read(mod);
    QCOMPARE(text, exporting::writeRapid(p->document(), forced).value());
    QVERIFY(text.find("WARNING") != std::string::npos);  // the override is recorded in the module
  }

  void nothingToExportWithoutATrajectory() {
    ExportDialog dialog(nullptr);
    QVERIFY(!dialog.text().ok());
    QVERIFY(!dialog.saveButton()->isEnabled());
  }
};

WELDCELL_QTEST_MAIN(ExportDialogTest)
#include "ExportDialogTest.moc"
