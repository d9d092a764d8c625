#include "perception/Sweep.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Units.hpp"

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
  auto series = runSweepComparison(scene, s, {{"", s.registration}}, progress);
  if (!series) return series.error();
  return std::move(series->front().rows);
}

Result<std::vector<SweepSeries>> runSweepComparison(const SweepScene& scene, const SweepSettings& s,
                                                    const std::vector<SweepMethod>& methods, const Progress& progress) {
  if (s.steps < 1 || s.steps > 10000) return Error::invalid("sweep: steps must be in 1..10000");
  if (methods.empty()) return Error::invalid("sweep: no registration method to run");
  if (scene.sensors.empty()) return Error::invalid("sweep: the cell has no sensor");
  if (scene.workpiece.empty()) return Error::invalid("sweep: the workpiece mesh has no faces");
  if (scene.modelCloud.empty()) return Error::invalid("sweep: the model cloud is empty");
  std::vector<RegistrationModel> models;  // once per method for every step
  std::vector<SweepSeries> series;
  for (const auto& m : methods) {
    auto model = prepareModel(scene.modelCloud, m.registration);
    if (!model) return model.error();
    models.push_back(std::move(*model));
    series.push_back({m.name, {}});
  }
  const double total = static_cast<double>(s.steps) * static_cast<double>(methods.size());
  for (int i = 0; i < s.steps; ++i) {
    const double offset = s.steps == 1 ? s.maxOffset : s.maxOffset * i / (s.steps - 1);
    const geometry::Pose T_true = offsetPose(scene.T_world_part, s.axis, offset);
    std::vector<SceneObject> objects = scene.fixed;
    objects.push_back({"workpiece", scene.workpiece, T_true});
    auto sensor = VirtualSensor::create(objects);
    if (!sensor) return sensor.error();
    std::vector<PointCloud> clouds;  // one capture per step, registered by every method
    for (std::size_t k = 0; k < scene.sensors.size(); ++k)
      clouds.push_back(sensor->capture(scene.sensors[k], s.seed + 1000u * static_cast<std::uint64_t>(i) + k));
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (progress.cancelled()) return Error::cancelled("sweep: cancelled by the user");
      const double done = static_cast<double>(i) * static_cast<double>(methods.size()) + static_cast<double>(m);
      progress.report(done / total, "sweep step " + std::to_string(i + 1) + "/" + std::to_string(s.steps) +
                                        (methods.size() > 1 ? " (" + methods[m].name + ")" : std::string()));
      SweepRow row;
      row.offset = offset;
      row.T_world_part_true = T_true;
      RegistrationSettings rs = methods[m].registration;
      rs.initialGuess = scene.T_world_part;
      auto r = registerModel(models[m], clouds, rs, Progress::none());
      if (!r) {
        row.error = r.error().message;
        row.result.message = row.error;
      } else {
        row.result = *r;
        const auto e = geometry::poseError(r->T_scene_model, row.T_world_part_true);
        row.translationError = e.translation;
        row.rotationError = e.rotation;
      }
      series[m].rows.push_back(std::move(row));
    }
  }
  progress.report(1.0, "sweep done");
  return series;
}

namespace {

void csvRow(std::ostringstream& o, const SweepRow& r, bool yaw) {
  std::string msg = r.result.message;
  for (char& c : msg)
    if (c == '"') c = '\'';
  o << (yaw ? units::radToDeg(r.offset) : r.offset * 1000.0) << ',' << (r.result.converged ? 1 : 0) << ',';
  if (r.error.empty()) {
    o << r.result.fitness * 1e6 << ',' << r.result.rmse * 1000.0 << ',' << r.result.inlierRatio << ','
      << r.translationError * 1000.0 << ',' << units::radToDeg(r.rotationError) << ',' << r.result.iterations << ',';
  } else {
    o << ",,,,,,";  // refused: no pose, so no score and no error
  }
  o << r.result.time << ",\"" << msg << "\"\n";
}

const char* kCsvColumns =
    ",converged,fitness_mm2,rmse_mm,inlier_ratio,translation_error_mm,rotation_error_deg,iterations,time_s,message\n";

}  // namespace

Status writeSweepCsv(const std::filesystem::path& path, const std::vector<SweepRow>& rows, SweepAxis axis) {
  std::ostringstream o;
  const bool yaw = axis == SweepAxis::Yaw;
  o << (yaw ? "offset_deg" : "offset_mm") << kCsvColumns;
  o << std::setprecision(6);
  for (const auto& r : rows) csvRow(o, r, yaw);
  return writeFileAtomically(path, o.str());
}

Status writeSweepCsv(const std::filesystem::path& path, const std::vector<SweepSeries>& series, SweepAxis axis) {
  std::ostringstream o;
  const bool yaw = axis == SweepAxis::Yaw;
  o << "method," << (yaw ? "offset_deg" : "offset_mm") << kCsvColumns;
  o << std::setprecision(6);
  for (const auto& se : series)
    for (const auto& r : se.rows) {
      o << se.method << ',';
      csvRow(o, r, yaw);
    }
  return writeFileAtomically(path, o.str());
}

}  // namespace weldcell::perception
