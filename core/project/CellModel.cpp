#include "project/CellModel.hpp"

#include <algorithm>
#include <cmath>

#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "kinematics/UrdfLoader.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::project {
namespace {

std::string cellName(const Cell& cell) { return cell.sourcePath.empty() ? std::string("cell") : cell.sourcePath.string(); }

Result<kinematics::Tool> makeTool(const Cell& cell, bool loadMeshes) {
  if (cell.tool.fromFile()) {
    auto tool = kinematics::loadTool(cell.tool.file, loadMeshes);
    if (!tool) return tool.error();
    if (!cell.tool.name.empty()) tool->name = cell.tool.name;
    return tool;
  }
  kinematics::Tool tool;
  tool.name = cell.tool.name;
  tool.T_flange_tcp = cell.tool.T_flange_tcp;
  if (!cell.tool.mesh.empty()) {
    kinematics::Shape shape;
    shape.type = kinematics::Shape::Type::Mesh;
    shape.meshPath = cell.tool.mesh;
    if (loadMeshes) {
      auto mesh = geometry::loadMesh(cell.tool.mesh);
      if (!mesh) return mesh.error();
      shape.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(*mesh));
    }
    tool.visuals.push_back(shape);
    tool.collisions.push_back(shape);
  }
  return tool;
}

Status checkConfigurations(CellModel& m) {
  const std::string name = cellName(m.cell);
  const int dof = m.robot.dof();
  const auto mismatch = [&](const std::string& field, Eigen::Index n) {
    return Error::invalid(name + ": " + field + ": " + std::to_string(n) + " values, but robot '" + m.robot.name +
                          "' has " + std::to_string(dof) + " joints");
  };
  if (m.cell.home.size() == 0) {
    m.home = kinematics::JointVector::Zero(dof);
  } else {
    if (m.cell.home.size() != dof) return mismatch("home_deg", m.cell.home.size());
    m.home = m.cell.home;
  }
  if (!m.robot.withinLimits(m.home, 1e-6)) {
    for (int i = 0; i < dof; ++i) {
      const auto& l = m.robot.limits(i);
      if (m.home[i] < l.lower - 1e-6 || m.home[i] > l.upper + 1e-6)
        return Error::invalid(name + ": home_deg[" + std::to_string(i) + "]: " + std::to_string(units::radToDeg(m.home[i])) +
                              " deg is outside the limits of joint '" + m.robot.activeJointNames()[static_cast<std::size_t>(i)] +
                              "' [" + std::to_string(units::radToDeg(l.lower)) + ", " + std::to_string(units::radToDeg(l.upper)) + "]");
    }
  }
  for (std::size_t g = 0; g < m.cell.goals.size(); ++g) {
    const Goal& goal = m.cell.goals[g];
    const std::string field = "goals[" + std::to_string(g) + "]";
    if (goal.preferredConfiguration && goal.preferredConfiguration->size() != dof)
      return mismatch(field + ".preferred_solution_deg", goal.preferredConfiguration->size());
    if (goal.source && m.cell.workpiece.hasSeams()) {
      bool found = false;
      for (const auto& s : m.sections) found = found || s.brace == goal.source->brace;
      const int perBrace = m.cell.workpiece.sections.sectionsPerBrace;
      if (!found || goal.source->section >= perBrace)
        return Error::invalid(name + ": " + field + ".source: the workpiece has no section " +
                              std::to_string(goal.source->section) + " on brace " + std::to_string(goal.source->brace));
    }
  }
  return Status::success();
}

bool sameBrace(const geometry::BraceParameters& a, const geometry::BraceParameters& b) {
  return a.outerDiameter == b.outerDiameter && a.wallThickness == b.wallThickness && a.length == b.length &&
         a.angle == b.angle && a.position == b.position && a.lean == b.lean;
}

bool sameJoint(const geometry::TubularJointParameters& a, const geometry::TubularJointParameters& b) {
  return a.type == b.type && a.chordOuterDiameter == b.chordOuterDiameter && a.chordWallThickness == b.chordWallThickness &&
         a.chordLength == b.chordLength && a.gap == b.gap &&
         std::equal(a.braces.begin(), a.braces.end(), b.braces.begin(), b.braces.end(), sameBrace);
}

