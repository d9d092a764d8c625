#include "widgets/planning/PlanStatusText.hpp"

#include <QCoreApplication>

namespace weldcell::widgets {
QString planStatusText(planning::PlanStatus status) {
  using planning::PlanStatus;
  switch (status) {
    case PlanStatus::Success: return QCoreApplication::translate("PlanStatusText", "success");
    case PlanStatus::InvalidInput: return QCoreApplication::translate("PlanStatusText", "invalid input");
    case PlanStatus::StartOutOfLimits: return QCoreApplication::translate("PlanStatusText", "start out of limits");
    case PlanStatus::StartInCollision: return QCoreApplication::translate("PlanStatusText", "start in collision");
    case PlanStatus::GoalOutOfLimits: return QCoreApplication::translate("PlanStatusText", "goal out of limits");
    case PlanStatus::GoalInCollision: return QCoreApplication::translate("PlanStatusText", "goal in collision");
    case PlanStatus::NoSolution: return QCoreApplication::translate("PlanStatusText", "no solution");
    case PlanStatus::Cancelled: return QCoreApplication::translate("PlanStatusText", "cancelled");
    case PlanStatus::CheckFailed: return QCoreApplication::translate("PlanStatusText", "check failed");
  }
  return QString::fromLatin1(planning::toString(status));
}

QString checkIssueText(planning::CheckIssue::Kind kind) {
  using Kind = planning::CheckIssue::Kind;
  switch (kind) {
    case Kind::Format: return QCoreApplication::translate("PlanStatusText", "malformed trajectory");
    case Kind::Start: return QCoreApplication::translate("PlanStatusText", "wrong start");
    case Kind::PositionLimit: return QCoreApplication::translate("PlanStatusText", "joint limit");
    case Kind::Velocity: return QCoreApplication::translate("PlanStatusText", "velocity limit");
    case Kind::Acceleration: return QCoreApplication::translate("PlanStatusText", "acceleration limit");
    case Kind::Collision: return QCoreApplication::translate("PlanStatusText", "collision");
  }
  return {};
}

QString checkVerdictText(const PlannedPath& path) {
  const auto& r = path.result;
  if (!path.checkPerformed) {
    if (!r.legs.empty() && !r.legs.back().ok())
      return QCoreApplication::translate("PlanStatusText", "not checked: %1").arg(planStatusText(r.legs.back().status));
    return r.message.empty() ? QCoreApplication::translate("PlanStatusText", "not checked")
                             : QCoreApplication::translate("PlanStatusText", "not checked: %1")
                                   .arg(QString::fromStdString(r.message));
  }
  const auto& check = r.check;
  if (check.passed)
    return QCoreApplication::translate("PlanStatusText", "passed (%1 states checked)")
        .arg(static_cast<qulonglong>(check.statesChecked));  // no group separator: "15741" reads in any language
  if (check.issues.empty()) return QCoreApplication::translate("PlanStatusText", "failed");
  const planning::CheckIssue* first = &check.issues.front();
  for (const auto& i : check.issues)
    if (i.t < first->t) first = &i;
  // the detail (link names, joint values) stays as the core wrote it
  return QCoreApplication::translate("PlanStatusText", "failed: %1 at t = %2 s (%3)")
      .arg(checkIssueText(first->kind))
      .arg(first->t, 0, 'f', 3)
      .arg(QString::fromStdString(first->message));
}

QString planOutcomeText(const PlannedPath& path) {
  if (!path.passed()) return checkVerdictText(path);
  if (path.sequence)
    return QCoreApplication::translate("PlanStatusText", "all %1 transitions planned and checked")
        .arg(path.result.legs.size());
  return QCoreApplication::translate("PlanStatusText", "transition planned and checked");
}

}  // namespace weldcell::widgets
