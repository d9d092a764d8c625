#include "project/CellEdits.hpp"

#include <algorithm>

namespace weldcell::project {
namespace {

std::string cellName(const Cell& cell) { return cell.sourcePath.empty() ? std::string("cell") : cell.sourcePath.string(); }

Status checkGoalIndex(const Cell& cell, int index) {
  if (index < 0 || index >= static_cast<int>(cell.goals.size()))
    return Error::invalid(cellName(cell) + ": no goal " + std::to_string(index) + " (the cell has " +
                          std::to_string(cell.goals.size()) + ")");
  return Status::success();
}

Status checkGoalName(const Cell& cell, const std::string& name, int except) {
  if (name.empty()) return Error::invalid(cellName(cell) + ": a goal needs a name");
  const int other = cell.goalIndex(name);
  if (other >= 0 && other != except) return Error::invalid(cellName(cell) + ": there is already a goal named '" + name + "'");
  return Status::success();
}

std::size_t at(int index) { return static_cast<std::size_t>(index); }

}  // namespace

std::string uniqueGoalName(const Cell& cell, const std::string& base) {
  if (cell.goalIndex(base) < 0) return base;
  for (int n = 2;; ++n) {
    std::string candidate = base + " " + std::to_string(n);
    if (cell.goalIndex(candidate) < 0) return candidate;
  }
}

Result<Cell> addGoal(const Cell& cell, Goal goal, int index) {
  if (auto s = checkGoalName(cell, goal.name, -1); !s) return s.error();
  Cell out = cell;
  if (index < 0 || index > static_cast<int>(out.goals.size())) index = static_cast<int>(out.goals.size());
  out.goals.insert(out.goals.begin() + index, std::move(goal));
  return out;
}

Result<Cell> renameGoal(const Cell& cell, int index, const std::string& name) {
  if (auto s = checkGoalIndex(cell, index); !s) return s.error();
  if (auto s = checkGoalName(cell, name, index); !s) return s.error();
  Cell out = cell;
  out.goals[at(index)].name = name;
  return out;
}

Result<Cell> moveGoal(const Cell& cell, int from, int to) {
  if (auto s = checkGoalIndex(cell, from); !s) return s.error();
  if (auto s = checkGoalIndex(cell, to); !s) return s.error();
  Cell out = cell;
  Goal g = std::move(out.goals[at(from)]);
  out.goals.erase(out.goals.begin() + from);
  out.goals.insert(out.goals.begin() + to, std::move(g));
  return out;
}

Result<Cell> removeGoal(const Cell& cell, int index) {
  if (auto s = checkGoalIndex(cell, index); !s) return s.error();
  Cell out = cell;
  out.goals.erase(out.goals.begin() + index);
  return out;
}

Result<Cell> setGoalPose(const Cell& cell, int index, const geometry::Pose& T_world_tcp) {
  if (auto s = checkGoalIndex(cell, index); !s) return s.error();
  if (!T_world_tcp.matrix().allFinite()) return Error::invalid(cellName(cell) + ": goal pose is not finite");
  Cell out = cell;
  out.goals[at(index)].T_world_tcp = T_world_tcp;
  return out;
}

Result<Cell> setGoalPreferredConfiguration(const Cell& cell, int index, const Eigen::VectorXd& q) {
  if (auto s = checkGoalIndex(cell, index); !s) return s.error();
  Cell out = cell;
  out.goals[at(index)].preferredConfiguration = q;
  return out;
}

Result<Cell> addMeshFixture(const Cell& cell, const std::filesystem::path& mesh, const geometry::Pose& T_world_fixture) {
  if (mesh.empty()) return Error::invalid(cellName(cell) + ": a mesh fixture needs a file");
  Cell out = cell;
  Fixture f;
  const std::string base = mesh.stem().string().empty() ? std::string("fixture") : mesh.stem().string();
  f.name = base;
  for (int n = 2; out.fixtureIndex(f.name) >= 0; ++n) f.name = base + "_" + std::to_string(n);
  f.shape = Fixture::Shape::Mesh;
  f.mesh = std::filesystem::absolute(mesh);
  f.T_world_fixture = T_world_fixture;
  out.fixtures.push_back(std::move(f));
  return out;
}

Result<Cell> setWorkpieceMesh(const Cell& cell, const std::filesystem::path& mesh) {
  if (mesh.empty()) return Error::invalid(cellName(cell) + ": a mesh workpiece needs a file");
  Cell out = cell;
  out.workpiece.joint.reset();
  out.workpiece.mesh = std::filesystem::absolute(mesh);
  if (!mesh.stem().empty()) out.workpiece.name = mesh.stem().string();
  for (auto& g : out.goals) g.source.reset();
  return out;
}

}  // namespace weldcell::project
