// weldcell-cli info: what a cell holds — robot and joints, tool, workpiece, fixtures, sensors, goals.
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Command.hpp"
#include "common/DataPaths.hpp"
#include "common/Units.hpp"
#include "geometry/Pose.hpp"
#include "project/CellModel.hpp"

namespace weldcell::cli {
namespace info_command {  // file-local (named: the CLI is a unity build)

using nlohmann::ordered_json;

/// A length [m] in millimetres, 4 significant digits (50.8).
std::string mmText(double m) {
  std::ostringstream s;
  s << std::setprecision(4) << units::mToMm(m);
  return s.str();
}

ordered_json poseJson(const geometry::Pose& T) {
  const Eigen::Vector3d t = T.translation();
  const Eigen::Vector3d rpy = (geometry::rpyFromRotation(T.rotation()) * units::radToDeg(1.0)).array() + 0.0;  // no -0.0
  return {{"xyz", {t.x(), t.y(), t.z()}}, {"rpy_deg", {rpy.x(), rpy.y(), rpy.z()}}};
}

std::string poseText(const geometry::Pose& T) {
  const Eigen::Vector3d t = T.translation();
  const Eigen::Vector3d rpy = (geometry::rpyFromRotation(T.rotation()) * units::radToDeg(1.0)).array() + 0.0;  // no -0.0
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "xyz [" << t.x() << ", " << t.y() << ", " << t.z() << "] m, "
    << std::setprecision(1) << "rpy [" << rpy.x() << ", " << rpy.y() << ", " << rpy.z() << "] deg";
  return s.str();
}

std::string jointTypeName(kinematics::Joint::Type t) {
  switch (t) {
    case kinematics::Joint::Type::Revolute: return "revolute";
    case kinematics::Joint::Type::Continuous: return "continuous";
    case kinematics::Joint::Type::Prismatic: return "prismatic";
    case kinematics::Joint::Type::Fixed: return "fixed";
  }
  return "?";
}

ordered_json infoJson(const project::CellModel& m) {
  const auto& c = m.cell;
  ordered_json j;
  j["project"] = c.sourcePath.string();
  j["name"] = c.name;
  ordered_json joints = ordered_json::array();
  for (int i = 0; i < m.robot.dof(); ++i) {
    const auto& joint = m.robot.joints[static_cast<std::size_t>(m.robot.activeJoints[static_cast<std::size_t>(i)])];
    const bool angular = joint.type != kinematics::Joint::Type::Prismatic;
    const double k = angular ? units::radToDeg(1.0) : 1.0;
    joints.push_back({{"name", joint.name},
                      {"type", jointTypeName(joint.type)},
                      {angular ? "lower_deg" : "lower_m", joint.limits.lower * k},
                      {angular ? "upper_deg" : "upper_m", joint.limits.upper * k},
                      {angular ? "velocity_deg_s" : "velocity_m_s", joint.limits.velocity * k}});
  }
  j["robot"] = {{"name", m.robot.name},
                {"urdf", c.robot.urdf.string()},
                {"base", m.robot.links.front().name},
                {"tip", m.robot.links[static_cast<std::size_t>(m.robot.tipLink)].name},
                {"opw", m.robot.opw.has_value()},
                {"pose", poseJson(c.robot.T_world_base)},
                {"joints", joints}};
  j["tool"] = {{"name", m.tool.name}, {"file", c.tool.file.string()}, {"tcp", poseJson(m.tool.T_flange_tcp)}};
  j["workbench"] = {{"size", {c.workbench.size.x(), c.workbench.size.y(), c.workbench.size.z()}},
                    {"pose", poseJson(c.workbench.T_world_bench)}};
  j["work_frame"] = poseJson(c.T_world_work);
  ordered_json wp = {{"name", c.workpiece.name}};
  if (c.workpiece.joint) {
    const auto& p = *c.workpiece.joint;
    ordered_json braces = ordered_json::array();
    for (const auto& b : p.braces)
      braces.push_back({{"outer_diameter", b.outerDiameter}, {"angle_deg", units::radToDeg(b.angle)}, {"length", b.length}});
    wp["tubular_joint"] = {{"type", std::string(geometry::toString(p.type))},
                           {"chord_outer_diameter", p.chordOuterDiameter},
                           {"chord_length", p.chordLength},
                           {"braces", braces}};
    wp["weld_sections"] = m.sections.size();
  } else {
    wp["mesh"] = c.workpiece.mesh.string();
    if (const auto& f = c.workpiece.foundJoint) {
      ordered_json braces = ordered_json::array();
      auto section = [](const geometry::FoundTube& t) {
        ordered_json tube = {{"section", std::string(geometry::toString(t.section))}, {"radius", t.radius}};
        if (t.rectangular()) {
          tube["width"] = 2.0 * t.halfWidth;
          tube["height"] = 2.0 * t.halfHeight;
        }
        return tube;
      };
      for (const auto& b : f->braces) {
        auto brace = section(b);
        brace["residual"] = b.residual;
        braces.push_back(std::move(brace));
      }
      wp["found_tubes"] = {{"source", std::string(geometry::toString(f->source))},
                           {"chord_radius", f->chord.radius},
                           {"chord", section(f->chord)},
                           {"braces", braces}};
      wp["weld_sections"] = m.sections.size();
    }
  }
  wp["triangles"] = m.workpiece.triangleCount();
  wp["pose"] = poseJson(c.workpiece.T_world_part);
  j["workpiece"] = wp;
  ordered_json fixtures = ordered_json::array();
  for (const auto& f : c.fixtures) {
    ordered_json jf = {{"name", f.name}};
    if (f.shape == project::Fixture::Shape::Box) jf["box"] = {f.boxSize.x(), f.boxSize.y(), f.boxSize.z()};
    else jf["mesh"] = f.mesh.string();
    jf["pose"] = poseJson(f.T_world_fixture);
    fixtures.push_back(jf);
  }
  j["fixtures"] = fixtures;
  ordered_json sensors = ordered_json::array();
  for (const auto& s : c.sensors)
    sensors.push_back({{"name", s.name},
                       {"pose", poseJson(s.T_world_sensor)},
                       {"width", s.intrinsics.width},
                       {"height", s.intrinsics.height},
                       {"fx", s.intrinsics.fx},
                       {"fy", s.intrinsics.fy},
                       {"noise", s.noise.type == perception::NoiseModel::Type::Kinect ? "kinect" : "none"}});
  j["sensors"] = sensors;
  ordered_json home = ordered_json::array();
  for (Eigen::Index i = 0; i < m.home.size(); ++i) home.push_back(units::radToDeg(m.home[i]));
  j["home_deg"] = home;
  ordered_json goals = ordered_json::array();
  for (const auto& g : c.goals) {
    ordered_json jg = {{"name", g.name}, {"pose", poseJson(g.T_world_tcp)}};
    if (g.source) jg["source"] = {{"brace", g.source->brace}, {"section", g.source->section}};
    goals.push_back(jg);
  }
  j["goals"] = goals;
  j["planner"] = {{"planner", c.planner.planner}, {"objective", c.planner.objective},
                  {"time_limit_s", c.planner.timeLimit}, {"seed", c.planner.seed}};
  return j;
}

void printText(std::ostream& out, const project::CellModel& m) {
  const auto& c = m.cell;
  out << std::fixed;
  out << "Cell: " << (c.name.empty() ? "(unnamed)" : c.name) << "  [" << c.sourcePath.string() << "]\n";
  out << "Robot: " << m.robot.name << " (" << m.robot.dof() << " joints" << (m.robot.opw ? ", OPW analytic IK" : "")
      << ")\n  urdf " << c.robot.urdf.string() << "\n  base " << poseText(c.robot.T_world_base) << '\n';
  for (int i = 0; i < m.robot.dof(); ++i) {
    const auto& joint = m.robot.joints[static_cast<std::size_t>(m.robot.activeJoints[static_cast<std::size_t>(i)])];
    const bool angular = joint.type != kinematics::Joint::Type::Prismatic;
    const double k = angular ? units::radToDeg(1.0) : 1.0;
    out << "  " << std::left << std::setw(10) << joint.name << std::right << std::setprecision(1) << " ["
        << std::setw(7) << joint.limits.lower * k << ", " << std::setw(7) << joint.limits.upper * k << "] "
        << (angular ? "deg" : "m") << ", " << joint.limits.velocity * k << (angular ? " deg/s" : " m/s") << '\n';
  }
  out << "Tool: " << (m.tool.name.empty() ? "(unnamed)" : m.tool.name) << ", TCP " << poseText(m.tool.T_flange_tcp) << '\n';
  out << std::setprecision(3) << "Workbench: " << c.workbench.size.x() << " x " << c.workbench.size.y() << " x "
      << c.workbench.size.z() << " m at " << poseText(c.workbench.T_world_bench) << '\n';
  out << "Workpiece: " << c.workpiece.name << ", ";
  if (c.workpiece.joint) {
    const auto& p = *c.workpiece.joint;
    out << geometry::toString(p.type) << " joint, chord " << p.chordOuterDiameter << " m x " << p.chordLength << " m";
    for (const auto& b : p.braces)
      out << std::setprecision(3) << ", brace " << b.outerDiameter << " m at " << std::setprecision(1) << units::radToDeg(b.angle) << " deg";
    out << ", " << m.sections.size() << " weld sections";
  } else {
    out << "mesh " << c.workpiece.mesh.string();
    if (const auto& f = c.workpiece.foundJoint) {
      out << std::setprecision(4) << ", found tubes: chord ";
      if (f->chord.rectangular())
        out << "rectangular " << mmText(2.0 * f->chord.halfWidth) << " x " << mmText(2.0 * f->chord.halfHeight) << " mm";
      else
        out << "radius " << f->chord.radius << " m";
      out << ", " << f->braces.size() << " brace(s), " << m.sections.size() << " weld sections";
    }
  }
  out << ", " << m.workpiece.triangleCount() << " triangles\n  at " << poseText(c.workpiece.T_world_part) << '\n';
  out << "Fixtures (" << c.fixtures.size() << "):\n";
  for (const auto& f : c.fixtures) {
    out << "  " << f.name << ": ";
    if (f.shape == project::Fixture::Shape::Box)
      out << std::setprecision(3) << "box " << f.boxSize.x() << " x " << f.boxSize.y() << " x " << f.boxSize.z() << " m";
    else out << "mesh " << f.mesh.string();
    out << " at " << poseText(f.T_world_fixture) << '\n';
  }
  out << "Sensors (" << c.sensors.size() << "):\n";
  for (const auto& s : c.sensors)
    out << "  " << s.name << ": " << s.intrinsics.width << "x" << s.intrinsics.height << std::setprecision(1) << ", fx "
        << s.intrinsics.fx << ", noise " << (s.noise.type == perception::NoiseModel::Type::Kinect ? "kinect" : "none")
        << ", at " << poseText(s.T_world_sensor) << '\n';
  out << "Home:" << std::setprecision(1);
  for (Eigen::Index i = 0; i < m.home.size(); ++i) out << ' ' << units::radToDeg(m.home[i]);
  out << " deg\nGoals (" << c.goals.size() << "):\n";
  for (const auto& g : c.goals) {
    out << "  " << g.name << ": " << poseText(g.T_world_tcp);
    if (g.source) out << " (brace " << g.source->brace << ", section " << g.source->section << ")";
    out << '\n';
  }
  out << "Planner: " << c.planner.planner << ", " << c.planner.objective << ", " << std::setprecision(1)
      << c.planner.timeLimit << " s, seed " << c.planner.seed << '\n';
}

struct Options {
  std::string project;  ///< empty: the bundled demo cell in the data folder (common/DataPaths)
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  std::filesystem::path file = o.project;
  if (file.empty()) {
    auto demo = demoProjectFile();
    if (!demo) return ctx.fail(demo.error().withContext("info"));
    file = *demo;
  }
  auto model = project::loadCellModel(file);
  if (!model) return ctx.fail(model.error());
  if (o.json) ctx.out << infoJson(*model).dump(2) << '\n';
  else printText(ctx.out, *model);
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "The project file (.wcell; default: the bundled TKY demo cell)");
  sub.add_flag("--json", opt->json, "Print JSON (lengths in metres, angles in degrees)");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"info", "Show a cell: robot and joint limits, tool, workpiece, fixtures, sensors, goals", setup}};

}  // namespace info_command
}  // namespace weldcell::cli
