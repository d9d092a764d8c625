#include "widgets/registration/RegistrationPanel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QImageReader>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <limits>
#include <sstream>

#include "common/Units.hpp"
#include "perception/CloudIO.hpp"
#include "perception/ModelCloud.hpp"
#include "project/CellPerception.hpp"
#include "project/WorkpiecePose.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/registration/CropBoxEditor.hpp"
#include "widgets/scene/CloudActor.hpp"
#include "widgets/tasks/BackgroundTask.hpp"
#include "widgets/viewport/Viewport.hpp"

namespace weldcell::widgets {
namespace {

const Eigen::Vector3d kSceneColour(0.25, 0.55, 0.95);  // scene: blue
const Eigen::Vector3d kModelColour(1.00, 0.45, 0.05);  // model: orange

std::string meshKey(const geometry::TriangleMesh& m) {
  std::ostringstream o;
  o.precision(17);
  o << m.vertexCount() << '/' << m.triangleCount();
  if (!m.vertices.empty()) o << '/' << m.vertices.front().transpose() << '/' << m.vertices.back().transpose();
  return o.str();
}

QString poseText(const geometry::Pose& T) {
  const Eigen::Vector3d p = T.translation() * 1e3;
  const Eigen::Vector3d r = geometry::rpyFromRotation(T.linear()) * units::radToDeg(1.0);
  return QObject::tr("x %1, y %2, z %3 mm; roll %4°, pitch %5°, yaw %6°")
      .arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(p.z(), 0, 'f', 1)
      .arg(r.x(), 0, 'f', 2).arg(r.y(), 0, 'f', 2).arg(r.z(), 0, 'f', 2);
}

}  // namespace

RegistrationPanel::RegistrationPanel(CellDocument* doc, Viewport* viewport, QWidget* parent)
    : QWidget(parent), doc_(doc), viewport_(viewport), task_(new BackgroundTask(this)) {
  setObjectName("RegistrationPanel");
  if (viewport_) {
    sceneActor_ = std::make_unique<CloudActor>(viewport_->renderer(), kSceneColour, 2.0);
    modelActor_ = std::make_unique<CloudActor>(viewport_->renderer(), kModelColour, 2.0);
    sceneActor_->setVisible(false);
    modelActor_->setVisible(false);
    connect(viewport_, &Viewport::cameraMovingChanged, this, [this](bool moving) {
      for (CloudActor* a : {sceneActor_.get(), modelActor_.get()}) a->setLowDetail(moving);
    });
  }
  // the forms scroll; the action bar (Register, Cancel, Apply, progress) stays below them
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(0);
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("RegistrationScroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* forms = new QWidget(scroll);
  auto* layout = new QVBoxLayout(forms);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(buildCapture());
  cropEditor_ = new CropBoxEditor(doc_, viewport_, this);
  layout->addWidget(cropEditor_);
  layout->addWidget(buildSettings());
  layout->addWidget(buildResult());
  layout->addWidget(buildSweep());
  layout->addStretch(1);
  scroll->setWidget(forms);
  outer->addWidget(scroll, 1);
  auto* line = new QFrame(this);
  line->setFrameShape(QFrame::HLine);
  line->setFrameShadow(QFrame::Sunken);
  outer->addWidget(line);
  outer->addWidget(buildActions());

  connect(task_, &BackgroundTask::progressed, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(f * 1000));
    progress_->setFormat(stage + "  %p%");
  });
  connect(doc_, &CellDocument::modelReset, this, [this] {
    task_->cancel();
    scenes_.clear();
    result_.reset();
    truePose_.reset();
    sweepRows_.clear();
    modelCloud_.reset();
    modelCloudKey_.clear();
    plot_->clear();
    cropEditor_->reset();
    showResult();
    cloudsLabel_->setText(tr("No scene clouds yet."));
    setBusy(false, {});  // a cell is open now (or none is): Capture, Load and Sweep follow
  });
  connect(doc_, &CellDocument::modelChanged, this, &RegistrationPanel::updateView);
  cropEditor_->reset();
  setBusy(false, {});
  showResult();
}

RegistrationPanel::~RegistrationPanel() = default;

perception::RegistrationSettings RegistrationPanel::settings() const {
  perception::RegistrationSettings s;
  if (const auto model = doc_->model()) s = project::cellRegistrationSettings(*model);
  s.crop = cropEditor_->crop();
  s.method = static_cast<perception::RegistrationMethod>(method_->currentData().toInt());
  s.maxIterations = iterations_->value();
  s.maxCorrespondenceDistance = maxDistance_->value() * 1e-3;
  s.voxel = voxel_->value() * 1e-3;
  if (donOn_->isChecked())
    s.don = perception::DonSettings{donR1_->value() * 1e-3, donR2_->value() * 1e-3, donThreshold_->value()};
  else
    s.don.reset();
  // ICP alone starts from the virtual pose (the global stage runs whenever there is no guess)
  if (s.method != perception::RegistrationMethod::GlobalIcp)
    if (const auto model = doc_->model()) s.initialGuess = model->cell.workpiece.T_world_part;
  return s;
}

