// The weld workbench as an operator uses it, on the demo cell: the weld preview of every
// section; a procedure field of one section edited in the Properties dock changes its path
// (and undo restores it); a control point of the optimisation map dragged moves the rotation
// and the robot, stored as one undo step, Optimise restoring the optimiser's curve; a drag into
// an infeasible cell refused with the reason; the program tree's reorder and untick changing
// the planned program, which the timeline plays with its welds marked and the export dialog
// writes as ArcWelding RAPID.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTreeWidget>
#include <QUndoStack>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "TestData.hpp"
#include "common/Units.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/export/ExportDialog.hpp"
#include "widgets/properties/FieldForm.hpp"
#include "widgets/properties/PropertiesPanel.hpp"
#include "widgets/timeline/TimelineBar.hpp"
#include "widgets/timeline/TimelinePanel.hpp"
#include "widgets/weld/ProgramPanel.hpp"
#include "widgets/weld/RotationMapPanel.hpp"
#include "widgets/weld/RotationMapWidget.hpp"
#include "widgets/weld/WeldJobs.hpp"
#include "widgets/weld/WeldWorkbench.hpp"

using namespace weldcell;
using namespace weldcell::widgets;

namespace {

constexpr int kPreviewMs = 120000;
const std::string kSection = "b0_crown_heel";

struct Bench {
  CellDocument doc;
  WeldWorkbench workbench{&doc};
  Bench() { doc.reset(test::demoCellModel(), test::demoProjectPath()); }
  bool ready() { return workbench.waitForPreview(kPreviewMs); }
};

/// The map in a shown panel of a fixed size, on section kSection.
struct MapView {
  Bench bench;
  RotationMapPanel panel{&bench.workbench};
  MapView() {
    panel.resize(640, 380);
    panel.show();
  }
  bool open() {
    if (!bench.ready()) return false;
    bench.workbench.setSection(kSection, 0);
    QApplication::processEvents();
    return panel.map()->weld() != nullptr && QTest::qWaitForWindowExposed(&panel);
  }
  RotationMapWidget* map() const { return panel.map(); }
  /// Drags control point k to `rotation` [rad] (its seam position kept); release when asked.
  void drag(int k, double rotation, bool release = true) {
    const auto& cp = map()->curve().points[static_cast<std::size_t>(k)];
    const QPoint from = map()->toWidget(cp.arcLength, cp.rotation).toPoint();
    const QPoint to = map()->toWidget(cp.arcLength, rotation).toPoint();
    QTest::mousePress(map(), Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(map(), (from + to) / 2);
    QTest::mouseMove(map(), to);
    if (release) QTest::mouseRelease(map(), Qt::LeftButton, Qt::NoModifier, to);
  }
};

/// The path point nearest to seam position s.
int pointNear(const weld::WeldPath& path, double s) {
  int best = 0;
  for (std::size_t i = 0; i < path.points.size(); ++i)
    if (std::abs(path.points[i].station.arcLength - s) <
        std::abs(path.points[static_cast<std::size_t>(best)].station.arcLength - s))
      best = static_cast<int>(i);
  return best;
}

}  // namespace

class WeldProgrammingTest : public QObject {
  Q_OBJECT

 private slots:
  void previewHasEverySectionWeldedWhole() {
    Bench b;
    QVERIFY(b.ready());
    const auto preview = b.workbench.preview();
    QCOMPARE(preview->welds.size(), b.doc.model()->sections.size());
    for (const auto& w : preview->welds) {
      QVERIFY2(w.solution.whole(static_cast<int>(w.path.points.size())), w.id.c_str());
      QVERIFY(!w.operatorCurve);
    }
    ProgramPanel panel(&b.workbench);
    QCOMPARE(panel.tree()->topLevelItemCount(), static_cast<int>(b.doc.model()->sections.size()));
    QCOMPARE(panel.tree()->topLevelItem(0)->text(ProgramPanel::Status), QString("welded whole"));
    QVERIFY(!panel.tree()->topLevelItem(0)->text(ProgramPanel::WeldLength).isEmpty());
  }

