#include "widgets/timeline/TimelinePanel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/document/CellDocument.hpp"
#include "widgets/timeline/TimelineBar.hpp"

namespace weldcell::widgets {
namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
}

TimelinePanel::TimelinePanel(CellDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      bar_(new TimelineBar(this)),
      play_(new QToolButton(this)),
      rewind_(new QToolButton(this)),
      speedBox_(new QComboBox(this)),
      loop_(new QCheckBox(tr("Loop"), this)),
      label_(new QLabel(this)),
      timer_(new QTimer(this)) {
  setObjectName("TimelinePanel");
  play_->setObjectName("play");
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play / pause the trajectory (Space)"));
  rewind_->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
  rewind_->setToolTip(tr("Back to the start (Home)"));
  speedBox_->setObjectName("speed");
  for (double s : kSpeeds) speedBox_->addItem(QStringLiteral("%1×").arg(s), s);
  speedBox_->setCurrentIndex(2);
  speedBox_->setToolTip(tr("Playback speed relative to real time"));
  loop_->setObjectName("loop");
  loop_->setToolTip(tr("Start again at the end"));
  label_->setObjectName("timeLabel");
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance(QStringLiteral("000.00 / 000.00 s")));
  label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(6, 2, 6, 2);
  row->addWidget(rewind_);
  row->addWidget(play_);
  row->addWidget(bar_, 1);
  row->addWidget(label_);
  row->addWidget(speedBox_);
  row->addWidget(loop_);

  timer_->setInterval(16);
  connect(timer_, &QTimer::timeout, this, &TimelinePanel::tick);
  connect(play_, &QToolButton::clicked, this, &TimelinePanel::togglePlay);
  connect(rewind_, &QToolButton::clicked, this, [this] { setTime(0.0); });
  connect(bar_, &TimelineBar::scrubbed, this, [this](double t) {
    pause();
    setTime(t);
  });
  connect(speedBox_, &QComboBox::currentIndexChanged, this, [this](int i) { speed_ = speedBox_->itemData(i).toDouble(); });
  connect(document_, &CellDocument::modelReset, this, [this] { setPath(nullptr); });
  setPath(nullptr);
}

void TimelinePanel::setPath(std::shared_ptr<const PlannedPath> path) {
  pause();
  path_ = std::move(path);
  std::vector<TimelineBar::Span> spans;
  std::vector<TimelineBar::Mark> marks;
  std::vector<double> legs;
  std::vector<TimelineBar::Span> arcs;
  double duration = 0.0;
  if (path_ && path_->hasTrajectory()) {
    duration = path_->trajectory().duration();
    for (const auto& s : path_->spans)
      spans.push_back({s.t0, s.t1, QString::fromLatin1(planning::toString(s.kind)) + ": " + QString::fromStdString(s.message)});
    for (const auto& w : path_->trajectory().waypoints) marks.push_back({w.t, QString::fromStdString(w.label), w.approach});
    legs = path_->legStart;
    for (const auto& a : path_->arcSpans)
      arcs.push_back({a.t0, a.t1, tr("%1, pass %2 at %3 mm/s").arg(QString::fromStdString(a.section)).arg(a.pass + 1).arg(1e3 * a.speed, 0, 'f', 1)});
  }
  bar_->setContent(duration, std::move(spans), std::move(marks), std::move(legs), std::move(arcs));
  const bool has = duration > 0;
  play_->setEnabled(has);
  rewind_->setEnabled(has);
  t_ = 0.0;
  if (has) setTime(0.0);
  updateLabel();
}

void TimelinePanel::setTime(double t) {
  if (!path_ || !path_->hasTrajectory()) return;
  t_ = std::clamp(t, 0.0, path_->trajectory().duration());
  bar_->setCursorTime(t_);
  const auto q = path_->trajectory().positionAt(t_);
  if (document_->model() && q.size() == document_->model()->robot.dof()) document_->setDisplayedJoints(q);
  updateLabel();
  emit timeChanged(t_);
}

void TimelinePanel::play() {
  if (!path_ || !path_->hasTrajectory()) return;
  if (t_ >= path_->trajectory().duration()) setTime(0.0);
  clock_.start();
  timer_->start();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void TimelinePanel::pause() {
  timer_->stop();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void TimelinePanel::togglePlay() { isPlaying() ? pause() : play(); }
bool TimelinePanel::isPlaying() const { return timer_->isActive(); }

void TimelinePanel::setSpeed(double factor) {
  int best = 0;
  for (int i = 0; i < speedBox_->count(); ++i)
    if (std::abs(speedBox_->itemData(i).toDouble() - factor) < std::abs(speedBox_->itemData(best).toDouble() - factor)) best = i;
  speedBox_->setCurrentIndex(best);
  speed_ = speedBox_->itemData(best).toDouble();
}

void TimelinePanel::setLoop(bool loop) { loop_->setChecked(loop); }
bool TimelinePanel::loops() const { return loop_->isChecked(); }

void TimelinePanel::advance(double wallSeconds) {
  if (!path_ || !path_->hasTrajectory()) return;
  const double duration = path_->trajectory().duration();
  double t = t_ + wallSeconds * speed_;
  if (t >= duration) {
    if (loops() && duration > 0) {
      t = std::fmod(t, duration);
    } else {
      t = duration;
      pause();
    }
  }
  setTime(t);
}

void TimelinePanel::tick() {
  const double dt = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  clock_.restart();
  advance(dt);
}

void TimelinePanel::updateLabel() {
  const double duration = path_ && path_->hasTrajectory() ? path_->trajectory().duration() : 0.0;
  label_->setText(tr("%1 / %2 s").arg(t_, 0, 'f', 2).arg(duration, 0, 'f', 2));
}

}  // namespace weldcell::widgets