void RegistrationPanel::setBusy(bool busy, const QString& what) {
  for (QWidget* w :
       {static_cast<QWidget*>(captureButton_), static_cast<QWidget*>(liveButton_), static_cast<QWidget*>(loadButton_),
        static_cast<QWidget*>(registerButton_), static_cast<QWidget*>(sweepButton_)})
    w->setEnabled(!busy && doc_->model() != nullptr);
  registerButton_->setEnabled(!busy && !scenes_.empty());
  cancelButton_->setEnabled(busy);
  updateApply();
  progress_->setValue(0);
  progress_->setFormat(busy ? what + "  %p%" : QString());
}

void RegistrationPanel::updateApply() {
  const bool idle = !task_->isRunning();
  const bool unconverged = result_ && !result_->converged;
  applyAnyway_->setEnabled(idle && unconverged);
  if (!unconverged) applyAnyway_->setChecked(false);
  applyButton_->setEnabled(idle && result_ && (result_->converged || applyAnyway_->isChecked()));
}

void RegistrationPanel::fail(const QString& message) {
  error_->setText(message);
  emit statusMessage(message);
}

void RegistrationPanel::capture() {
  const auto model = doc_->model();
  if (!model || task_->isRunning()) return;
  project::CellCaptureOptions o;
  o.T_world_part_real = project::offsetPartPose(
      model->cell.workpiece.T_world_part, Eigen::Vector3d(offset_[0]->value(), offset_[1]->value(), offset_[2]->value()) * 1e-3,
      units::degToRad(offset_[3]->value()));
  o.noise = noise_->isChecked();
  startCapture([model, o](const Progress& p) { return project::captureCell(*model, o, p); }, o.T_world_part_real,
               tr("Capturing"));
}

void RegistrationPanel::captureLive() {
  const auto model = doc_->model();
  if (!model || task_->isRunning()) return;
  startCapture([model](const Progress& p) { return project::captureCellLive(*model, p); }, std::nullopt,
               tr("Grabbing"));
}

void RegistrationPanel::startCapture(std::function<Result<std::vector<perception::PointCloud>>(const Progress&)> grab,
                                     std::optional<geometry::Pose> truth, const QString& what) {
  using Clouds = Result<std::vector<perception::PointCloud>>;
  error_->clear();
  setBusy(true, what);
  startTask<Clouds>(*task_, std::move(grab), [this, truth](Clouds out) {
    setBusy(false, {});
    if (!out) {
      fail(tr("Capture failed: %1").arg(QString::fromStdString(out.error().message)));
    } else {
      scenes_ = std::move(*out);
      truePose_ = truth;
      result_.reset();
      std::size_t n = 0;
      for (const auto& c : scenes_) n += c.size();
      const QString captured = tr("%n cloud(s) captured, %1 points", "", static_cast<int>(scenes_.size())).arg(n);
      cloudsLabel_->setText(truth ? tr("%1; true pose %2").arg(captured, poseText(*truth))
                                  : tr("%1 (live)").arg(captured));
      showResult();
      cropEditor_->setShown(true);
      setShowAfter(false);
    }
    setBusy(false, {});
    emit jobFinished();
  });
}

bool RegistrationPanel::loadClouds(const QStringList& files) {
  std::vector<perception::PointCloud> loaded;
  std::size_t n = 0;
  for (const QString& f : files) {
    auto c = perception::loadCloud(std::filesystem::path(f.toStdString()), "world");
    if (!c) {
      fail(QString::fromStdString(c.error().message));
      return false;
    }
    n += c->size();
    loaded.push_back(std::move(*c));
  }
  scenes_ = std::move(loaded);
  truePose_.reset();
  result_.reset();
  error_->clear();
  cloudsLabel_->setText(tr("%n cloud(s) loaded, %1 points", "", static_cast<int>(scenes_.size())).arg(n));
  showResult();
  cropEditor_->setShown(true);
  setShowAfter(false);
  setBusy(false, {});
  return true;
}

