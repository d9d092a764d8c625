#include "perception/ModelCloud.hpp"

#include <cmath>
#include <string>

#include "common/Units.hpp"
#include "perception/Preprocess.hpp"
#include "perception/VirtualSensor.hpp"

namespace weldcell::perception {

std::vector<Eigen::Vector3d> truncatedIcosahedronVertices() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  // Even permutations of (0, ±1, ±3φ), (±1, ±(2+φ), ±2φ), (±φ, ±2, ±(2φ+1)).
  const Eigen::Vector3d bases[3] = {{0.0, 1.0, 3.0 * phi}, {1.0, 2.0 + phi, 2.0 * phi}, {phi, 2.0, 2.0 * phi + 1.0}};
  std::vector<Eigen::Vector3d> out;
  for (const auto& b : bases) {
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2)
        for (int sz = -1; sz <= 1; sz += 2) {
          if ((b.x() == 0.0 && sx < 0) || (b.y() == 0.0 && sy < 0) || (b.z() == 0.0 && sz < 0)) continue;
          const Eigen::Vector3d s(sx * b.x(), sy * b.y(), sz * b.z());
          for (int k = 0; k < 3; ++k) {  // cyclic (even) permutations
            const Eigen::Vector3d p(s[k], s[(k + 1) % 3], s[(k + 2) % 3]);
            out.push_back(p.normalized());
          }
        }
  }
  return out;
}

std::vector<Eigen::Vector3d> viewDirections(int count) {
  if (count == 60) return truncatedIcosahedronVertices();
  std::vector<Eigen::Vector3d> out;
  const double golden = units::kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double a = golden * i;
    out.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return out;
}

Result<PointCloud> makeModelCloud(const geometry::TriangleMesh& mesh, const ModelCloudSettings& s,
                                  const Progress& progress) {
  if (mesh.empty()) return Error::invalid("model cloud: the mesh has no faces");
  if (s.views < 1 || s.views > 1000) return Error::invalid("model cloud: views must be in 1..1000, got " + std::to_string(s.views));
  if (s.imageWidth < 8 || s.imageHeight < 8 || !(s.fovDeg > 1.0 && s.fovDeg < 170.0) || !(s.distanceFactor > 1.0) ||
      !(s.voxel >= 0.0))
    return Error::invalid("model cloud: image size, field of view, distance factor or voxel out of range");
  auto sensorOr = VirtualSensor::create({SceneObject{"model", mesh, geometry::Pose::Identity()}});
  if (!sensorOr) return sensorOr.error();
  const auto box = mesh.bounds();
  const Eigen::Vector3d center = box.center();
  const double radius = std::max(1e-6, 0.5 * box.diagonal().norm());
  const double distance = s.distanceFactor * radius;
  const double f = 0.5 * s.imageWidth / std::tan(units::degToRad(0.5 * s.fovDeg));

  SensorSpec cam;
  cam.intrinsics.width = s.imageWidth;
  cam.intrinsics.height = s.imageHeight;
  cam.intrinsics.fx = cam.intrinsics.fy = f;
  cam.intrinsics.cx = 0.5 * s.imageWidth;
  cam.intrinsics.cy = 0.5 * s.imageHeight;
  cam.intrinsics.minRange = std::max(1e-4, distance - 1.01 * radius);
  cam.intrinsics.maxRange = distance + 1.01 * radius;
  cam.noise.type = NoiseModel::Type::None;

  PointCloud merged;
  merged.frame = "model";
  const auto dirs = viewDirections(s.views);
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    if (progress.cancelled()) return Error::cancelled("model cloud: cancelled by the user");
    progress.report(static_cast<double>(k) / static_cast<double>(dirs.size()),
                    "ray-casting view " + std::to_string(k + 1) + "/" + std::to_string(dirs.size()));
    cam.name = "view" + std::to_string(k);
    cam.T_world_sensor = lookAt(center + distance * dirs[k], center, Eigen::Vector3d::UnitZ());
    PointCloud view = VirtualSensor::toCloud(sensorOr->renderDepth(cam), cam, true);
    merged.append(view);
  }
  merged.frame = "model";
  merged.sourceWidth = merged.sourceHeight = 0;
  if (merged.empty()) return Error::failed("model cloud: no view saw the mesh (degenerate mesh?)");
  progress.report(1.0, "voxel filter");
  if (s.voxel > 0.0) merged = voxelGrid(merged, s.voxel);
  return merged;
}

}  // namespace weldcell::perception
