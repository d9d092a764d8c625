#include "planning/detail/OmplAdapters.hpp"

#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <string>

#include "common/Diagnostics.hpp"
#include "planning/detail/DeterministicPrmStar.hpp"

namespace weldcell::planning::detail {

double kBiTrrtTempChangeFactor = 2.0;

JointVector toJoints(const ob::State* s, unsigned dof) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(v, dof);
}

void fromJoints(const JointVector& q, ob::State* s) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (Eigen::Index i = 0; i < q.size(); ++i) v[i] = q[i];
}

bool ValidityChecker::isValid(const ob::State* state) const {
  const auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (unsigned i = 0; i < dof_; ++i) q_[i] = v[i];
  ++checks_;
  return world_.isValid(q_);
}

unsigned JointMotionValidator::steps(const ob::State* s1, const ob::State* s2) const {
  const auto* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
  const auto* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
  double m = 0.0;
  for (unsigned i = 0; i < dof_; ++i) m = std::max(m, std::abs(b[i] - a[i]));
  return std::max(1u, static_cast<unsigned>(std::ceil(m / resolution_)));
}

bool JointMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (!si_->isValid(s2)) {
    ++invalid_;
    return false;
  }
  const unsigned n = steps(s1, s2);
  if (n <= 1) {
    ++valid_;
    return true;
  }
  // bisection order over the interior states 1..n-1
  ob::State* test = si_->allocState();
  bool ok = true;
  std::vector<std::pair<unsigned, unsigned>> queue{{1, n - 1}};
  for (std::size_t head = 0; head < queue.size() && ok; ++head) {
    const auto [lo, hi] = queue[head];
    if (lo > hi) continue;
    const unsigned mid = (lo + hi) / 2;
    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(mid) / n, test);
    if (!si_->isValid(test)) ok = false;
    if (mid > lo) queue.emplace_back(lo, mid - 1);
    if (mid < hi) queue.emplace_back(mid + 1, hi);
  }
  si_->freeState(test);
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool JointMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
  const unsigned n = steps(s1, s2);
  ob::State* test = si_->allocState();
  bool ok = true;
  for (unsigned k = 1; k <= n; ++k) {
    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / n, test);
    if (!si_->isValid(test)) {
      lastValid.second = static_cast<double>(k - 1) / n;
      if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
      ok = false;
      break;
    }
  }
  si_->freeState(test);
  ok ? ++valid_ : ++invalid_;
  return ok;
}

ob::Cost TcpStateCostObjective::stateCost(const ob::State* s) const { return ob::Cost(c(toJoints(s, dof_))); }

ob::Cost TcpCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const JointVector a = toJoints(s1, dof()), b = toJoints(s2, dof());
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step_)));
  double sum = 0.0, prev = c(a);
  for (int k = 1; k <= n; ++k) {
    const double ck = c(a + (static_cast<double>(k) / n) * (b - a));
    sum += 0.5 * (prev + ck);
    prev = ck;
  }
  return ob::Cost(sum * len / n);
}

ob::Cost TcpTransitionObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(std::max(0.0, stateCost(s2).value() - stateCost(s1).value()));
}

ob::PlannerPtr makePlanner(PlannerType type, const ob::SpaceInformationPtr& si, double range) {
  namespace og = ompl::geometric;
  switch (type) {
    case PlannerType::BiTRRT: {
      auto p = std::make_shared<og::BiTRRT>(si);
      // warm up faster after a refused climb (OMPL: 0.1). The goal tree must climb c_pos away
      // from the goal; with 0.1 some test-cell transitions froze for over a second, with 2.0 none
      p->setTempChangeFactor(kBiTrrtTempChangeFactor);
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerType::PRMstar: return std::make_shared<DeterministicPrmStar>(si);
    case PlannerType::LBTRRT: {
      auto p = std::make_shared<og::LBTRRT>(si);
      p->setGoalBias(0.15);  // unidirectional: pull harder towards the (single) goal
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerType::RRTConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerType::RRTstar: {
      auto p = std::make_shared<og::RRTstar>(si);
      p->setGoalBias(0.15);
      if (range > 0) p->setRange(range);
      // Rewire within a radius, min(range, r* (log n / n)^(1/d)), not among the k nearest: OMPL's
      // k = 1.1 2^(d+1) e (1 + 1/d) log n is ~450 log n in 6-D, more than the whole tree until it
      // holds thousands of states, so every new state would cost an integral-cost motion (one
      // TCP pose per few degrees) to every state of the tree, however far. Both rules keep RRT*
      // asymptotically optimal.
      p->setKNearest(false);
      return p;
    }
  }
  return std::make_shared<og::BiTRRT>(si);
}

namespace {
class DiagnosticsOutputHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override {
    // Reseeding before every plan (for reproducibility) makes OMPL complain each time.
    if (text.find("Random number generation already started") != std::string::npos) return;
    using L = ompl::msg::LogLevel;
    const Severity s = level >= L::LOG_ERROR ? Severity::Error : level == L::LOG_WARN ? Severity::Warning
                       : level == L::LOG_INFO ? Severity::Info : Severity::Debug;
    diagnostics::report(s, "ompl", text);
  }
};
}  // namespace

void installOmplLogHandler() {
  static DiagnosticsOutputHandler handler;
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

}  // namespace weldcell::planning::detail
