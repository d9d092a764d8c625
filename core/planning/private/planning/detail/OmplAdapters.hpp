#pragma once
/// @file
/// @brief Private to core/planning: OMPL adapters (validity checker, motion validator at a
/// fixed joint resolution, the paper's integral-cost objective, planner factory). Include
/// only from .cpp files of this module (it names OMPL types).

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <atomic>
#include <memory>
#include <mutex>

#include "collision/CollisionWorld.hpp"
#include "planning/PlanningTypes.hpp"
#include "planning/TcpCost.hpp"

namespace weldcell::planning::detail {

namespace ob = ompl::base;

JointVector toJoints(const ob::State* s, unsigned dof);
void fromJoints(const JointVector& q, ob::State* s);

/// Validity from the collision world. One thread only: every planner we make (PRM* included,
/// see DeterministicPrmStar) checks states from the calling thread.
class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, collision::CollisionWorld world)
      : ob::StateValidityChecker(si), world_(std::move(world)), dof_(si->getStateDimension()), q_(dof_) {}
  bool isValid(const ob::State* state) const override;
  std::uint64_t checks() const { return checks_; }

 private:
  collision::CollisionWorld world_;
  unsigned dof_;
  mutable JointVector q_;
  mutable std::uint64_t checks_ = 0;
};

/// Motion checks with every joint stepping at most `resolution` [rad]; the end state first,
/// then bisection order (far-from-known states first).
class JointMotionValidator : public ob::MotionValidator {
 public:
  JointMotionValidator(const ob::SpaceInformationPtr& si, double resolution)
      : ob::MotionValidator(si), resolution_(resolution), dof_(si->getStateDimension()) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override;

 private:
  [[nodiscard]] unsigned steps(const ob::State* s1, const ob::State* s2) const;
  double resolution_;
  unsigned dof_;
};

/// An objective whose state cost is the TCP cost c(q) of `type` (TcpCostModel::stateCost).
class TcpStateCostObjective : public ob::OptimizationObjective {
 public:
  TcpStateCostObjective(const ob::SpaceInformationPtr& si, TcpCostModel cost, ObjectiveType type, CostWeights weights)
      : ob::OptimizationObjective(si), cost_(std::move(cost)), type_(type), weights_(weights),
        dof_(si->getStateDimension()) {}
  ob::Cost stateCost(const ob::State* s) const override;

 protected:
  [[nodiscard]] double c(const JointVector& q) const { return cost_.stateCost(type_, q, weights_); }
  [[nodiscard]] unsigned dof() const { return dof_; }

 private:
  TcpCostModel cost_;
  ObjectiveType type_;
  CostWeights weights_;
  unsigned dof_;
};

/// IC = integral of c ds along the joint path, trapezoids of at most `step` [rad] (Euclidean in
/// joint space). Own step rather than the space's segment length, which BiTRRT also uses for
/// its connection range.
class TcpCostObjective : public TcpStateCostObjective {
 public:
  TcpCostObjective(const ob::SpaceInformationPtr& si, TcpCostModel cost, ObjectiveType type, CostWeights weights,
                   double step)
      : TcpStateCostObjective(si, std::move(cost), type, weights), step_(step) {
    description_ = "TCP integral cost";
  }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override;

 private:
  double step_;
};

/// BiTRRT's objective (T-RRT's Metropolis test on the state cost): stateCost = c(q), the cost of
/// a motion is the uphill part max(0, c(s2) - c(s1)) (mechanical work), so descending towards
/// the target is free and climbing is accepted with a temperature-controlled probability.
class TcpTransitionObjective : public TcpStateCostObjective {
 public:
  TcpTransitionObjective(const ob::SpaceInformationPtr& si, TcpCostModel cost, ObjectiveType type, CostWeights weights)
      : TcpStateCostObjective(si, std::move(cost), type, weights) {
    description_ = "TCP state-cost work";
  }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override;
};

/// range [rad]: tree extension step; 0 keeps OMPL's default (a fifth of the space's extent).
ob::PlannerPtr makePlanner(PlannerType type, const ob::SpaceInformationPtr& si, double range = 0.0);
/// BiTRRT temperature change factor (log scale, OMPL default 0.1); a variable for tuning runs.
extern double kBiTrrtTempChangeFactor;

/// Routes OMPL's console to weldcell::diagnostics (once per process).
void installOmplLogHandler();

}  // namespace weldcell::planning::detail
