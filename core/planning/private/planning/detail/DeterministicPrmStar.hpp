#pragma once
/// @file
/// @brief Private to core/planning: PRM* whose roadmap grows in the calling thread in fixed
/// batches, with a solution check after each, so that a seed reproduces the path (OMPL's PRM
/// checks for solutions from a second thread every millisecond and alternates growing and
/// expanding by wall time, so what it returns depends on thread timing).

#include <ompl/geometric/planners/prm/PRMstar.h>

namespace weldcell::planning::detail {

class DeterministicPrmStar : public ompl::geometric::PRMstar {
 public:
  /// batch: termination-condition polls per growth batch (expansion batches are half as long,
  /// OMPL's 2:1 ratio of growing to expanding).
  explicit DeterministicPrmStar(const ompl::base::SpaceInformationPtr& si, unsigned batch = 64);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

 private:
  unsigned batch_;
};

}  // namespace weldcell::planning::detail
