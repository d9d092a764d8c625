// Writing a Cell as a current-version project document, paths relative to the file.
#include "common/Units.hpp"
#include "project/detail/ProjectJson.hpp"

namespace weldcell::project::detail {
namespace {

Json degrees(const Eigen::VectorXd& q) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < q.size(); ++i) a.push_back(tidy(units::radToDeg(q[i])));
  return a;
}

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json sensorToJson(const CellSensor& s) {
  Json j = Json::object();
  j["name"] = s.name;
  j["pose"] = poseToJson(s.T_world_sensor);
  const auto& k = s.intrinsics;
  j["intrinsics"] = Json{{"width", k.width}, {"height", k.height}, {"fx", k.fx},          {"fy", k.fy},
                         {"cx", k.cx},       {"cy", k.cy},         {"min_range", k.minRange}, {"max_range", k.maxRange}};
  const auto& n = s.noise;
  j["noise"] = Json{{"type", n.type == perception::NoiseModel::Type::None ? "none" : "kinect"},
                    {"sigma_a", n.sigmaA},
                    {"sigma_b", n.sigmaB},
                    {"sigma_z0", n.sigmaZ0},
                    {"flying_pixel_probability", n.flyingPixelProbability},
                    {"edge_jump", n.edgeJump}};
  mergeOverlay(j, s.extra);
  return j;
}

}  // namespace

std::string relativePathString(const std::filesystem::path& p, const std::filesystem::path& baseDir) {
  if (p.empty()) return {};
  if (p.is_relative() || baseDir.empty()) return p.generic_string();
  const std::filesystem::path rel = p.lexically_normal().lexically_relative(baseDir.lexically_normal());
  return rel.empty() ? p.generic_string() : rel.generic_string();
}

Json poseToJson(const geometry::Pose& T) {
  const Eigen::Vector3d t = T.translation();
  const Eigen::Vector3d rpy = geometry::rpyFromRotation(T.rotation());
  return Json{{"xyz", Json::array({tidy(t.x()), tidy(t.y()), tidy(t.z())})},
              {"rpy_deg", Json::array({tidy(units::radToDeg(rpy.x())), tidy(units::radToDeg(rpy.y())),
                                       tidy(units::radToDeg(rpy.z()))})}};
}