  void editingASectionsProcedureFieldChangesItsPathAndUndoes() {
    Bench b;
    QVERIFY(b.ready());
    const auto before = *b.workbench.preview()->find(kSection);
    PropertiesPanel props(&b.doc);
    b.workbench.setSection(kSection);  // selects the section: the properties show its procedure
    QVERIFY(props.title().contains(QString::fromStdString(kSection)));
    auto* lateral = props.form()->field("pass 1 lateral offset");
    QVERIFY(lateral != nullptr);
    auto* source = props.findChild<QLabel*>("procedureSource");
    QVERIFY(source != nullptr && !source->text().contains("Override"));
    const int steps = b.doc.undoStack()->count();
    lateral->setValue(3.0);  // [mm]
    QCOMPARE(b.doc.undoStack()->count(), steps + 1);
    const auto& wp = b.doc.model()->cell.workpiece;
    QCOMPARE(wp.sectionProcedures.count(kSection), std::size_t{1});
    QCOMPARE(wp.sectionProcedures.at(kSection).passes.front().lateralOffset, 0.003);
    QCOMPARE(wp.procedure.passes.front().lateralOffset, 0.0);  // the workpiece's is untouched
    QVERIFY(b.ready());
    const auto* after = b.workbench.preview()->find(kSection);
    QVERIFY(after != nullptr);
    QCOMPARE(after->path.points.size(), before.path.points.size());
    // the pass moved 3 mm across the seam (the seam frame's y) at every point
    for (std::size_t i = 0; i < before.path.points.size(); i += 17) {
      const auto& T0 = before.path.points[i].T_part_tcp;
      const Eigen::Vector3d d = after->path.points[i].T_part_tcp.translation() - T0.translation();
      QVERIFY2(std::abs(d.norm() - 0.003) < 1e-6, qPrintable(QString::number(d.norm())));
      QVERIFY(std::abs(d.normalized().dot(T0.linear().col(1))) > 0.999);
    }
    // other sections keep the workpiece's procedure
    const auto* other = b.workbench.preview()->find("b0_crown_toe");
    QVERIFY(other != nullptr);
    QVERIFY(props.findChild<QLabel*>("procedureSource")->text().contains("Override"));
    b.doc.undoStack()->undo();
    QCOMPARE(b.doc.model()->cell.workpiece.sectionProcedures.count(kSection), std::size_t{0});
    QVERIFY(b.ready());
    const auto* undone = b.workbench.preview()->find(kSection);
    for (std::size_t i = 0; i < before.path.points.size(); ++i)
      QVERIFY(undone->path.points[i].T_part_tcp.isApprox(before.path.points[i].T_part_tcp, 1e-12));
  }

