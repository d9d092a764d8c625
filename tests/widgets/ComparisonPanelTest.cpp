// The comparison panel runs the core's study (planners x the cell's transitions x trials) off
// the GUI thread and shows median [p25, p75] per planner and a box plot.
#include <QTableWidget>

#include "FlowTestSupport.hpp"
#include "QtTestMain.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/planning/ComparisonPanel.hpp"
#include "widgets/plots/BoxPlotWidget.hpp"
#include "widgets/tasks/BackgroundTask.hpp"

using namespace weldcell;
using weldcell::widgets::CellDocument;
using weldcell::widgets::ComparisonPanel;

class ComparisonPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void aSmallStudyFillsTheSummaryAndThePlot() {
    const auto model = test::demoCellModel();
    QVERIFY(model);
    CellDocument doc;
    doc.reset(model, test::demoProjectPath());
    ComparisonPanel panel(&doc);
    panel.setPlanners({planning::PlannerType::RRTConnect, planning::PlannerType::BiTRRT});
    panel.setTrials(1);
    panel.setTimeLimit(5.0);
    const auto spec = panel.spec();
    QCOMPARE(spec.planners.size(), std::size_t{2});
    QCOMPARE(spec.trials, 1);
    QVERIFY(panel.run());
    QVERIFY(panel.task()->waitForFinished(400000));
    const auto& o = panel.outcome();
    QVERIFY2(o.error.empty(), o.error.c_str());
    QCOMPARE(o.transitions, static_cast<int>(model->cell.goals.size()));
    QCOMPARE(o.result.trials.size(), std::size_t{2} * model->cell.goals.size());
    QCOMPARE(o.result.summary.size(), std::size_t{2});
    auto* table = panel.table();
    QCOMPARE(table->rowCount(), 2);
    // one row per planner, in the summary's order
    const QStringList names{table->item(0, 0)->text(), table->item(1, 0)->text()};
    QVERIFY(names.contains("RRTConnect") && names.contains("BiTRRT"));
    const auto& s = o.result.summary.front();
    QCOMPARE(table->item(0, 1)->text(), QString("%1/%2").arg(s.successes).arg(s.trials));
    QVERIFY(s.successes > 0);
    QVERIFY(table->item(0, 2)->text().contains('['));  // median [p25, p75]
    const auto& boxes = panel.plot()->boxes();
    QCOMPARE(boxes.size(), std::size_t{2});
    QCOMPARE(boxes.front().n, s.planningTime.n);
    QCOMPARE(boxes.front().median, s.planningTime.median * 1e3);  // shown in ms
  }

  void cancelKeepsWhatWasDone() {
    CellDocument doc;
    doc.reset(test::demoCellModel(), test::demoProjectPath());
    ComparisonPanel panel(&doc);
    panel.setTrials(50);
    QVERIFY(panel.run());
    panel.cancel();
    QVERIFY(panel.task()->waitForFinished(120000));
    QVERIFY(panel.outcome().cancelled);
    QVERIFY(panel.outcome().result.trials.size() < 50u * 5u * doc.model()->cell.goals.size());
  }
};

WELDCELL_QTEST_MAIN(ComparisonPanelTest)
#include "ComparisonPanelTest.moc"
