#include "widgets/plots/TrajectoryPlotsPanel.hpp"

#include <QTabWidget>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <limits>

#include "common/Units.hpp"
#include "widgets/plots/PlotWidget.hpp"

namespace weldcell::widgets {

TrajectoryPlotsPanel::TrajectoryPlotsPanel(QWidget* parent)
    : QWidget(parent),
      tabs_(new QTabWidget(this)),
      positions_(new PlotWidget(this)),
      velocities_(new PlotWidget(this)),
      cPos_(new PlotWidget(this)),
      cOrient_(new PlotWidget(this)),
      speed_(new PlotWidget(this)) {
  setObjectName("TrajectoryPlotsPanel");
  positions_->setTitle(tr("Joint positions"));
  positions_->setAxisLabels(tr("time [s]"), tr("angle [deg]"));
  velocities_->setTitle(tr("Joint velocities"));
  velocities_->setAxisLabels(tr("time [s]"), tr("velocity [deg/s]"));
  cPos_->setTitle(tr("c_pos: TCP distance to the transition's target"));
  cPos_->setAxisLabels(tr("time [s]"), tr("c_pos [mm]"));
  cOrient_->setTitle(tr("c_orient: TCP orientation distance to the target"));
  cOrient_->setAxisLabels(tr("time [s]"), tr("c_orient [-]"));
  speed_->setTitle(tr("TCP speed"));
  speed_->setAxisLabels(tr("time [s]"), tr("speed [mm/s]"));
  auto* costs = new QWidget(this);
  auto* costLayout = new QHBoxLayout(costs);  // side by side: the bottom dock is wide, not tall
  costLayout->setContentsMargins(0, 0, 0, 0);
  costLayout->addWidget(cPos_);
  costLayout->addWidget(cOrient_);
  tabs_->addTab(positions_, tr("Positions"));
  tabs_->addTab(velocities_, tr("Velocities"));
  tabs_->addTab(costs, tr("TCP costs"));
  tabs_->addTab(speed_, tr("TCP speed"));
  tabs_->setTabToolTip(0, tr("Joint angles of the planned trajectory over time"));
  tabs_->setTabToolTip(1, tr("Joint velocities over time (time-parameterised within the limits)"));
  tabs_->setTabToolTip(2, tr("c_pos and c_orient along the path, per transition (paper eq. 3-4)"));
  tabs_->setTabToolTip(3, tr("The TCP's speed and, while welding, the travel speed of the weld procedure"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tabs_);
}

void TrajectoryPlotsPanel::setPath(std::shared_ptr<const PlannedPath> path) {
  if (!path || !path->hasTrajectory()) {
    for (auto* p : {positions_, velocities_, cPos_, cOrient_, speed_}) p->clear();
    return;
  }
  const auto& traj = path->trajectory();
  const auto dof = traj.points.front().q.size();
  std::vector<PlotWidget::Series> q(static_cast<std::size_t>(dof)), qd(static_cast<std::size_t>(dof));
  for (Eigen::Index j = 0; j < dof; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const QString name = k < traj.jointNames.size() ? QString::fromStdString(traj.jointNames[k]) : tr("joint %1").arg(j + 1);
    q[k] = {name, PlotWidget::seriesColour(static_cast<int>(j)), {}, {}};
    qd[k] = q[k];
    for (const auto& p : traj.points) {
      q[k].x.push_back(p.t);
      q[k].y.push_back(units::radToDeg(p.q[j]));
      qd[k].x.push_back(p.t);
      qd[k].y.push_back(p.qd.size() == dof ? units::radToDeg(p.qd[j]) : 0.0);
    }
  }
  positions_->setSeries(std::move(q));
  velocities_->setSeries(std::move(qd));
  PlotWidget::Series pos{tr("c_pos"), PlotWidget::seriesColour(0), {}, {}};
  PlotWidget::Series orient{tr("c_orient"), PlotWidget::seriesColour(1), {}, {}};
  std::size_t leg = 0;
  for (const auto& l : path->result.legs) {
    if (l.trajectory.empty()) continue;
    const double t0 = leg < path->legStart.size() ? path->legStart[leg] : 0.0;
    ++leg;
    for (const auto& c : l.costCurve) {
      pos.x.push_back(t0 + c.t);
      pos.y.push_back(c.cPos * 1e3);
      orient.x.push_back(t0 + c.t);
      orient.y.push_back(c.cOrient);
    }
  }
  cPos_->setSeries({pos});
  cOrient_->setSeries({orient});
  // TCP speed from the TCP positions; the weld speed as steps over the welds (broken between)
  PlotWidget::Series tcp{tr("TCP speed"), PlotWidget::seriesColour(0), {}, {}};
  const auto& pts = traj.points;
  for (std::size_t i = 1; i < pts.size() && i < path->tcpWorld.size(); ++i) {
    const double dt = pts[i].t - pts[i - 1].t;
    if (dt <= 1e-9) continue;
    tcp.x.push_back(0.5 * (pts[i].t + pts[i - 1].t));
    tcp.y.push_back(1e3 * (path->tcpWorld[i] - path->tcpWorld[i - 1]).norm() / dt);
  }
  std::vector<PlotWidget::Series> speeds{tcp};
  std::vector<std::pair<double, double>> bands;
  if (!path->arcSpans.empty()) {
    PlotWidget::Series weldSpeed{tr("weld speed"), QColor(255, 120, 0), {}, {}};
    for (const auto& a : path->arcSpans) {
      weldSpeed.x.insert(weldSpeed.x.end(), {a.t0, a.t1, a.t1});
      weldSpeed.y.insert(weldSpeed.y.end(), {1e3 * a.speed, 1e3 * a.speed, std::numeric_limits<double>::quiet_NaN()});
      bands.emplace_back(a.t0, a.t1);
    }
    speeds.push_back(std::move(weldSpeed));
  }
  speed_->setSeries(std::move(speeds));
  for (auto* p : {positions_, velocities_, cPos_, cOrient_, speed_}) p->setBands(bands, bands.empty() ? QString() : tr("arc on"));
}

void TrajectoryPlotsPanel::setTime(double t) {
  for (auto* p : {positions_, velocities_, cPos_, cOrient_, speed_}) p->setMarker(t);
}

}  // namespace weldcell::widgets
