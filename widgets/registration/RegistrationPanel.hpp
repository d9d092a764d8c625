#pragma once
/// @file
/// @brief The registration dock's panel — the paper's real-to-virtual mapping: capture the
/// real cell with the virtual sensors (the workpiece displaced by a chosen offset, as
/// `weldcell-cli capture --part-offset` does) or load clouds; the crop box (shown in 3D), DoN
/// radii and threshold, method and iterations; registration off the GUI thread with progress
/// and Cancel; before/after views with the model and scene clouds in contrasting colours;
/// fitness, RMSE, inlier ratio and the transform; Apply moves the virtual workpiece (one undo
/// step); the robustness sweep and its plot.

#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "perception/PointCloud.hpp"
#include "perception/Registration.hpp"
#include "perception/Sweep.hpp"
#include "widgets/QtWidgetsFwd.hpp"

namespace weldcell::widgets {

class BackgroundTask;
class CellDocument;
class CloudActor;
class CropBoxEditor;
class Viewport;

class RegistrationPanel : public QWidget {
  Q_OBJECT

 public:
  /// `viewport` may be null (no 3D view: tests of the wiring).
  RegistrationPanel(CellDocument* doc, Viewport* viewport, QWidget* parent = nullptr);
  ~RegistrationPanel() override;

  // Driven by the buttons; public for tests and the demo.
  void capture();
  /// @brief One frame per sensor from the connected OpenNI2 devices (project::captureCellLive).
  void captureLive();
  bool loadClouds(const QStringList& files);
  void runRegistration();
  void cancel();
  void apply();
  void runSweep();
  /// @brief Waits for a running capture, registration or sweep (tests).
  void waitForJob();

  [[nodiscard]] const std::vector<perception::PointCloud>& sceneClouds() const { return scenes_; }
  [[nodiscard]] const std::optional<perception::RegistrationResult>& result() const { return result_; }
  [[nodiscard]] perception::RegistrationSettings settings() const;
  /// @brief The Register button (in the action bar below the scrolling forms).
  [[nodiscard]] QPushButton* registerButton() const { return registerButton_; }
  [[nodiscard]] QPushButton* cancelButton() const { return cancelButton_; }
  /// @brief The crop box's spin boxes and 3D handle.
  [[nodiscard]] CropBoxEditor* cropEditor() const { return cropEditor_; }
  /// @brief The true pose of the simulated real workpiece of the last capture (none for loaded clouds).
  [[nodiscard]] const std::optional<geometry::Pose>& truePose() const { return truePose_; }
  [[nodiscard]] const std::vector<perception::SweepRow>& sweepRows() const { return sweepRows_; }
  [[nodiscard]] QString resultText() const;
  [[nodiscard]] QString errorText() const;
  void setShowAfter(bool after);
  void setPartOffset(double xMm, double yMm, double zMm, double yawDeg);
  void setMethod(perception::RegistrationMethod method);
  void setIterations(int iterations);
  /// @brief Registration's preprocessing off (DoN), for fast tests.
  void setDonEnabled(bool enabled);
  void setSweep(perception::SweepAxis axis, double max, int steps);

 signals:
  void statusMessage(const QString& text);
  /// @brief A capture, registration or sweep finished (ok or not).
  void jobFinished();

 protected:
  /// The clouds and the crop box are drawn while the panel is shown (its dock tab raised).
  void showEvent(QShowEvent* e) override;
  void hideEvent(QHideEvent* e) override;

 private:
  /// Runs `grab` off the GUI thread; its clouds become the scene (`truth`: the simulated pose).
  void startCapture(std::function<Result<std::vector<perception::PointCloud>>(const Progress&)> grab,
                    std::optional<geometry::Pose> truth, const QString& what);
  QWidget* buildCapture();
  QWidget* buildSettings();
  QWidget* buildResult();
  /// Register, Cancel, Apply and the progress: a bar below the scrolling forms.
  QWidget* buildActions();
  QWidget* buildSweep();
  void updateView();
  void showResult();
  void setBusy(bool busy, const QString& what);
  /// Apply: a converged result, or an unconverged one with the override ticked; the override
  /// only for an unconverged result.
  void updateApply();
  void fail(const QString& message);

  CellDocument* doc_;
  Viewport* viewport_;
  BackgroundTask* task_;
  std::unique_ptr<CloudActor> sceneActor_;
  std::unique_ptr<CloudActor> modelActor_;

  // capture
  QDoubleSpinBox* offset_[4] = {};
  QCheckBox* noise_ = nullptr;
  QPushButton* captureButton_ = nullptr;
  QPushButton* liveButton_ = nullptr;
  QPushButton* loadButton_ = nullptr;
  QLabel* cloudsLabel_ = nullptr;
  // settings
  CropBoxEditor* cropEditor_ = nullptr;
  QCheckBox* donOn_ = nullptr;
  QDoubleSpinBox* donR1_ = nullptr;
  QDoubleSpinBox* donR2_ = nullptr;
  QDoubleSpinBox* donThreshold_ = nullptr;
  QDoubleSpinBox* voxel_ = nullptr;
  QComboBox* method_ = nullptr;
  QSpinBox* iterations_ = nullptr;
  QDoubleSpinBox* maxDistance_ = nullptr;
  // run and result
  QPushButton* registerButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* resultLabel_ = nullptr;
  QLabel* error_ = nullptr;
  QRadioButton* before_ = nullptr;
  QRadioButton* after_ = nullptr;
  QPushButton* applyButton_ = nullptr;
  /// The explicit override: Apply a pose the verdict did not accept (unticked on every result).
  QCheckBox* applyAnyway_ = nullptr;
  // sweep
  QComboBox* sweepAxis_ = nullptr;
  QDoubleSpinBox* sweepMax_ = nullptr;
  QSpinBox* sweepSteps_ = nullptr;
  QPushButton* sweepButton_ = nullptr;
  QLabel* plot_ = nullptr;

  std::vector<perception::PointCloud> scenes_;
  std::shared_ptr<const perception::PointCloud> modelCloud_;  ///< of the workpiece, part frame
  std::string modelCloudKey_;                                 ///< identifies the mesh it was made from
  std::optional<geometry::Pose> truePose_;
  std::optional<perception::RegistrationResult> result_;
  geometry::Pose T_before_ = geometry::Pose::Identity();      ///< the virtual pose registration started from
  std::vector<perception::SweepRow> sweepRows_;
};

}  // namespace weldcell::widgets
