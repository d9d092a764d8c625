// CellDocument: each edit is one undo step, drags merge, refused edits change nothing, the dirty
// flag follows the undo stack, save and reopen round-trip the cell.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include "QtTestMain.hpp"
#include "TestData.hpp"
#include "project/CellModel.hpp"
#include "widgets/document/CellDocument.hpp"

using weldcell::widgets::CellDocument;
namespace project = weldcell::project;

namespace {

std::shared_ptr<const project::CellModel> demoModel() {
  auto m = project::loadCellModel(weldcell::test::sourceDir() / "projects/tky-demo/tky-demo.wcell");
  if (!m) qFatal("%s", m.error().message.c_str());
  return std::make_shared<const project::CellModel>(std::move(m).value());
}

const std::shared_ptr<const project::CellModel>& demo() {
  static const auto m = demoModel();
  return m;
}

project::Cell movedWorkpiece(const project::Cell& c, double dx) {
  project::Cell e = c;
  e.workpiece.T_world_part.pretranslate(Eigen::Vector3d(dx, 0, 0));
  return e;
}

}  // namespace

class CellDocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void resetShowsTheModelCleanAtHome() {
    CellDocument doc;
    QSignalSpy reset(&doc, &CellDocument::modelReset);
    QVERIFY(!doc.model());
    doc.reset(demo(), "/tmp/x.wcell");
    QCOMPARE(reset.count(), 1);
    QCOMPARE(doc.model(), demo());
    QCOMPARE(doc.filePath(), QString("/tmp/x.wcell"));
    QVERIFY(!doc.isDirty());
    QVERIFY(doc.displayedJoints().isApprox(demo()->home));
  }

  void poseEditIsOneUndoStepAndReusesMeshes() {
    CellDocument doc;
    doc.reset(demo(), {});
    QSignalSpy changed(&doc, &CellDocument::modelChanged);
    QSignalSpy dirty(&doc, &CellDocument::dirtyChanged);
    const Eigen::Vector3d p0 = demo()->cell.workpiece.T_world_part.translation();
    QVERIFY(doc.applyCellEdit("Move workpiece", movedWorkpiece(doc.model()->cell, 0.05)));
    QCOMPARE(changed.count(), 1);
    QVERIFY(doc.isDirty());
    QCOMPARE(dirty.count(), 1);
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Move workpiece"));
    QVERIFY((doc.model()->cell.workpiece.T_world_part.translation() - p0 - Eigen::Vector3d(0.05, 0, 0)).norm() < 1e-12);
    QCOMPARE(doc.model()->fixtureMeshes, demo()->fixtureMeshes);  // same pointers: nothing reloaded
    QVERIFY(demo()->cell.workpiece.T_world_part.translation().isApprox(p0));  // the snapshot is untouched

    doc.undoStack()->undo();
    QCOMPARE(doc.model(), demo());
    QVERIFY(!doc.isDirty());
    doc.undoStack()->redo();
    QVERIFY(doc.isDirty());
    QVERIFY((doc.model()->cell.workpiece.T_world_part.translation() - p0).norm() > 0.04);
  }

  void editsWithOneMergeIdAreOneStep() {
    CellDocument doc;
    doc.reset(demo(), {});
    const int drag = doc.newMergeId();
    QVERIFY(doc.newMergeId() != drag);
    for (int i = 1; i <= 5; ++i) QVERIFY(doc.applyCellEdit("Drag", movedWorkpiece(demo()->cell, 0.01 * i), drag));
    QCOMPARE(doc.undoStack()->count(), 1);
    const int other = doc.newMergeId();
    QVERIFY(doc.applyCellEdit("Drag", movedWorkpiece(demo()->cell, 0.1), other));
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    QVERIFY(doc.model()->cell.workpiece.T_world_part.isApprox(movedWorkpiece(demo()->cell, 0.05).workpiece.T_world_part));
    doc.undoStack()->undo();
    QCOMPARE(doc.model(), demo());
  }

  void jointParameterEditRemakesTheWorkpiece() {
    CellDocument doc;
    doc.reset(demo(), {});
    project::Cell c = demo()->cell;
    c.workpiece.joint->chordLength += 0.2;
    QVERIFY(doc.applyCellEdit("Chord length", c));
    QVERIFY(doc.model()->workpiece.bounds().sizes().x() > demo()->workpiece.bounds().sizes().x() + 0.19);
    doc.undoStack()->undo();
    QCOMPARE(doc.model()->workpiece.bounds().sizes().x(), demo()->workpiece.bounds().sizes().x());
  }

  void refusedEditChangesNothing() {
    CellDocument doc;
    doc.reset(demo(), {});
    QSignalSpy rejected(&doc, &CellDocument::editRejected);
    QSignalSpy changed(&doc, &CellDocument::modelChanged);
    project::Cell c = demo()->cell;
    c.workpiece.joint->braces[0].angle = 0.01;  // below 10 degrees
    QVERIFY(!doc.applyCellEdit("Brace angle", c));
    QCOMPARE(rejected.count(), 1);
    QVERIFY(rejected.first().first().toString().contains("angle"));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.model(), demo());
  }

  void displayedJointsAreNotUndoable() {
    CellDocument doc;
    doc.reset(demo(), {});
    QSignalSpy spy(&doc, &CellDocument::displayedJointsChanged);
    weldcell::kinematics::JointVector q = demo()->home;
    q[0] += 0.3;
    doc.setDisplayedJoints(q);
    doc.setDisplayedJoints(q);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY(!doc.isDirty());
  }

  void saveAndReopenRoundTrip() {
    QTemporaryDir dir;
    const QString path = dir.filePath("edited.wcell");
    CellDocument doc;
    doc.reset(demo(), {});
    QString error;
    QVERIFY(!doc.save(&error));  // no file yet
    QVERIFY(!error.isEmpty());
    QVERIFY(doc.applyCellEdit("Move workpiece", movedWorkpiece(demo()->cell, 0.07)));
    QSignalSpy pathSpy(&doc, &CellDocument::filePathChanged);
    QVERIFY2(doc.saveAs(path, &error), qPrintable(error));
    QCOMPARE(pathSpy.count(), 1);
    QVERIFY(!doc.isDirty());
    QCOMPARE(doc.filePath(), path);

    auto reopened = project::loadCellModel(std::filesystem::path(path.toStdString()));
    QVERIFY2(reopened.ok(), reopened.ok() ? "" : reopened.error().message.c_str());
    QVERIFY(reopened->cell.workpiece.T_world_part.isApprox(doc.model()->cell.workpiece.T_world_part, 1e-6));
    QCOMPARE(reopened->cell.goals.size(), demo()->cell.goals.size());
    QCOMPARE(reopened->workpiece.triangleCount(), demo()->workpiece.triangleCount());

    doc.undoStack()->undo();  // back past the save point: dirty again
    QVERIFY(doc.isDirty());
    QVERIFY(!doc.saveAs("/nonexistent-dir/x.wcell", &error));
    QVERIFY(error.contains("nonexistent-dir"));
    QCOMPARE(doc.filePath(), path);
  }
};

WELDCELL_QTEST_MAIN(CellDocumentTest)
#include "CellDocumentTest.moc"
