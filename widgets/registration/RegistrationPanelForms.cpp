// The registration panel's forms: scene clouds, crop box and filters, method, result, sweep.
// Their actions (capture, register, apply, sweep) are in RegistrationPanel.cpp.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "perception/LiveCapture.hpp"
#include "widgets/registration/CropBoxEditor.hpp"
#include "widgets/registration/RegistrationPanel.hpp"

namespace weldcell::widgets {
namespace {

QDoubleSpinBox* spin(QWidget* parent, double min, double max, int decimals, double value, const QString& suffix, double step) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(min, max);
  s->setDecimals(decimals);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setSingleStep(step);
  s->setKeyboardTracking(false);
  return s;
}

}  // namespace

QWidget* RegistrationPanel::buildCapture() {
  auto* box = new QGroupBox(tr("Scene clouds"), this);
  auto* form = new QFormLayout(box);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts the fields under their labels
  auto* offsets = new QHBoxLayout;
  const QString tips[4] = {tr("Real workpiece offset along world x"), tr("along world y"), tr("along world z"),
                           tr("Real workpiece turn about world z")};
  const double defaults[4] = {200.0, 0.0, 0.0, 3.0};  // the demo's displacement
  for (int k = 0; k < 4; ++k) {
    offset_[k] = spin(box, k < 3 ? -2000 : -180, k < 3 ? 2000 : 180, k < 3 ? 0 : 1, defaults[k], k < 3 ? tr(" mm") : tr("°"),
                      k < 3 ? 10 : 1);
    offset_[k]->setToolTip(tips[k]);
    offsets->addWidget(offset_[k]);
  }
  form->addRow(tr("Real offset x y z, yaw"), offsets);
  noise_ = new QCheckBox(tr("Sensor noise (Kinect model)"), box);
  noise_->setChecked(true);
  form->addRow(noise_);
  auto* buttons = new QHBoxLayout;
  captureButton_ = new QPushButton(tr("Capture"), box);
  captureButton_->setToolTip(tr("Capture the simulated real cell (workpiece at the offset) with the cell's virtual sensors"));
  liveButton_ = new QPushButton(tr("Capture Live"), box);
  liveButton_->setToolTip(perception::liveCaptureAvailable()
                              ? tr("Grab one frame per sensor from the connected OpenNI2 devices (the cell's k-th "
                                   "sensor from device #k), placed in the world by each sensor's pose")
                              : tr("This build has no OpenNI2 support (PCL's OpenNI2 grabber)"));
  loadButton_ = new QPushButton(tr("Load Clouds…"), box);
  loadButton_->setToolTip(tr("Load scene clouds (PCD or PLY, world frame)"));
  buttons->addWidget(captureButton_);
  buttons->addWidget(liveButton_);
  buttons->addWidget(loadButton_);
  form->addRow(buttons);
  cloudsLabel_ = new QLabel(tr("No scene clouds yet."), box);
  cloudsLabel_->setWordWrap(true);
  form->addRow(cloudsLabel_);
  connect(captureButton_, &QPushButton::clicked, this, &RegistrationPanel::capture);
  connect(liveButton_, &QPushButton::clicked, this, &RegistrationPanel::captureLive);
  connect(loadButton_, &QPushButton::clicked, this, [this] {
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Load scene clouds"), QString(), tr("Point clouds (*.pcd *.ply)"));
    if (!files.isEmpty()) loadClouds(files);
  });
  return box;
}

QWidget* RegistrationPanel::buildSettings() {
  auto* box = new QGroupBox(tr("Filter and method"), this);
  auto* form = new QFormLayout(box);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts the fields under their labels
  donOn_ = new QCheckBox(tr("Difference of Normals"), box);
  donOn_->setChecked(true);
  donOn_->setToolTip(tr("Keep the points where the normals at two scales differ: edges and the weld region"));
  form->addRow(donOn_);
  const perception::DonSettings don = *perception::RegistrationSettings{}.don;
  donR1_ = spin(box, 1, 200, 1, don.r1 * 1e3, tr(" mm"), 1);
  donR2_ = spin(box, 2, 500, 1, don.r2 * 1e3, tr(" mm"), 5);
  donThreshold_ = spin(box, 0.0, 1.0, 2, don.threshold, QString(), 0.01);
  auto* donRow = new QHBoxLayout;
  donRow->addWidget(donR1_);
  donRow->addWidget(donR2_);
  donRow->addWidget(donThreshold_);
  form->addRow(tr("r1, r2, threshold"), donRow);
  connect(donOn_, &QCheckBox::toggled, this, [this](bool on) {
    for (QWidget* w : {static_cast<QWidget*>(donR1_), static_cast<QWidget*>(donR2_), static_cast<QWidget*>(donThreshold_)}) w->setEnabled(on);
  });
  const perception::RegistrationSettings defaults;
  voxel_ = spin(box, 0, 50, 1, defaults.voxel * 1e3, tr(" mm"), 0.5);
  form->addRow(tr("Scene voxel"), voxel_);
  method_ = new QComboBox(box);
  method_->addItem(tr("Global guess + ICP (point-to-plane)"), static_cast<int>(perception::RegistrationMethod::GlobalIcp));
  method_->addItem(tr("ICP point-to-point (paper)"), static_cast<int>(perception::RegistrationMethod::Icp));
  method_->addItem(tr("ICP point-to-plane"), static_cast<int>(perception::RegistrationMethod::IcpPlane));
  method_->setToolTip(tr("ICP alone starts at the virtual pose; the global stage searches yaw and position first"));
  form->addRow(tr("Method"), method_);
  iterations_ = new QSpinBox(box);
  iterations_->setRange(1, 500);
  iterations_->setValue(defaults.maxIterations);
  maxDistance_ = spin(box, 1, 1000, 0, defaults.maxCorrespondenceDistance * 1e3, tr(" mm"), 5);
  auto* icpRow = new QHBoxLayout;
  icpRow->addWidget(iterations_);
  icpRow->addWidget(new QLabel(tr("max distance"), box));
  icpRow->addWidget(maxDistance_);
  form->addRow(tr("Iterations"), icpRow);
  return box;
}

