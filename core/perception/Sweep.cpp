#include "perception/Sweep.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/AtomicFile.hpp"

namespace weldcell::perception {

std::string toString(SweepAxis a) {
  switch (a) {
    case SweepAxis::X: return "x";
    case SweepAxis::Y: return "y";
    case SweepAxis::Z: return "z";
    case SweepAxis::Yaw: return "yaw";
  }
  return "?";
}

std::optional<SweepAxis> sweepAxisFromString(const std::string& s) {
  if (s == "x") return SweepAxis::X;
  if (s == "y") return SweepAxis::Y;
  if (s == "z") return SweepAxis::Z;
  if (s == "yaw") return SweepAxis::Yaw;
  return std::nullopt;
}

geometry::Pose offsetPose(const geometry::Pose& T, SweepAxis axis, double offset) {
  geometry::Pose out = T;
  switch (axis) {
    case SweepAxis::X: out.translation().x() += offset; break;
    case SweepAxis::Y: out.translation().y() += offset; break;
    case SweepAxis::Z: out.translation().z() += offset; break;
    case SweepAxis::Yaw: out.linear() = Eigen::AngleAxisd(offset, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear(); break;
  }
  return out;
}

Result<std::vector<SweepRow>> runSweep(const SweepScene& scene, const SweepSettings& s, const Progress& progress) {
  if (s.steps < 1 || s.steps > 10000) return Error::invalid("sweep: steps must be in 1..10000");
  if (scene.sensors.empty()) return Error::invalid("sweep: the cell has no sensor");
  if (scene.workpiece.empty()) return Error::invalid("sweep: the workpiece mesh has no faces");
  if (scene.modelCloud.empty()) return Error::invalid("sweep: the model cloud is empty");
  auto model = prepareModel(scene.modelCloud, s.registration);  // once for every step
  if (!model) return model.error();
  std::vector<SweepRow> rows;
  for (int i = 0; i < s.steps; ++i) {
    if (progress.cancelled()) return Error::cancelled("sweep: cancelled by the user");
    const double offset = s.steps == 1 ? s.maxOffset : s.maxOffset * i / (s.steps - 1);
    progress.report(static_cast<double>(i) / s.steps, "sweep step " + std::to_string(i + 1) + "/" + std::to_string(s.steps));
    SweepRow row;
    row.offset = offset;
    row.T_world_part_true = offsetPose(scene.T_world_part, s.axis, offset);
    std::vector<SceneObject> objects = scene.fixed;
    objects.push_back({"workpiece", scene.workpiece, row.T_world_part_true});
    auto sensor = VirtualSensor::create(objects);
    if (!sensor) return sensor.error();
    std::vector<PointCloud> clouds;
    for (std::size_t k = 0; k < scene.sensors.size(); ++k)
      clouds.push_back(sensor->capture(scene.sensors[k], s.seed + 1000u * static_cast<std::uint64_t>(i) + k));
    RegistrationSettings rs = s.registration;
    rs.initialGuess = scene.T_world_part;
    auto r = registerModel(*model, clouds, rs, Progress::none());
    if (!r) {
      row.error = r.error().message;
      row.result.message = row.error;
    } else {
      row.result = *r;
      const auto e = geometry::poseError(r->T_scene_model, row.T_world_part_true);
      row.translationError = e.translation;
      row.rotationError = e.rotation;
    }
    rows.push_back(std::move(row));
  }
  progress.report(1.0, "sweep done");
  return rows;
}

Status writeSweepCsv(const std::filesystem::path& path, const std::vector<SweepRow>& rows, SweepAxis axis) {
  std::ostringstream o;
  const bool yaw = axis == SweepAxis::Yaw;
  o << (yaw ? "offset_deg" : "offset_mm")
    << ",converged,fitness_mm2,rmse_mm,inlier_ratio,translation_error_mm,rotation_error_deg,iterations,time_s,message\n";
  o << std::setprecision(6);
  for (const auto& r : rows) {
    std::string msg = r.result.message;
    for (char& c : msg)
      if (c == '"') c = '\'';
    o << (yaw ? r.offset * 180.0 / M_PI : r.offset * 1000.0) << ',' << (r.result.converged ? 1 : 0) << ',';
    if (r.error.empty()) {
      o << r.result.fitness * 1e6 << ',' << r.result.rmse * 1000.0 << ',' << r.result.inlierRatio << ','
        << r.translationError * 1000.0 << ',' << r.rotationError * 180.0 / M_PI << ',' << r.result.iterations << ',';
    } else {
      o << ",,,,,,";  // refused: no pose, so no score and no error
    }
    o << r.result.time_s << ",\"" << msg << "\"\n";
  }
  return writeFileAtomically(path, o.str());
}

}  // namespace weldcell::perception
