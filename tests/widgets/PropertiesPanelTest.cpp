// The properties panel: the selected object's values edited in place, each edit one undo step
// (a spin-box drag merges), the boxes following undo.
#include <QDoubleSpinBox>
#include <QUndoStack>

#include "PanelTestSupport.hpp"
#include "QtTestMain.hpp"
#include "common/Units.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/properties/FieldForm.hpp"
#include "widgets/properties/PropertiesPanel.hpp"

using namespace weldcell::widgets;
using weldcell::test::demoCell;
using Kind = ObjectRef::Kind;

class PropertiesPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheSelectedObject() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    QVERIFY(panel.title().contains("Open a project"));
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Workpiece, -1});
    QVERIFY(panel.title().contains("Workpiece"));
    QVERIFY(panel.form()->field("outer diameter D") != nullptr);
    doc.selection()->setCurrent({Kind::Sensor, 1});
    QVERIFY(panel.title().contains(QString::fromStdString(demoCell()->cell.sensors[1].name)));
    QVERIFY(panel.form()->field("fx") != nullptr);
    QVERIFY(panel.form()->field("outer diameter D") == nullptr);
    doc.selection()->setCurrent({});
    QVERIFY(panel.title().contains("Select an object"));
  }

  void poseEditInMillimetresIsOneUndoStepAndUndoFollows() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Fixture, 0});
    QDoubleSpinBox* x = panel.form()->field("x");
    QVERIFY(x);
    const double x0 = demoCell()->cell.fixtures[0].T_world_fixture.translation().x();
    QCOMPARE(x->value(), std::round(x0 * 1e4) / 10.0);
    x->setValue(x->value() + 25.0);
    QCOMPARE(doc.undoStack()->count(), 1);
    QVERIFY(std::abs(doc.model()->cell.fixtures[0].T_world_fixture.translation().x() - (x0 + 0.025)) < 1e-3);
    doc.undoStack()->undo();
    QVERIFY(std::abs(doc.model()->cell.fixtures[0].T_world_fixture.translation().x() - x0) < 1e-12);
    QVERIFY(std::abs(x->value() - x0 * 1e3) < 0.06);  // the box follows the undo
  }

  void spinBoxDragMergesUntilEditingFinished() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Workpiece, -1});
    QDoubleSpinBox* yaw = panel.form()->field("yaw");
    QVERIFY(yaw);
    for (int i = 0; i < 5; ++i) yaw->stepUp();  // holding the arrow: five steps, one undo step
    QCOMPARE(doc.undoStack()->count(), 1);
    emit yaw->editingFinished();
    yaw->stepUp();
    QCOMPARE(doc.undoStack()->count(), 2);
    // the seam goals move with the workpiece (setWorkpiecePose)
    const auto& before = demoCell()->cell;
    for (std::size_t g = 0; g < before.goals.size(); ++g)
      if (before.goals[g].source) QVERIFY(!doc.model()->cell.goals[g].T_world_tcp.isApprox(before.goals[g].T_world_tcp, 1e-6));
  }

  void jointParameterEditRemakesTheWorkpiece() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Workpiece, -1});
    QDoubleSpinBox* length = panel.form()->field("length L");
    QVERIFY(length);
    const double before = doc.model()->workpiece.bounds().sizes().x();
    length->setValue(length->value() + 200.0);
    QCOMPARE(doc.undoStack()->count(), 1);
    QVERIFY(doc.model()->workpiece.bounds().sizes().x() > before + 0.19);
    QVERIFY(panel.form()->field("length L") == length);  // same form: not rebuilt under the user's hands
  }

  void refusedValueSnapsBack() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Workpiece, -1});
    QDoubleSpinBox* wall = panel.form()->field("wall T");
    QDoubleSpinBox* diameter = panel.form()->field("outer diameter D");
    QVERIFY(wall && diameter);
    const double d = diameter->value();
    wall->setValue(d);  // a wall as thick as the diameter: refused by the core
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY(std::abs(wall->value() - demoCell()->cell.workpiece.joint->chordWallThickness * 1e3) < 0.06);
  }

  void sensorIntrinsicsAndFixtureSize() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Sensor, 0});
    panel.form()->field("fx")->setValue(400.0);
    QCOMPARE(doc.model()->cell.sensors[0].intrinsics.fx, 400.0);
    doc.selection()->setCurrent({Kind::Fixture, 1});
    panel.form()->field("size z")->setValue(50.0);
    QVERIFY(std::abs(doc.model()->cell.fixtures[1].boxSize.z() - 0.05) < 1e-9);
    QCOMPARE(doc.undoStack()->count(), 2);
  }

  void robotBaseAndPedestal() {
    CellDocument doc;
    PropertiesPanel panel(&doc);
    doc.reset(demoCell(), {});
    doc.selection()->setCurrent({Kind::Robot, -1});
    QDoubleSpinBox* height = panel.form()->field("height z");
    QVERIFY2(height, "the demo robot has a pedestal");
    height->setValue(450.0);
    QVERIFY(std::abs(doc.model()->cell.robot.pedestal->z() - 0.45) < 1e-9);
  }
};

WELDCELL_QTEST_MAIN(PropertiesPanelTest)
#include "PropertiesPanelTest.moc"