  void draggedControlPointMovesTheRotationAndTheRobotAndIsStored() {
    MapView v;
    QVERIFY(v.open());
    const auto* w = v.map()->weld();
    QCOMPARE(w->id, kSection);
    QVERIFY(!v.map()->isOperatorCurve());
    QCOMPARE(v.map()->curve().points.size(), std::size_t{5});
    const auto cp = v.map()->curve().points[2];
    const int point = pointNear(w->path, cp.arcLength);
    const auto qBefore = v.bench.doc.displayedJoints();
    const int steps = v.bench.doc.undoStack()->count();
    const double target = cp.rotation + units::degToRad(15.0);
    QSignalSpy status(&v.panel, &RotationMapPanel::statusMessage);
    v.drag(2, target, /*release=*/false);
    QVERIFY2(status.isEmpty(), status.isEmpty() ? "" : qPrintable(status.last().at(0).toString()));
    // live: the chosen rotation under the point follows the curve, the robot moved there
    const int col = v.map()->chosen()[static_cast<std::size_t>(point)];
    QVERIFY(std::abs(w->map.rotations[static_cast<std::size_t>(col)] - target) <= units::degToRad(5.0));
    QVERIFY(!v.bench.doc.displayedJoints().isApprox(qBefore, 1e-9));
    QCOMPARE(v.bench.doc.undoStack()->count(), steps);  // nothing stored during the drag
    QTest::mouseRelease(v.map(), Qt::LeftButton, Qt::NoModifier, v.map()->toWidget(cp.arcLength, target).toPoint());
    QCOMPARE(v.bench.doc.undoStack()->count(), steps + 1);
    const auto& curves = v.bench.doc.model()->cell.workpiece.rotationCurves;
    QCOMPARE(curves.count(kSection), std::size_t{1});
    QVERIFY(std::abs(curves.at(kSection).points[2].rotation - target) < units::degToRad(2.0));
    // the preview follows the stored curve
    QVERIFY(v.bench.ready());
    const auto* followed = v.bench.workbench.preview()->find(kSection);
    QVERIFY(followed->operatorCurve);
    QVERIFY(followed->solution.whole(static_cast<int>(followed->path.points.size())));
    const auto& piece = followed->solution.pieces.front();
    QCOMPARE(piece.rotationIndex[static_cast<std::size_t>(point)],
             weld::nearestColumn(followed->map, curves.at(kSection).at(followed->path.points[static_cast<std::size_t>(point)].station.arcLength)));
    QVERIFY(v.map()->isOperatorCurve());
    QVERIFY(v.panel.optimiseButton()->isEnabled());
    // Optimise: the optimiser's choice again, one more undo step; undo brings the curve back
    v.panel.optimiseButton()->click();
    QCOMPARE(v.bench.doc.model()->cell.workpiece.rotationCurves.count(kSection), std::size_t{0});
    v.bench.doc.undoStack()->undo();
    QCOMPARE(v.bench.doc.model()->cell.workpiece.rotationCurves.count(kSection), std::size_t{1});
  }

  void dragIntoAnInfeasibleCellIsRefusedWithTheReason() {
    MapView v;
    QVERIFY(v.open());
    const auto* w = v.map()->weld();
    const auto cp = v.map()->curve().points[2];
    // the highest rotation at that seam position whose cell is not reachable
    const int point = pointNear(w->path, cp.arcLength);
    int bad = -1;
    for (int j = w->map.rotationCount() - 1; j >= 0 && bad < 0; --j)
      if (w->map.at(point, j).state != weld::CellState::Reachable) bad = j;
    QVERIFY(bad >= 0);
    QSignalSpy status(&v.panel, &RotationMapPanel::statusMessage);
    const int steps = v.bench.doc.undoStack()->count();
    v.drag(2, w->map.rotations[static_cast<std::size_t>(bad)]);
    QVERIFY(!status.isEmpty());
    const QString message = status.last().at(0).toString();
    QVERIFY2(message.contains("refused") && message.contains("mm"), qPrintable(message));
    QCOMPARE(v.bench.doc.undoStack()->count(), steps);
    QCOMPARE(v.bench.doc.model()->cell.workpiece.rotationCurves.count(kSection), std::size_t{0});
    QCOMPARE(v.map()->curve().points[2].rotation, cp.rotation);  // the point went back
  }

  void aRowMovedInTheTreeAsByADropReordersTheProgram() {
    Bench b;
    QVERIFY(b.ready());
    ProgramPanel panel(&b.workbench);
    auto* tree = panel.tree();
    const QString third = tree->topLevelItem(2)->text(ProgramPanel::Name);
    // what an internal drop does to the tree: the row taken out and inserted elsewhere
    QTreeWidgetItem* row = tree->takeTopLevelItem(2);
    tree->insertTopLevelItem(0, row);
    QTRY_VERIFY(!b.doc.model()->cell.workpiece.programOrder.empty());
    QCOMPARE(QString::fromStdString(b.doc.model()->cell.workpiece.programOrder.front()), third);
    QCOMPARE(QString::fromStdString(project::programSections(*b.doc.model()).front()), third);
    b.doc.undoStack()->undo();
    QVERIFY(b.doc.model()->cell.workpiece.programOrder.empty());
    QCOMPARE(tree->topLevelItem(2)->text(ProgramPanel::Name), third);  // the tree follows the undo
  }