void RegistrationPanel::runRegistration() {
  const auto model = doc_->model();
  if (!model || scenes_.empty() || task_->isRunning()) return;
  const perception::RegistrationSettings s = settings();
  const auto scenes = std::make_shared<const std::vector<perception::PointCloud>>(scenes_);
  const std::string key = meshKey(model->workpiece);
  auto cached = key == modelCloudKey_ ? modelCloud_ : nullptr;
  struct Out {
    Result<perception::RegistrationResult> result = Error::failed("not run");
    std::shared_ptr<const perception::PointCloud> modelCloud;
  };
  T_before_ = model->cell.workpiece.T_world_part;
  error_->clear();
  setBusy(true, tr("Registering"));
  startTask<Out>(
      *task_,
      [model, s, scenes, cached](const Progress& p) {
        Out out;
        out.modelCloud = cached;
        if (!out.modelCloud) {
          p.report(0.0, "model cloud");
          auto m = perception::makeModelCloud(model->workpiece);
          if (!m) {
            out.result = m.error();
            return out;
          }
          out.modelCloud = std::make_shared<const perception::PointCloud>(std::move(*m));
        }
        if (p.cancelled()) {
          out.result = Error::cancelled();
          return out;
        }
        out.result = perception::registerModel(*out.modelCloud, *scenes, s, p);
        return out;
      },
      [this, key](Out out) {
        if (out.modelCloud) {
          modelCloud_ = out.modelCloud;
          modelCloudKey_ = key;
        }
        if (!out.result) {
          fail(out.result.error().code == Error::Code::Cancelled
                   ? tr("Registration cancelled; the cell is unchanged.")
                   : tr("Registration failed: %1").arg(QString::fromStdString(out.result.error().message)));
        } else {
          result_ = *out.result;
          applyAnyway_->setChecked(false);  // the override is for one result, asked again
          if (!result_->converged) fail(tr("Not converged: %1").arg(QString::fromStdString(result_->message)));
          emit statusMessage(result_->converged ? tr("Registered: RMSE %1 mm").arg(result_->rmse * 1e3, 0, 'f', 2)
                                                : tr("Registration did not converge"));
        }
        showResult();
        setBusy(false, {});
        setShowAfter(result_.has_value());
        emit jobFinished();
      });
}

void RegistrationPanel::cancel() { task_->cancel(); }

void RegistrationPanel::apply() {
  const auto model = doc_->model();
  if (!model || !result_ || !(result_->converged || applyAnyway_->isChecked())) return;
  const bool overridden = !result_->converged;
  project::Cell cell = model->cell;
  project::setWorkpiecePose(cell, result_->T_scene_model);
  if (doc_->applyCellEdit(overridden ? tr("Apply registration (not converged, overridden)") : tr("Apply registration"),
                          std::move(cell)))
    emit statusMessage(overridden ? tr("The virtual workpiece moved to a pose that did not pass the verdict (overridden)")
                                  : tr("The virtual workpiece moved to the registered pose"));
}

void RegistrationPanel::runSweep() {
  const auto model = doc_->model();
  if (!model || task_->isRunning()) return;
  auto fixed = project::fixedSceneObjects(model->cell, model->fixtureMeshes);
  if (!fixed) {
    fail(QString::fromStdString(fixed.error().message));
    return;
  }
  auto scene = std::make_shared<perception::SweepScene>();
  scene->workpiece = model->workpiece;
  scene->T_world_part = model->cell.workpiece.T_world_part;
  scene->fixed = std::move(*fixed);
  for (const auto& s : model->cell.sensors) scene->sensors.push_back(s);
  perception::SweepSettings ss;
  ss.axis = *perception::sweepAxisFromString(sweepAxis_->currentText().toStdString());
  const bool yaw = ss.axis == perception::SweepAxis::Yaw;
  ss.maxOffset = yaw ? units::degToRad(sweepMax_->value()) : sweepMax_->value() * 1e-3;
  ss.steps = sweepSteps_->value();
  ss.registration = settings();
  ss.registration.initialGuess.reset();
  if (!yaw) ss.registration.crop = project::defaultCropBox(model->cell, model->workpiece, 0.3 + ss.maxOffset);
  const QString title = tr("Registration (%1) vs offset in %2").arg(method_->currentText(), sweepAxis_->currentText());
  using Rows = Result<std::vector<perception::SweepRow>>;
  auto cached = modelCloudKey_ == meshKey(model->workpiece) ? modelCloud_ : nullptr;
  error_->clear();
  setBusy(true, tr("Sweep"));
  startTask<Rows>(
      *task_,
      [scene, ss, cached](const Progress& p) -> Rows {
        if (cached) {
          scene->modelCloud = *cached;
        } else {
          auto m = perception::makeModelCloud(scene->workpiece);
          if (!m) return m.error();
          scene->modelCloud = std::move(*m);
        }
        return perception::runSweep(*scene, ss, p);
      },
      [this, ss, title](Rows out) {
        setBusy(false, {});
        if (!out) {
          fail(out.error().code == Error::Code::Cancelled ? tr("Sweep cancelled.")
                                                           : tr("Sweep failed: %1").arg(QString::fromStdString(out.error().message)));
        } else {
          sweepRows_ = std::move(*out);
          QTemporaryDir dir;
          const QString svg = dir.filePath("sweep.svg");
          const Status st = perception::writeSweepSvg(std::filesystem::path(svg.toStdString()), sweepRows_, ss.axis, title.toStdString());
          // Qt's SVG image plugin (qt6-svg) reads it: no link to QtSvg, whose CMake package
          // names the versionless Qt targets this build must not create.
          QImageReader reader(svg, "svg");
          const int w = std::max(320, plot_->width() - 8);
          const QSize native = reader.size();
          if (native.isValid()) reader.setScaledSize(native.scaled(w, 10000, Qt::KeepAspectRatio));
          const QImage image = reader.read();
          if (!st || image.isNull()) {
            fail(tr("The sweep plot could not be drawn: %1").arg(st ? reader.errorString() : QString::fromStdString(st.error().message)));
          } else {
            plot_->setPixmap(QPixmap::fromImage(image));
          }
          emit statusMessage(tr("Sweep done: %n offset(s)", "", static_cast<int>(sweepRows_.size())));
        }
        emit jobFinished();
      });
}

