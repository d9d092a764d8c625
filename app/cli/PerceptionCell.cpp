#include "PerceptionCell.hpp"

#include <algorithm>
#include <cmath>

#include "CliOptions.hpp"
#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/TubularJoint.hpp"
#include "perception/CloudIO.hpp"
#include "project/CellPerception.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::cli {
namespace perception_cell {  // file-local (named: the CLI is a unity build)

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace perception_cell

Result<PerceptionCell> loadPerceptionCell(const std::filesystem::path& path) {
  auto cell = project::loadProject(path);
  if (!cell) return cell.error();
  PerceptionCell pc;
  pc.cell = std::move(*cell);
  const auto& wp = pc.cell.workpiece;
  if (wp.joint) {
    auto mesh = geometry::makeTubularJointMesh(*wp.joint);
    if (!mesh) return mesh.error().withContext(path.string() + ": workpiece '" + wp.name + "'");
    pc.workpiece = std::move(*mesh);
  } else {
    if (wp.mesh.empty()) return Error::invalid(path.string() + ": workpiece '" + wp.name + "' has neither a mesh nor joint parameters");
    auto mesh = geometry::loadMesh(wp.mesh);
    if (!mesh) return mesh.error();
    pc.workpiece = std::move(*mesh);
  }
  if (pc.workpiece.empty()) return Error::invalid(path.string() + ": workpiece '" + wp.name + "': the mesh has no faces");
  auto fixed = project::fixedSceneObjects(pc.cell);
  if (!fixed) return fixed.error();
  pc.fixed = std::move(*fixed);
  for (const auto& s : pc.cell.sensors) pc.sensors.push_back(static_cast<const perception::SensorSpec&>(s));
  if (pc.sensors.empty()) return Error::invalid(path.string() + ": the cell has no sensor");
  return pc;
}

perception::CropBox defaultCrop(const PerceptionCell& pc, double margin) {
  return project::defaultCropBox(pc.cell, pc.workpiece, margin);
}

Result<perception::PointCloud> loadModel(const std::filesystem::path& path, const perception::ModelCloudSettings& s) {
  const std::string ext = perception_cell::lower(path.extension().string());
  if (ext == ".pcd") return perception::loadCloud(path, "model");
  if (ext == ".ply") {
    auto mesh = geometry::loadMesh(path);
    if (!mesh || mesh->empty()) return perception::loadCloud(path, "model");  // a PLY without faces
    return perception::makeModelCloud(*mesh, s);
  }
  auto mesh = geometry::loadMesh(path);
  if (!mesh) return mesh.error();
  auto cloud = perception::makeModelCloud(*mesh, s);
  if (!cloud) return cloud.error().withContext(path.string());
  return cloud;
}

Result<Eigen::AlignedBox3d> parseCrop(const std::string& text) {
  auto v = parseNumberList(text, "--crop", 6);
  if (!v) return v.error();
  const auto& a = *v;
  if (a[0] >= a[1] || a[2] >= a[3] || a[4] >= a[5])
    return Error::invalid("--crop: expected xmin,xmax,ymin,ymax,zmin,zmax with each min < max, got '" + text + "'");
  return Eigen::AlignedBox3d(Eigen::Vector3d(a[0], a[2], a[4]), Eigen::Vector3d(a[1], a[3], a[5]));
}

Result<geometry::Pose> parsePose6(const std::string& text, const std::string& flag) {
  auto v = parseNumberList(text, flag, 6);
  if (!v) return v.error();
  const auto& a = *v;
  return geometry::poseFromXyzRpy({a[0], a[1], a[2]}, {units::degToRad(a[3]), units::degToRad(a[4]), units::degToRad(a[5])});
}

Result<std::optional<perception::DonSettings>> parseDon(const std::string& text) {
  if (text == "off" || text == "none") return std::optional<perception::DonSettings>{};
  auto v = parseNumberList(text, "--don", 3);
  if (!v) return v.error();
  perception::DonSettings d;
  d.r1 = (*v)[0];
  d.r2 = (*v)[1];
  d.threshold = (*v)[2];
  if (!(d.r1 > 0) || !(d.r2 > d.r1) || d.threshold < 0 || d.threshold > 1)
    return Error::invalid("--don: expected r1,r2,threshold with 0 < r1 < r2 [m] and threshold in [0, 1], got '" + text + "'");
  return std::optional<perception::DonSettings>{d};
}

Result<perception::RegistrationMethod> parseRegistrationMethod(const std::string& text, const std::string& flag) {
  auto method = perception::registrationMethodFromString(text);
  if (!method) return Error::invalid(flag + ": '" + text + "' is not icp, icp-plane or global-icp");
  return *method;
}

nlohmann::json poseJson(const geometry::Pose& T) {
  const auto m = geometry::toRowMajor(T);
  const Eigen::Vector3d rpy = geometry::rpyFromRotation(T.linear()) * units::radToDeg(1.0);
  return {{"matrix", std::vector<double>(m.begin(), m.end())},
          {"translation", {T.translation().x(), T.translation().y(), T.translation().z()}},
          {"rpy_deg", {rpy.x(), rpy.y(), rpy.z()}}};
}

}  // namespace weldcell::cli