bool sameSections(const geometry::WeldSectionSettings& a, const geometry::WeldSectionSettings& b) {
  return a.sectionsPerBrace == b.sectionsPerBrace && a.standoff == b.standoff && a.workAngle == b.workAngle &&
         a.travelAngle == b.travelAngle;
}

}  // namespace

geometry::Pose CellModel::tcpInWorld(const kinematics::JointVector& q) const {
  return cell.robot.T_world_base * kinematics::forwardKinematics(robot, q) * tool.T_flange_tcp;
}

geometry::Pose CellModel::tcpInBase(const geometry::Pose& T_world_tcp) const {
  return cell.robot.T_world_base.inverse() * T_world_tcp;
}

namespace {

/// The cell's robot from its URDF; errors name the cell's robot.urdf field.
Result<kinematics::RobotModel> loadCellRobot(const Cell& cell, bool loadMeshes, const std::string& name) {
  kinematics::UrdfLoadOptions urdf;
  urdf.packagePaths = cell.robot.packagePaths;
  urdf.baseLink = cell.robot.baseLink;
  urdf.tipLink = cell.robot.tipLink;
  urdf.loadMeshes = loadMeshes;
  auto robot = kinematics::loadUrdf(cell.robot.urdf, urdf);
  if (!robot) return robot.error().withContext(name + ": robot.urdf");
  return robot;
}

}  // namespace

Result<CellModel> loadCellModel(const Cell& cell, const CellModelOptions& options, const Progress& progress) {
  CellModel m;
  m.cell = cell;
  const std::string name = cellName(cell);

  progress.report(0.0, "loading the robot");
  auto robot = loadCellRobot(cell, options.loadMeshes, name);
  if (!robot) return robot.error();
  m.robot = std::move(*robot);
  if (progress.cancelled()) return Error::cancelled();

  progress.report(0.3, "loading the tool");
  auto tool = makeTool(cell, options.loadMeshes);
  if (!tool) return tool.error().withContext(name + (cell.tool.fromFile() ? ": tool.file" : ": tool.mesh"));
  m.tool = std::move(*tool);
  if (progress.cancelled()) return Error::cancelled();

  progress.report(0.5, "making the workpiece");
  if (cell.workpiece.joint) {
    auto mesh = geometry::makeTubularJointMesh(*cell.workpiece.joint, options.tessellation);
    if (!mesh) return mesh.error().withContext(name + ": workpiece.tubular_joint");
    m.workpiece = std::move(*mesh);
    auto sections = geometry::makeWeldSections(*cell.workpiece.joint, cell.workpiece.sections);
    if (!sections) return sections.error().withContext(name + ": workpiece.weld_sections");
    m.sections = std::move(*sections);
  } else {
    auto mesh = geometry::loadMesh(cell.workpiece.mesh);
    if (!mesh) return mesh.error().withContext(name + ": workpiece.mesh");
    m.workpiece = std::move(*mesh);
    if (cell.workpiece.foundJoint) {
      auto sections = workpieceSections(cell.workpiece);
      if (!sections) return sections.error().withContext(name + ": workpiece.found_tubes");
      m.sections = std::move(*sections);
    }
  }
  if (progress.cancelled()) return Error::cancelled();

  progress.report(0.8, "loading the fixtures");
  for (std::size_t i = 0; i < cell.fixtures.size(); ++i) {
    const Fixture& f = cell.fixtures[i];
    if (f.shape == Fixture::Shape::Box || !options.loadMeshes) {
      m.fixtureMeshes.push_back(nullptr);
      continue;
    }
    auto mesh = geometry::loadMesh(f.mesh);
    if (!mesh) return mesh.error().withContext(name + ": fixtures[" + std::to_string(i) + "].mesh ('" + f.name + "')");
    m.fixtureMeshes.push_back(std::make_shared<const geometry::TriangleMesh>(std::move(*mesh)));
  }

  const Status checked = checkConfigurations(m);
  if (!checked) return checked.error();
  progress.report(1.0, "cell loaded");
  return m;
}