void RegistrationPanel::waitForJob() { task_->waitForFinished(std::numeric_limits<int>::max()); }

void RegistrationPanel::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  updateView();
}

void RegistrationPanel::hideEvent(QHideEvent* e) {
  QWidget::hideEvent(e);
  updateView();
}

QString RegistrationPanel::resultText() const { return resultLabel_->text(); }
QString RegistrationPanel::errorText() const { return error_->text(); }

void RegistrationPanel::setShowAfter(bool after) {
  (after ? after_ : before_)->setChecked(true);
  updateView();
}

void RegistrationPanel::setPartOffset(double xMm, double yMm, double zMm, double yawDeg) {
  offset_[0]->setValue(xMm);
  offset_[1]->setValue(yMm);
  offset_[2]->setValue(zMm);
  offset_[3]->setValue(yawDeg);
}

void RegistrationPanel::setMethod(perception::RegistrationMethod method) {
  method_->setCurrentIndex(method_->findData(static_cast<int>(method)));
}

void RegistrationPanel::setIterations(int iterations) { iterations_->setValue(iterations); }

void RegistrationPanel::setDonEnabled(bool enabled) { donOn_->setChecked(enabled); }

void RegistrationPanel::setSweep(perception::SweepAxis axis, double max, int steps) {
  sweepAxis_->setCurrentText(QString::fromStdString(perception::toString(axis)));
  sweepMax_->setValue(max);
  sweepSteps_->setValue(steps);
}

void RegistrationPanel::showResult() {
  if (!result_) {
    resultLabel_->setText(scenes_.empty() ? tr("Capture or load the scene clouds, then register.") : tr("Ready to register."));
  } else {
    const auto& r = *result_;
    QString text = tr("<b>%1</b> after %2 iterations, %3 s<br>fitness %4 mm², RMSE %5 mm, inliers %6 %, coverage %7 %, "
                      "tilt %8°<br>T_world_part: %9")
                       .arg(r.converged ? tr("Converged") : tr("Not converged"))
                       .arg(r.iterations)
                       .arg(r.time, 0, 'f', 2)
                       .arg(r.fitness * 1e6, 0, 'f', 2)
                       .arg(r.rmse * 1e3, 0, 'f', 2)
                       .arg(r.inlierRatio * 100, 0, 'f', 1)
                       .arg(r.coverage * 100, 0, 'f', 1)
                       .arg(units::radToDeg(r.tilt), 0, 'f', 1)
                       .arg(poseText(r.T_scene_model));
    if (!r.converged) text += tr("<br>verdict: %1").arg(QString::fromStdString(r.message).toHtmlEscaped());
    if (truePose_) {
      const auto e = geometry::poseError(r.T_scene_model, *truePose_);
      text += tr("<br>error to the true pose: %1 mm, %2°").arg(e.translation * 1e3, 0, 'f', 2).arg(units::radToDeg(e.rotation), 0, 'f', 3);
    }
    resultLabel_->setText(text);
  }
  updateApply();
  registerButton_->setEnabled(!scenes_.empty() && !task_->isRunning());
  updateView();
}

void RegistrationPanel::updateView() {
  cropEditor_->setViewActive(isVisible());
  if (!sceneActor_) return;
  const auto model = doc_->model();
  perception::PointCloud merged;
  for (const auto& c : scenes_) merged.append(c);
  sceneActor_->setCloud(merged);
  sceneActor_->setVisible(!scenes_.empty() && isVisible());
  const bool after = after_->isChecked() && result_;
  if (modelCloud_ && model) {
    modelActor_->setCloud(*modelCloud_);
    modelActor_->setPose(after ? result_->T_scene_model : model->cell.workpiece.T_world_part);
    modelActor_->setVisible(!scenes_.empty() && isVisible());
  } else {
    modelActor_->setVisible(false);
  }
}

}  // namespace weldcell::widgets
