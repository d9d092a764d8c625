// The registration panel: capture of the simulated real cell (workpiece displaced), registration
// off the GUI thread, Apply as one undo step, cancel, the sweep and its plot.
#include <QCheckBox>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>

#include "PanelTestSupport.hpp"
#include "QtTestMain.hpp"
#include "perception/CloudIO.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/registration/RegistrationPanel.hpp"

using namespace weldcell::widgets;
using weldcell::test::demoCell;

class RegistrationPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void captureRegisterApplyUndo() {
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    doc.reset(demoCell(), {});
    panel.setPartOffset(150.0, -40.0, 0.0, 4.0);
    panel.capture();
    panel.waitForJob();
    QVERIFY2(panel.errorText().isEmpty(), qPrintable(panel.errorText()));
    QCOMPARE(panel.sceneClouds().size(), demoCell()->cell.sensors.size());
    QVERIFY(panel.truePose().has_value());

    panel.runRegistration();
    panel.waitForJob();
    QVERIFY2(panel.result().has_value(), qPrintable(panel.errorText()));
    QVERIFY2(panel.result()->converged, qPrintable(panel.resultText()));
    const auto e = weldcell::geometry::poseError(panel.result()->T_scene_model, *panel.truePose());
    QVERIFY2(e.translation < 0.005 && e.rotation < 0.01, qPrintable(panel.resultText()));
    for (const char* shown : {"fitness", "RMSE", "inliers", "error to the true pose"})
      QVERIFY2(panel.resultText().contains(shown), shown);
    QCOMPARE(doc.undoStack()->count(), 0);  // registering does not edit the cell

    panel.apply();
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Apply registration"));
    QVERIFY(doc.model()->cell.workpiece.T_world_part.isApprox(panel.result()->T_scene_model, 1e-12));
    doc.undoStack()->undo();
    QVERIFY(doc.model()->cell.workpiece.T_world_part.isApprox(demoCell()->cell.workpiece.T_world_part, 1e-12));
  }

  void anUnconvergedPoseIsAppliedOnlyWithTheOverride() {
    // A scene without the workpiece: a flat-topped block where the part should be (no support
    // plane under it: nothing but the block). The verdict fails, the panel says which test,
    // and Apply waits for the explicit override.
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    doc.reset(demoCell(), {});
    const Eigen::Vector3d c = demoCell()->cell.workpiece.T_world_part.translation();
    weldcell::perception::PointCloud block;
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 30; ++j)
        block.points.emplace_back((c + Eigen::Vector3d(-0.3 + 0.01 * i, -0.15 + 0.01 * j, 0.0)).cast<float>());
    weldcell::test::TempDir dir;
    const auto file = dir.path() / "block.pcd";
    QVERIFY(weldcell::perception::saveCloud(file, block).ok());
    QVERIFY2(panel.loadClouds({QString::fromStdString(file.string())}), qPrintable(panel.errorText()));
    panel.runRegistration();
    panel.waitForJob();
    QVERIFY2(panel.result().has_value(), qPrintable(panel.errorText()));
    QVERIFY2(!panel.result()->converged, qPrintable(panel.resultText()));
    QVERIFY2(panel.resultText().contains("verdict"), qPrintable(panel.resultText()));
    QVERIFY2(panel.resultText().contains("coverage"), qPrintable(panel.resultText()));
    auto* anyway = panel.findChild<QCheckBox*>("RegistrationApplyAnyway");
    QVERIFY(anyway);
    QPushButton* applyButton = nullptr;
    for (auto* b : panel.findChildren<QPushButton*>())
      if (b->text() == "Apply") applyButton = b;
    QVERIFY(applyButton);
    QVERIFY(anyway->isEnabled());
    QVERIFY(!applyButton->isEnabled());
    panel.apply();  // refused without the override
    QCOMPARE(doc.undoStack()->count(), 0);
    anyway->setChecked(true);
    QVERIFY(applyButton->isEnabled());
    panel.apply();
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Apply registration (not converged, overridden)"));
  }

  void buttonsFollowTheOpenCell() {
    // the panel exists before any cell (as in the main window): opening one enables capture
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    auto button = [&panel](const QString& text) {
      for (auto* b : panel.findChildren<QPushButton*>())
        if (b->text() == text) return b;
      return static_cast<QPushButton*>(nullptr);
    };
    for (const char* name : {"Capture", "Capture Live", "Load Clouds…", "Register"})
      QVERIFY2(button(name) != nullptr, name);
    QVERIFY(!button("Capture")->isEnabled());
    doc.reset(demoCell(), {});
    QVERIFY(button("Capture")->isEnabled());
    QVERIFY(button("Load Clouds…")->isEnabled());
    QVERIFY(!button("Register")->isEnabled());  // nothing to register yet
    panel.capture();
    panel.waitForJob();
    QVERIFY(button("Register")->isEnabled());
  }

  void liveCaptureWithoutADeviceSaysSoAndKeepsTheClouds() {
    // No OpenNI2 device on a test machine: the error names OpenNI2 and the sensor, and the
    // clouds captured before stay the scene.
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    doc.reset(demoCell(), {});
    panel.capture();
    panel.waitForJob();
    const auto before = panel.sceneClouds().size();
    QVERIFY(before > 0);
    panel.captureLive();
    panel.waitForJob();
    QVERIFY2(panel.errorText().contains("OpenNI2"), qPrintable(panel.errorText()));
    QVERIFY2(panel.errorText().contains(QString::fromStdString(demoCell()->cell.sensors.front().name)),
             qPrintable(panel.errorText()));
    QCOMPARE(panel.sceneClouds().size(), before);
    QVERIFY(panel.truePose().has_value());
  }

  void cancelLeavesTheCellAsItWas() {
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    doc.reset(demoCell(), {});
    panel.capture();
    panel.waitForJob();
    panel.runRegistration();
    panel.cancel();
    panel.waitForJob();
    // cancelled, or done before the token was seen: either way nothing was applied
    QVERIFY(panel.errorText().contains("cancelled") || panel.result().has_value());
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.model(), demoCell());
  }

  void missingCloudFileIsReported() {
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    doc.reset(demoCell(), {});
    QVERIFY(!panel.loadClouds({"/nonexistent/scene.pcd"}));
    QVERIFY(panel.errorText().contains("/nonexistent/scene.pcd"));
    QVERIFY(panel.sceneClouds().empty());
  }

  void sweepDrawsItsPlot() {
    CellDocument doc;
    RegistrationPanel panel(&doc, nullptr);
    doc.reset(demoCell(), {});
    panel.setSweep(weldcell::perception::SweepAxis::X, 100.0, 2);
    panel.runSweep();
    panel.waitForJob();
    QVERIFY2(panel.errorText().isEmpty(), qPrintable(panel.errorText()));
    QCOMPARE(panel.sweepRows().size(), static_cast<std::size_t>(2));
    auto* plot = panel.findChild<QLabel*>("SweepPlot");
    QVERIFY(plot);
    QVERIFY(!plot->pixmap().isNull());
  }
};

WELDCELL_QTEST_MAIN(RegistrationPanelTest)
#include "RegistrationPanelTest.moc"
