#include "widgets/clouds/CloudPanel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "perception/CloudIO.hpp"
#include "project/CellPerception.hpp"
#include "widgets/document/CellDocument.hpp"
#include "widgets/scene/CloudLayer.hpp"
#include "widgets/tasks/BackgroundTask.hpp"

namespace weldcell::widgets {

CloudPanel::CloudPanel(CellDocument* document, CloudLayer* layer, QWidget* parent)
    : QWidget(parent),
      document_(document),
      layer_(layer),
      task_(new BackgroundTask(this)),
      list_(new QListWidget(this)),
      capture_(new QPushButton(tr("&Capture"), this)),
      remove_(new QPushButton(tr("Remove"), this)),
      colour_(new QComboBox(this)),
      size_(new QDoubleSpinBox(this)),
      status_(new QLabel(this)) {
  setObjectName("CloudPanel");
  auto* load = new QPushButton(tr("&Load…"), this);
  load->setToolTip(tr("Load a point cloud (PCD or PLY, world frame) (Ctrl+L)"));
  capture_->setObjectName("capture");
  capture_->setToolTip(tr("Capture a noisy cloud from each virtual RGB-D sensor of the cell"));
  remove_->setToolTip(tr("Remove the selected cloud from the view"));
  list_->setObjectName("clouds");
  list_->setToolTip(tr("Clouds in the view; untick to hide"));
  colour_->setObjectName("colourMode");
  colour_->addItem(tr("By source"), static_cast<int>(CloudLayer::ColourMode::BySource));
  colour_->addItem(tr("By height"), static_cast<int>(CloudLayer::ColourMode::ByHeight));
  colour_->setToolTip(tr("One colour per cloud, or a blue-to-red map of the height (z)"));
  size_->setObjectName("pointSize");
  size_->setRange(1.0, 12.0);
  size_->setSingleStep(1.0);
  size_->setDecimals(0);
  size_->setSuffix(tr(" px"));
  size_->setValue(layer_->pointSize());
  size_->setToolTip(tr("Size of the points on screen"));
  status_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(load);
  buttons->addWidget(capture_);
  buttons->addWidget(remove_);
  auto* form = new QFormLayout;
  form->addRow(tr("Colour"), colour_);
  form->addRow(tr("Point size"), size_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(list_, 1);
  layout->addLayout(form);
  layout->addWidget(status_);

  connect(load, &QPushButton::clicked, this, &CloudPanel::loadWithDialog);
  connect(capture_, &QPushButton::clicked, this, &CloudPanel::capture);
  connect(remove_, &QPushButton::clicked, this, [this] {
    const int row = list_->currentRow();
    if (row < 0) return;
    layer_->remove(row);
    rebuildList();
    emit changed();
  });
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    layer_->setVisible(list_->row(item), item->checkState() == Qt::Checked);
    emit changed();
  });
  connect(colour_, &QComboBox::currentIndexChanged, this, [this] {
    layer_->setColourMode(static_cast<CloudLayer::ColourMode>(colour_->currentData().toInt()));
    emit changed();
  });
  connect(size_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    layer_->setPointSize(v);
    emit changed();
  });
  connect(task_, &BackgroundTask::progressed, this, [this](double, const QString& s) { status_->setText(s); });
  connect(document_, &CellDocument::modelReset, this, [this] {
    layer_->clear();
    rebuildList();
    emit changed();
  });
  rebuildList();
}

bool CloudPanel::loadFile(const QString& path, QString* error) {
  auto cloud = perception::loadCloud(path.toStdString());
  if (!cloud) {
    if (error) *error = QString::fromStdString(cloud.error().message);
    return false;
  }
  addCloud(QFileInfo(path).fileName().toStdString(), *cloud);
  return true;
}

void CloudPanel::addCloud(const std::string& name, const perception::PointCloud& cloud) {
  layer_->add(name, cloud);
  rebuildList();
  emit changed();
}

void CloudPanel::setColourByHeight(bool byHeight) {
  colour_->setCurrentIndex(colour_->findData(static_cast<int>(byHeight ? CloudLayer::ColourMode::ByHeight
                                                                        : CloudLayer::ColourMode::BySource)));
}

std::size_t CloudPanel::totalPoints() const { return layer_->totalPoints(); }

void CloudPanel::loadWithDialog() {
  QSettings settings;
  const QString file = QFileDialog::getOpenFileName(this, tr("Load point cloud"), settings.value("clouds/lastDir").toString(),
                                                    tr("Point clouds (*.pcd *.ply);;All files (*)"));
  if (file.isEmpty()) return;
  settings.setValue("clouds/lastDir", QFileInfo(file).absolutePath());
  QString error;
  if (!loadFile(file, &error)) {
    status_->setText(error);
    emit problem(error);
  }
}

bool CloudPanel::capture() {
  const auto model = document_->model();
  if (!model || task_->isRunning()) return false;
  const std::uint64_t seed = static_cast<std::uint64_t>(++captures_);
  capture_->setEnabled(false);
  return startTask<Result<std::vector<perception::PointCloud>>>(
      *task_,
      [model, seed](const Progress& p) {
        project::CellCaptureOptions o;
        o.T_world_part_real = model->cell.workpiece.T_world_part;  // the cell as it is
        o.seed = seed;
        return project::captureCell(*model, o, p);
      },
      [this, model](Result<std::vector<perception::PointCloud>> r) {
        capture_->setEnabled(true);
        if (!r) {
          const QString msg = QString::fromStdString(r.error().message);
          status_->setText(msg);
          emit problem(msg);
          return;
        }
        for (std::size_t i = 0; i < r->size(); ++i) {
          const std::string sensor = i < model->cell.sensors.size() ? model->cell.sensors[i].name : "sensor";
          layer_->add(sensor + " #" + std::to_string(captures_), (*r)[i]);
        }
        rebuildList();
        emit changed();
      });
}

void CloudPanel::rebuildList() {
  const QSignalBlocker block(list_);
  list_->clear();
  for (int i = 0; i < layer_->count(); ++i) {
    auto* item = new QListWidgetItem(
        tr("%1 — %2 points").arg(QString::fromStdString(layer_->name(i))).arg(QLocale().toString(static_cast<qulonglong>(layer_->pointCount(i)))),
        list_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(layer_->isVisible(i) ? Qt::Checked : Qt::Unchecked);
    const auto c = layer_->sourceColour(i);
    QPixmap swatch(12, 12);
    swatch.fill(QColor::fromRgbF(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())));
    item->setIcon(QIcon(swatch));
  }
  remove_->setEnabled(layer_->count() > 0);
  capture_->setEnabled(document_->model() != nullptr && !task_->isRunning());
  status_->setText(layer_->count() == 0 ? tr("No clouds.")
                                        : tr("%1 points in %2 clouds").arg(QLocale().toString(static_cast<qulonglong>(layer_->totalPoints()))).arg(layer_->count()));
}

}  // namespace weldcell::widgets
