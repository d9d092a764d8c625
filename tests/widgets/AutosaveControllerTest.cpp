// AutosaveController: writes the recovery file on its timer only while dirty, reports a failed
// autosave, and offers a newer recovery file when a project opens.
#include <QSignalSpy>
#include <QTemporaryDir>

#include "QtTestMain.hpp"
#include "project/ProjectFile.hpp"
#include "project/Recovery.hpp"
#include "widgets/shell/AutosaveController.hpp"

using weldcell::widgets::AutosaveController;
namespace project = weldcell::project;

namespace {

project::Cell smallCell(const QString& dir, const std::string& name) {
  project::Cell c;
  c.name = name;
  c.robot.urdf = std::filesystem::path(dir.toStdString()) / "robot.urdf";
  c.workpiece.mesh = std::filesystem::path(dir.toStdString()) / "part.stl";
  return c;
}

}  // namespace

class AutosaveControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void writesOnItsTimerOnlyWhileDirty() {
    QTemporaryDir dir;
    const QString file = dir.filePath("cell.wcell");
    bool dirty = false;
    project::Cell cell = smallCell(dir.path(), "edited");
    AutosaveController c([&] { return dirty; }, [&]() -> std::optional<project::Cell> { return cell; });
    QSignalSpy saved(&c, &AutosaveController::autosaved);
    c.setInterval(std::chrono::milliseconds(20));
    c.setProjectPath(file);
    QTest::qWait(100);
    QCOMPARE(saved.count(), 0);  // clean: nothing written
    QVERIFY(!std::filesystem::exists(project::recoveryPathFor(file.toStdString())));

    dirty = true;
    QVERIFY(saved.wait(5000));
    QCOMPARE(saved.first().first().toString(), file + ".recovery");
    const auto recovered = project::loadRecovery(file.toStdString());
    QVERIFY2(recovered.ok(), recovered.ok() ? "" : recovered.error().message.c_str());
    QCOMPARE(QString::fromStdString(recovered->name), QString("edited"));

    c.setProjectPath({});  // no project: the timer stops
    saved.clear();
    QTest::qWait(100);
    QCOMPARE(saved.count(), 0);
  }

  void aFailedAutosaveIsReported() {
    QTemporaryDir dir;
    AutosaveController c([] { return true; }, [&]() -> std::optional<project::Cell> { return smallCell(dir.path(), "x"); });
    QSignalSpy failed(&c, &AutosaveController::autosaveFailed);
    c.setProjectPath(dir.filePath("no-such-folder/cell.wcell"));
    QVERIFY(!c.autosaveNow());
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.first().first().toString().contains("cell.wcell.recovery"));
  }

  void offersANewerRecoveryFileAndRemovesADeclinedOne() {
    QTemporaryDir dir;
    const QString file = dir.filePath("cell.wcell");
    const std::filesystem::path path = file.toStdString();
    QVERIFY(project::saveProject(smallCell(dir.path(), "saved"), path).ok());
    std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) - std::chrono::minutes(5));
    QVERIFY(!AutosaveController::offerRecovery(nullptr, file, [](const QString&, const QString&) { return true; }));

    QVERIFY(project::writeRecovery(smallCell(dir.path(), "unsaved"), path).ok());
    QString asked;
    const auto yes = AutosaveController::offerRecovery(nullptr, file, [&](const QString&, const QString& r) {
      asked = r;
      return true;
    });
    QVERIFY(yes.has_value());
    QCOMPARE(QString::fromStdString(yes->name), QString("unsaved"));
    QCOMPARE(asked, file + ".recovery");

    const auto no = AutosaveController::offerRecovery(nullptr, file, [](const QString&, const QString&) { return false; });
    QVERIFY(!no.has_value());
    QVERIFY(!std::filesystem::exists(project::recoveryPathFor(path)));
  }
};

WELDCELL_QTEST_MAIN(AutosaveControllerTest)
#include "AutosaveControllerTest.moc"
