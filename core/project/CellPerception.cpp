#include "project/CellPerception.hpp"

#include <Eigen/Geometry>

#include "geometry/MeshIO.hpp"
#include "perception/LiveCapture.hpp"

namespace weldcell::project {
namespace {
constexpr double kBenchPlaneMargin = 0.005;  ///< [m] the default crop's clearance over the bench top
}  // namespace

geometry::TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

Result<std::vector<perception::SceneObject>> fixedSceneObjects(const Cell& cell,
                                                               const std::vector<std::shared_ptr<const geometry::TriangleMesh>>& fixtureMeshes) {
  std::vector<perception::SceneObject> out;
  out.push_back({"workbench", boxMesh(cell.workbench.size), cell.workbench.T_world_bench});
  if (cell.robot.pedestal) out.push_back({"robot_pedestal", boxMesh(*cell.robot.pedestal), cell.robot.T_world_pedestal()});
  for (std::size_t i = 0; i < cell.fixtures.size(); ++i) {
    const Fixture& f = cell.fixtures[i];
    if (f.shape == Fixture::Shape::Box) {
      out.push_back({f.name, boxMesh(f.boxSize), f.T_world_fixture});
    } else if (i < fixtureMeshes.size() && fixtureMeshes[i]) {
      out.push_back({f.name, *fixtureMeshes[i], f.T_world_fixture});
    } else {
      auto mesh = geometry::loadMesh(f.mesh);
      if (!mesh) return mesh.error().withContext(cell.sourcePath.string() + ": fixture '" + f.name + "'");
      out.push_back({f.name, std::move(*mesh), f.T_world_fixture});
    }
  }
  return out;
}

geometry::Pose offsetPartPose(const geometry::Pose& T_world_part, const Eigen::Vector3d& offset, double yaw) {
  geometry::Pose T = T_world_part;
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T_world_part.linear();
  T.translation() += offset;
  return T;
}

perception::CropBox defaultCropBox(const Cell& cell, const geometry::TriangleMesh& workpiece, double margin) {
  perception::CropBox crop;
  crop.T_world_work = cell.T_world_work;
  const geometry::Pose T_work_part = cell.T_world_work.inverse() * cell.workpiece.T_world_part;
  Eigen::AlignedBox3d box;
  for (const auto& v : workpiece.vertices) box.extend(T_work_part * v);
  const Eigen::Vector3d topWorld = cell.workbench.T_world_top().translation();
  const double benchTop = (cell.T_world_work.inverse() * topWorld).z();
  box.min() -= Eigen::Vector3d::Constant(margin);
  box.max() += Eigen::Vector3d::Constant(margin);
  box.min().z() = benchTop + kBenchPlaneMargin;
  crop.box = box;
  return crop;
}

Result<std::vector<perception::PointCloud>> captureCell(const CellModel& model, const CellCaptureOptions& options,
                                                        const Progress& progress) {
  const std::string name = model.cell.sourcePath.empty() ? std::string("cell") : model.cell.sourcePath.string();
  if (model.cell.sensors.empty()) return Error::invalid(name + ": the cell has no sensor");
  if (model.workpiece.empty()) return Error::invalid(name + ": workpiece '" + model.cell.workpiece.name + "' has no faces");
  auto objects = fixedSceneObjects(model.cell, model.fixtureMeshes);
  if (!objects) return objects.error();
  objects->push_back({model.cell.workpiece.name, model.workpiece, options.T_world_part_real});
  progress.report(0.0, "building the sensors' scene");
  auto sensor = perception::VirtualSensor::create(*objects);
  if (!sensor) return sensor.error().withContext(name);
  std::vector<perception::PointCloud> clouds;
  const std::size_t n = model.cell.sensors.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (progress.cancelled()) return Error::cancelled();
    perception::SensorSpec spec = model.cell.sensors[i];
    progress.report(static_cast<double>(i) / static_cast<double>(n), "capturing " + spec.name);
    if (!options.noise) spec.noise.type = perception::NoiseModel::Type::None;
    auto cloud = sensor->capture(spec, options.seed + i);
    if (cloud.empty()) return Error::failed(name + ": sensor '" + spec.name + "' sees nothing (check its pose and range)");
    clouds.push_back(std::move(cloud));
  }
  progress.report(1.0, "captured");
  return clouds;
}

Result<std::vector<perception::PointCloud>> captureCellLive(const CellModel& model, const Progress& progress) {
  const std::string name = model.cell.sourcePath.empty() ? std::string("cell") : model.cell.sourcePath.string();
  std::vector<perception::PointCloud> clouds;
  const std::size_t n = model.cell.sensors.size();
  if (n == 0) return Error::invalid(name + ": the cell has no sensor");
  for (std::size_t i = 0; i < n; ++i) {
    if (progress.cancelled()) return Error::cancelled();
    const perception::SensorSpec& spec = model.cell.sensors[i];
    progress.report(static_cast<double>(i) / static_cast<double>(n), "grabbing " + spec.name);
    perception::LiveCaptureOptions o;
    o.deviceUri = "#" + std::to_string(i + 1);
    auto cloud = perception::captureLive(spec, o);
    if (!cloud) return cloud.error();
    clouds.push_back(std::move(*cloud));
  }
  progress.report(1.0, "captured");
  return clouds;
}

perception::Plane workbenchTopPlane(const Cell& cell) {
  const geometry::Pose T = cell.workbench.T_world_top();
  perception::Plane plane;
  plane.normal = T.linear().col(2).normalized();
  if (plane.normal.z() < 0.0) plane.normal = -plane.normal;
  plane.offset = plane.normal.dot(T.translation());
  return plane;
}

perception::SupportPlaneSettings benchSupportPlane(const Cell& cell) {
  perception::SupportPlaneSettings s;
  s.known = workbenchTopPlane(cell);
  // The bench top is exact: its margin is the default crop's clearance (a 10-mm margin moved
  // near-basin cases of the demo-cell sweep: the K joint found turned round at 600 mm up, seed
  // 99, and 22 mm / 2.5 deg off at -200 mm in x).
  s.margin = kBenchPlaneMargin;
  return s;
}

perception::RegistrationSettings cellRegistrationSettings(const CellModel& model, double margin) {
  perception::RegistrationSettings s;
  s.supportPlane = benchSupportPlane(model.cell);
  s.uprightRotation = model.cell.workpiece.T_world_part.linear();
  s.maxTilt = kCellMaxTilt;  // the part rests as the virtual one does
  s.maxVerdictTilt = perception::kRestingVerdictTilt;  // on its bench: found within a few degrees of upright
  s.crop = defaultCropBox(model.cell, model.workpiece, margin);
  return s;
}

}  // namespace weldcell::project
