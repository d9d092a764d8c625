#include "weld/detail/CellCheck.hpp"

#include <algorithm>
#include <optional>

namespace weldcell::weld::detail {

bool checkCell(MapCell& cell, const ReachContext& context) {
  std::optional<kinematics::JointVector> touching;
  auto& sols = cell.solutions;
  const std::size_t before = sols.size();
  sols.erase(std::remove_if(sols.begin(), sols.end(),
                            [&](MapSolution& s) {
                              if (s.collisionChecked) return false;
                              s.collisionChecked = true;
                              if (context.collisionFree(s.q)) return false;
                              touching = s.q;
                              return true;
                            }),
             sols.end());
  if (sols.empty() && cell.state == CellState::Reachable) {
    cell.state = cell.singular ? CellState::Singular : CellState::Colliding;
    if (cell.state == CellState::Colliding && touching && context.contactAt) cell.contact = context.contactAt(*touching);
  }
  return sols.size() != before;
}

}  // namespace weldcell::weld::detail