Result<CellModel> rebuildCellModel(const CellModel& previous, const Cell& cell, const CellModelOptions& options) {
  const Cell& old = previous.cell;
  CellModel m;
  m.cell = cell;
  const std::string name = cellName(cell);

  const bool sameRobot = old.robot.urdf == cell.robot.urdf && old.robot.packagePaths == cell.robot.packagePaths &&
                         old.robot.baseLink == cell.robot.baseLink && old.robot.tipLink == cell.robot.tipLink;
  if (sameRobot) {
    m.robot = previous.robot;
  } else {
    auto robot = loadCellRobot(cell, options.loadMeshes, name);
    if (!robot) return robot.error();
    m.robot = std::move(*robot);
  }

  if (old.tool.file == cell.tool.file && old.tool.mesh == cell.tool.mesh) {
    m.tool = previous.tool;
    if (!cell.tool.fromFile()) m.tool.T_flange_tcp = cell.tool.T_flange_tcp;
    if (!cell.tool.name.empty() || !cell.tool.fromFile()) m.tool.name = cell.tool.name;
  } else {
    auto tool = makeTool(cell, options.loadMeshes);
    if (!tool) return tool.error().withContext(name + (cell.tool.fromFile() ? ": tool.file" : ": tool.mesh"));
    m.tool = std::move(*tool);
  }

  const Workpiece& w = cell.workpiece;
  if (w.joint) {
    if (old.workpiece.joint && sameJoint(*old.workpiece.joint, *w.joint)) {
      m.workpiece = previous.workpiece;
    } else {
      auto mesh = geometry::makeTubularJointMesh(*w.joint, options.tessellation);
      if (!mesh) return mesh.error().withContext(name + ": workpiece.tubular_joint");
      m.workpiece = std::move(*mesh);
    }
    if (old.workpiece.joint && sameJoint(*old.workpiece.joint, *w.joint) && sameSections(old.workpiece.sections, w.sections)) {
      m.sections = previous.sections;
    } else {
      auto sections = geometry::makeWeldSections(*w.joint, w.sections);
      if (!sections) return sections.error().withContext(name + ": workpiece.weld_sections");
      m.sections = std::move(*sections);
    }
  } else {
    if (!old.workpiece.joint && old.workpiece.mesh == w.mesh) {
      m.workpiece = previous.workpiece;
    } else {
      auto mesh = geometry::loadMesh(w.mesh);
      if (!mesh) return mesh.error().withContext(name + ": workpiece.mesh");
      m.workpiece = std::move(*mesh);
    }
    if (w.foundJoint) {
      auto sections = workpieceSections(w);
      if (!sections) return sections.error().withContext(name + ": workpiece.found_tubes");
      m.sections = std::move(*sections);
    }
  }

  for (std::size_t i = 0; i < cell.fixtures.size(); ++i) {
    const Fixture& f = cell.fixtures[i];
    if (f.shape == Fixture::Shape::Box || !options.loadMeshes) {
      m.fixtureMeshes.push_back(nullptr);
      continue;
    }
    std::shared_ptr<const geometry::TriangleMesh> reused;
    bool found = false;  // the same file before: reuse it as it was (null when its mesh was not loaded)
    for (std::size_t j = 0; j < old.fixtures.size() && j < previous.fixtureMeshes.size() && !found; ++j) {
      if (old.fixtures[j].shape != Fixture::Shape::Mesh || old.fixtures[j].mesh != f.mesh) continue;
      reused = previous.fixtureMeshes[j];
      found = true;
    }
    if (!found) {
      auto mesh = geometry::loadMesh(f.mesh);
      if (!mesh) return mesh.error().withContext(name + ": fixtures[" + std::to_string(i) + "].mesh ('" + f.name + "')");
      reused = std::make_shared<const geometry::TriangleMesh>(std::move(*mesh));
    }
    m.fixtureMeshes.push_back(std::move(reused));
  }

  const Status checked = checkConfigurations(m);
  if (!checked) return checked.error();
  return m;
}

Result<CellModel> loadCellModel(const std::filesystem::path& projectFile, const CellModelOptions& options,
                                const Progress& progress) {
  auto cell = loadProject(projectFile);
  if (!cell) return cell.error();
  return loadCellModel(*cell, options, progress);
}

}  // namespace weldcell::project