  void reorderAndUntickChangeThePlannedProgramWhichPlaysAndExports() {
    Bench b;
    QVERIFY(b.ready());
    ProgramPanel panel(&b.workbench);
    auto* tree = panel.tree();
    const QString second = tree->topLevelItem(1)->text(ProgramPanel::Name);
    tree->setCurrentItem(tree->topLevelItem(1));
    panel.moveSelected(-1);
    const auto& order = b.doc.model()->cell.workpiece.programOrder;
    QVERIFY(order.size() >= 2);
    QCOMPARE(QString::fromStdString(order.front()), second);
    QCOMPARE(tree->topLevelItem(0)->text(ProgramPanel::Name), second);  // the tree follows the cell
    auto* last = tree->topLevelItem(tree->topLevelItemCount() - 1);
    const std::string left = last->text(ProgramPanel::Name).toStdString();
    last->setCheckState(ProgramPanel::Name, Qt::Unchecked);
    QTRY_COMPARE(b.doc.model()->cell.workpiece.skippedSections.size(), std::size_t{1});
    QCOMPARE(b.doc.model()->cell.workpiece.skippedSections.count(left), std::size_t{1});
    const auto ids = project::programSections(*b.doc.model());
    QCOMPARE(ids.size(), b.doc.model()->sections.size() - 1);
    QCOMPARE(QString::fromStdString(ids.front()), second);
    // Plan Program: welded in the tree's order, the left-out section not at all
    QSignalSpy planned(&b.workbench, &WeldWorkbench::programPlanned);
    QVERIFY(b.workbench.planProgram());
    QVERIFY(planned.wait(300000));
    const auto path = b.workbench.program();
    QVERIFY(path && path->weld);
    QVERIFY2(path->passed(), path->verdict().c_str());
    const auto& sections = path->weld->program.sections;
    QCOMPARE(sections.size(), ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) QCOMPARE(sections[i].name, ids[i]);
    QCOMPARE(path->arcSpans.size(), ids.size());
    QCOMPARE(path->arcSpans.front().section, ids.front());
    QVERIFY(!tree->topLevelItem(0)->text(ProgramPanel::TransitionTime).isEmpty());
    // the timeline marks the welds; mid-weld the arc is on
    TimelinePanel timeline(&b.doc);
    timeline.setPath(path);
    QCOMPARE(timeline.bar()->arcOn().size(), ids.size());
    const auto& a = path->arcSpans.front();
    QVERIFY(path->arcAt(0.5 * (a.t0 + a.t1)) != nullptr);
    QVERIFY(path->arcAt(0.5 * a.t0) == nullptr);
    // export: ArcWelding RAPID through the gate
    ExportDialog dialog(path);
    dialog.setFormat(ExportDialog::Format::WeldRapid);
    const auto rapid = dialog.text();
    QVERIFY2(rapid.ok(), rapid.ok() ? "" : rapid.error().message.c_str());
    QCOMPARE(static_cast<int>(test::countOf(*rapid, "ArcLStart")), static_cast<int>(ids.size()));
    QVERIFY(rapid->find("ArcLEnd") != std::string::npos);
    QVERIFY(rapid->find(left) == std::string::npos);  // the left-out section is nowhere in the program
    dialog.setFormat(ExportDialog::Format::WeldJson);
    QVERIFY(dialog.text().ok());
  }
};

WELDCELL_QTEST_MAIN(WeldProgrammingTest)
#include "WeldProgrammingTest.moc"
