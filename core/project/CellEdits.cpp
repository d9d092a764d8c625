#include "project/CellEdits.hpp"

#include <algorithm>
#include <set>

#include "geometry/WeldSection.hpp"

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

/// The id must name one of the workpiece's sections; the error lists them.
Status checkSectionId(const Cell& cell, const std::string& id) {
  auto ids = weldSectionIds(cell);
  if (!ids) return ids.error();
  if (std::find(ids->begin(), ids->end(), id) != ids->end()) return Status::success();
  std::string list;
  for (const auto& known : *ids) list += (list.empty() ? "" : ", ") + known;
  return Error::invalid(cellName(cell) + ": no weld section '" + id + "' (sections: " + list + ")");
}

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
  out.workpiece.foundJoint.reset();  // tubes found in another file
  out.workpiece.mesh = std::filesystem::absolute(mesh);
  if (!mesh.stem().empty()) out.workpiece.name = mesh.stem().string();
  for (auto& g : out.goals) g.source.reset();
  return out;
}

Result<Cell> setWorkpieceFoundJoint(const Cell& cell, const std::optional<geometry::FoundJoint>& joint) {
  if (cell.workpiece.joint)
    return Error::invalid(cellName(cell) + ": workpiece '" + cell.workpiece.name +
                          "' is a parametric joint: found tubes belong to a mesh workpiece");
  if (joint)
    if (auto g = geometry::jointGeometry(*joint); !g) return g.error().withContext(cellName(cell) + ": workpiece.found_tubes");
  Cell out = cell;
  out.workpiece.foundJoint = joint;
  for (auto& g : out.goals) g.source.reset();  // the sections they came from are gone or new
  return out;
}

Result<std::vector<std::string>> weldSectionIds(const Cell& cell) {
  if (!cell.workpiece.hasSeams())
    return Error::invalid(cellName(cell) + ": workpiece '" + cell.workpiece.name +
                          "' has no weld sections (a mesh workpiece needs the tubes found in it, or give "
                          "tubular_joint parameters)");
  auto sections = workpieceSections(cell.workpiece);
  if (!sections)
    return sections.error().withContext(cellName(cell) +
                                        (cell.workpiece.joint ? ": workpiece.weld_sections" : ": workpiece.found_tubes"));
  std::vector<std::string> ids;
  for (const auto& section : *sections) ids.push_back(sectionId(section));
  if (ids.empty()) return Error::invalid(cellName(cell) + ": workpiece '" + cell.workpiece.name + "' has no weld sections");
  return ids;
}

Result<Cell> setWorkpieceProcedure(const Cell& cell, const weld::WeldProcedure& procedure) {
  if (auto s = weld::validate(procedure, cellName(cell) + ": workpiece.weld_procedure"); !s) return s.error();
  Cell out = cell;
  out.workpiece.procedure = procedure;
  return out;
}

Result<Cell> setSectionProcedure(const Cell& cell, const std::string& id, const std::optional<weld::WeldProcedure>& procedure) {
  if (auto s = checkSectionId(cell, id); !s) return s.error();
  Cell out = cell;
  if (!procedure) {
    out.workpiece.sectionProcedures.erase(id);
    return out;
  }
  if (auto s = weld::validate(*procedure, cellName(cell) + ": workpiece.section_procedures." + id); !s) return s.error();
  out.workpiece.sectionProcedures[id] = *procedure;
  return out;
}

Result<Cell> setRotationCurve(const Cell& cell, const std::string& id, const std::optional<weld::RotationCurve>& curve) {
  if (auto s = checkSectionId(cell, id); !s) return s.error();
  Cell out = cell;
  if (!curve) {
    out.workpiece.rotationCurves.erase(id);
    return out;
  }
  if (auto s = weld::validate(*curve, cellName(cell) + ": workpiece.rotation_curves." + id); !s) return s.error();
  out.workpiece.rotationCurves[id] = *curve;
  return out;
}

Result<Cell> setProgramOrder(const Cell& cell, const std::vector<std::string>& ids) {
  std::set<std::string> seen;
  for (const auto& id : ids) {
    if (auto s = checkSectionId(cell, id); !s) return s.error();
    if (!seen.insert(id).second)
      return Error::invalid(cellName(cell) + ": workpiece.program_order: section '" + id + "' is listed twice");
  }
  Cell out = cell;
  out.workpiece.programOrder = ids;
  return out;
}

Result<Cell> setSectionSkipped(const Cell& cell, const std::string& id, bool skipped) {
  if (auto s = checkSectionId(cell, id); !s) return s.error();
  Cell out = cell;
  if (skipped) out.workpiece.skippedSections.insert(id);
  else out.workpiece.skippedSections.erase(id);
  return out;
}

}  // namespace weldcell::project