Json cellToJson(const Cell& cell, const std::filesystem::path& base) {
  Json j = Json::object();
  j["format"] = kFormatName;
  j["version"] = kCurrentVersion;
  if (!cell.name.empty()) j["name"] = cell.name;
  if (!cell.description.empty()) j["description"] = cell.description;

  Json robot = Json::object();
  robot["urdf"] = relativePathString(cell.robot.urdf, base);
  Json packages = Json::array();
  for (const auto& p : cell.robot.packagePaths) packages.push_back(relativePathString(p, base));
  robot["package_paths"] = std::move(packages);
  if (!cell.robot.baseLink.empty()) robot["base_link"] = cell.robot.baseLink;
  if (!cell.robot.tipLink.empty()) robot["tip_link"] = cell.robot.tipLink;
  robot["pose"] = poseToJson(cell.robot.T_world_base);
  if (cell.robot.pedestal) robot["pedestal"] = vec3(*cell.robot.pedestal);
  j["robot"] = std::move(robot);

  Json tool = Json::object();
  if (!cell.tool.name.empty()) tool["name"] = cell.tool.name;
  if (cell.tool.fromFile()) {
    tool["file"] = relativePathString(cell.tool.file, base);
  } else {
    if (!cell.tool.mesh.empty()) tool["mesh"] = relativePathString(cell.tool.mesh, base);
    tool["tcp"] = poseToJson(cell.tool.T_flange_tcp);
  }
  j["tool"] = std::move(tool);

  j["workbench"] = Json{{"size", vec3(cell.workbench.size)}, {"pose", poseToJson(cell.workbench.T_world_bench)}};
  j["work_frame"] = poseToJson(cell.T_world_work);

  Json wp = Json::object();
  wp["name"] = cell.workpiece.name;
  if (cell.workpiece.joint) wp["tubular_joint"] = tubularJointToJson(*cell.workpiece.joint);
  else wp["mesh"] = relativePathString(cell.workpiece.mesh, base);
  if (cell.workpiece.foundJoint && !cell.workpiece.joint) wp["found_tubes"] = foundJointToJson(*cell.workpiece.foundJoint);
  const auto& ws = cell.workpiece.sections;
  wp["weld_sections"] = Json{{"per_brace", ws.sectionsPerBrace},
                             {"standoff", ws.standoff},
                             {"work_angle_deg", tidy(units::radToDeg(ws.workAngle))},
                             {"travel_angle_deg", tidy(units::radToDeg(ws.travelAngle))}};
  wp["weld_procedure"] = weldProcedureToJson(cell.workpiece.procedure);
  if (!cell.workpiece.sectionProcedures.empty()) {
    Json overrides = Json::object();
    for (const auto& [id, procedure] : cell.workpiece.sectionProcedures)
      overrides[id] = weldProcedureOverrideToJson(procedure, cell.workpiece.procedure);
    wp["section_procedures"] = std::move(overrides);
  }
  if (!cell.workpiece.rotationCurves.empty()) {
    Json curves = Json::object();
    for (const auto& [id, curve] : cell.workpiece.rotationCurves) {
      Json points = Json::array();
      for (const auto& p : curve.points) points.push_back(Json{{"s", p.arcLength}, {"rotation_deg", tidy(units::radToDeg(p.rotation))}});
      curves[id] = std::move(points);
    }
    wp["rotation_curves"] = std::move(curves);
  }
  if (!cell.workpiece.programOrder.empty()) wp["program_order"] = cell.workpiece.programOrder;
  if (!cell.workpiece.skippedSections.empty()) wp["skipped_sections"] = cell.workpiece.skippedSections;
  wp["pose"] = poseToJson(cell.workpiece.T_world_part);
  j["workpiece"] = std::move(wp);

  Json fixtures = Json::array();
  for (const auto& f : cell.fixtures) {
    Json jf = Json::object();
    jf["name"] = f.name;
    if (f.shape == Fixture::Shape::Box) jf["box"] = vec3(f.boxSize);
    else jf["mesh"] = relativePathString(f.mesh, base);
    jf["pose"] = poseToJson(f.T_world_fixture);
    mergeOverlay(jf, f.extra);
    fixtures.push_back(std::move(jf));
  }
  j["fixtures"] = std::move(fixtures);

  Json sensors = Json::array();
  for (const auto& s : cell.sensors) sensors.push_back(sensorToJson(s));
  j["sensors"] = std::move(sensors);

  j["home_deg"] = degrees(cell.home);

  Json goals = Json::array();
  for (const auto& g : cell.goals) {
    Json jg = Json::object();
    jg["name"] = g.name;
    jg["pose"] = poseToJson(g.T_world_tcp);
    if (g.source) jg["source"] = Json{{"brace", g.source->brace}, {"section", g.source->section}};
    if (g.preferredConfiguration) jg["preferred_solution_deg"] = degrees(*g.preferredConfiguration);
    mergeOverlay(jg, g.extra);
    goals.push_back(std::move(jg));
  }
  j["goals"] = std::move(goals);

  const auto& p = cell.planner;
  j["planner"] = Json{{"planner", p.planner},
                      {"objective", p.objective},
                      {"time_limit_s", p.timeLimit},
                      {"seed", p.seed},
                      {"weight_position", p.weightPosition},
                      {"weight_orientation", p.weightOrientation},
                      {"range_rad", p.range},
                      {"collision_resolution_rad", p.collisionResolution},
                      {"simplify", p.simplify},
                      {"velocity_scale", p.velocityScale},
                      {"acceleration_scale", p.accelerationScale}};
  mergeOverlay(j, cell.extra);
  // Tubes forgotten since the load (a new mesh, a refit to come) leave no unknown members of
  // theirs behind as a `found_tubes` that would not load.
  if (!cell.workpiece.foundJoint || cell.workpiece.joint) j["workpiece"].erase("found_tubes");
  return j;
}

}  // namespace weldcell::project::detail