QWidget* RegistrationPanel::buildActions() {
  // outside the scroll area: the dock's main action stays in view however short the dock is
  auto* bar = new QWidget(this);
  bar->setObjectName("RegistrationActions");
  auto* layout = new QVBoxLayout(bar);
  layout->setContentsMargins(4, 2, 4, 4);
  auto* run = new QHBoxLayout;
  registerButton_ = new QPushButton(tr("Register"), bar);
  registerButton_->setObjectName("RegisterButton");
  registerButton_->setToolTip(tr("Find the workpiece in the scene clouds (off the GUI thread)"));
  registerButton_->setDefault(true);
  cancelButton_ = new QPushButton(tr("Cancel"), bar);
  cancelButton_->setObjectName("RegistrationCancel");
  applyButton_ = new QPushButton(tr("Apply"), bar);
  applyButton_->setToolTip(tr("Move the virtual workpiece (and its seam goals) to the registered pose: one undo step"));
  run->addWidget(registerButton_, 1);
  run->addWidget(cancelButton_, 1);
  run->addWidget(applyButton_, 1);
  layout->addLayout(run);
  applyAnyway_ = new QCheckBox(tr("Apply anyway (the pose did not pass the verdict)"), bar);
  applyAnyway_->setObjectName("RegistrationApplyAnyway");
  applyAnyway_->setToolTip(tr("Allow Apply of a pose that was not converged: the verdict's failed tests are shown above"));
  layout->addWidget(applyAnyway_);
  progress_ = new QProgressBar(bar);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  layout->addWidget(progress_);
  connect(registerButton_, &QPushButton::clicked, this, &RegistrationPanel::runRegistration);
  connect(cancelButton_, &QPushButton::clicked, this, &RegistrationPanel::cancel);
  connect(applyButton_, &QPushButton::clicked, this, &RegistrationPanel::apply);
  connect(applyAnyway_, &QCheckBox::toggled, this, &RegistrationPanel::updateApply);
  return bar;
}

QWidget* RegistrationPanel::buildResult() {
  auto* box = new QGroupBox(tr("Registration"), this);
  auto* layout = new QVBoxLayout(box);
  resultLabel_ = new QLabel(box);
  resultLabel_->setObjectName("RegistrationResult");
  resultLabel_->setWordWrap(true);
  resultLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(resultLabel_);
  error_ = new QLabel(box);
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #c01010");
  layout->addWidget(error_);
  auto* view = new QHBoxLayout;
  before_ = new QRadioButton(tr("Before"), box);
  after_ = new QRadioButton(tr("After"), box);
  before_->setToolTip(tr("The model cloud (orange) at the virtual workpiece pose, over the scene (blue)"));
  after_->setToolTip(tr("The model cloud (orange) at the registered pose, over the scene (blue)"));
  before_->setChecked(true);
  view->addWidget(new QLabel(tr("View:"), box));
  view->addWidget(before_);
  view->addWidget(after_);
  view->addStretch(1);
  layout->addLayout(view);
  connect(after_, &QRadioButton::toggled, this, &RegistrationPanel::updateView);
  return box;
}

QWidget* RegistrationPanel::buildSweep() {
  auto* box = new QGroupBox(tr("Robustness sweep"), this);
  auto* layout = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  sweepAxis_ = new QComboBox(box);
  for (const char* a : {"x", "y", "z", "yaw"}) sweepAxis_->addItem(a);
  sweepMax_ = spin(box, 1, 2000, 0, 600, tr(" mm / °"), 10);
  sweepMax_->setToolTip(tr("Largest offset: millimetres for x, y, z; degrees for yaw"));
  sweepSteps_ = new QSpinBox(box);
  sweepSteps_->setRange(2, 50);
  sweepSteps_->setValue(7);
  sweepButton_ = new QPushButton(tr("Run Sweep"), box);
  sweepButton_->setToolTip(tr("Offset the real workpiece step by step, capture, register, and plot the errors (paper Fig. 4)"));
  row->addWidget(sweepAxis_);
  row->addWidget(sweepMax_);
  row->addWidget(sweepSteps_);
  row->addWidget(sweepButton_);
  layout->addLayout(row);
  plot_ = new QLabel(box);
  plot_->setObjectName("SweepPlot");
  plot_->setAlignment(Qt::AlignCenter);
  plot_->setMinimumHeight(40);
  layout->addWidget(plot_);
  connect(sweepButton_, &QPushButton::clicked, this, &RegistrationPanel::runSweep);
  return box;
}

}  // namespace weldcell::widgets
