#include "project/SectionGoals.hpp"

#include <cmath>

#include "common/Units.hpp"

namespace weldcell::project {

std::vector<Goal> goalsFromSections(const CellModel& model, const SectionGoalOptions& options) {
  std::vector<Goal> goals;
  std::vector<int> perBrace;
  for (const auto& s : model.sections) {
    if (static_cast<int>(perBrace.size()) <= s.brace) perBrace.resize(static_cast<std::size_t>(s.brace) + 1, 0);
    Goal g;
    g.name = sectionId(s);
    g.source = SectionRef{s.brace, perBrace[static_cast<std::size_t>(s.brace)]++};
    const geometry::Pose T_world_approach = model.cell.workpiece.T_world_part * s.T_part_approach;
    g.T_world_tcp = T_world_approach;
    if (options.spinStep > 0) {
      const int steps = static_cast<int>(std::floor(units::kPi / options.spinStep + 1e-9));
      for (int k = 0; k <= 2 * steps; ++k) {
        const int turn = (k + 1) / 2 * (k % 2 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
        if (k > 0 && std::abs(turn) * options.spinStep > units::kPi - 1e-9 && turn < 0) continue;  // +-pi once
        Goal candidate = g;
        candidate.T_world_tcp = T_world_approach * Eigen::AngleAxisd(turn * options.spinStep, Eigen::Vector3d::UnitZ());
        if (solveGoal(model, candidate, options.collisionFree).reachable()) {
          g.T_world_tcp = candidate.T_world_tcp;
          break;
        }
      }
    }
    goals.push_back(std::move(g));
  }
  return goals;
}

}  // namespace weldcell::project
