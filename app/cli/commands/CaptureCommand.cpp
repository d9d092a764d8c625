// weldcell-cli capture: virtual RGB-D captures of the cell's real scene (or live, OpenNI2).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "CliOptions.hpp"
#include "Command.hpp"
#include "PerceptionCell.hpp"
#include "common/Units.hpp"
#include "perception/CloudIO.hpp"
#include "perception/LiveCapture.hpp"
#include "project/CellPerception.hpp"

namespace weldcell::cli {
namespace capture_command {  // file-local (named: the CLI is a unity build)


struct Options {
  std::string project, sensor, offset, noise = "kinect", out, device;
  std::uint64_t seed = 1;
  bool live = false;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  auto pc = loadPerceptionCell(o.project);
  if (!pc) return ctx.fail(pc.error());
  if (o.noise != "none" && o.noise != "kinect")
    return ctx.fail(Error::invalid("--noise: '" + o.noise + "' is not none or kinect"));
  geometry::Pose T_true = pc->cell.workpiece.T_world_part;
  if (!o.offset.empty()) {
    auto v = parseNumberList(o.offset, "--part-offset", 4);
    if (!v) return ctx.fail(v.error());
    T_true = project::offsetPartPose(T_true, Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]), units::degToRad((*v)[3]));
  }
  // Each sensor's noise seed is seed + its index in the cell, as captureCell numbers them, so
  // --sensor NAME gives the same cloud as that sensor's file from a capture of all of them.
  std::vector<std::pair<perception::SensorSpec, std::uint64_t>> sensors;
  for (std::size_t i = 0; i < pc->sensors.size(); ++i)
    if (o.sensor.empty() || pc->sensors[i].name == o.sensor) sensors.emplace_back(pc->sensors[i], i);
  if (sensors.empty()) return ctx.fail(Error::notFound(o.project + ": no sensor named '" + o.sensor + "'"));
  if (!o.device.empty() && !o.live) return ctx.fail(Error::invalid("--device: only with --live"));
  if (!o.device.empty() && sensors.size() != 1)
    return ctx.fail(Error::invalid("--device names one device: give --sensor NAME (the cell has " +
                                   std::to_string(sensors.size()) + " sensors)"));
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return ctx.fail(Error::io(o.out + ": cannot create the folder: " + ec.message()));

  std::optional<perception::VirtualSensor> vs;
  if (!o.live) {
    auto objects = pc->fixed;
    objects.push_back({pc->cell.workpiece.name, pc->workpiece, T_true});
    auto created = perception::VirtualSensor::create(objects);
    if (!created) return ctx.fail(created.error().withContext(o.project));
    vs.emplace(std::move(*created));
  }
  // Every cloud first, then the files: a sensor that sees nothing leaves no partial capture.
  std::vector<perception::PointCloud> clouds;
  for (auto [s, index] : sensors) {
    if (o.noise == "none") s.noise.type = perception::NoiseModel::Type::None;
    if (o.live) {
      perception::LiveCaptureOptions live;
      live.deviceUri = o.device.empty() ? "#" + std::to_string(index + 1) : o.device;
      auto c = perception::captureLive(s, live);
      if (!c) return ctx.fail(c.error());
      clouds.push_back(std::move(*c));
    } else {
      clouds.push_back(vs->capture(s, o.seed + index));
    }
    if (clouds.back().empty())
      return ctx.fail(Error::failed("capture: sensor '" + s.name + "' sees nothing (check its pose and range)"));
  }
  nlohmann::json files = nlohmann::json::array();
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const std::string& name = sensors[k].first.name;
    const auto file = (std::filesystem::path(o.out) / (name + ".pcd")).string();
    if (auto st = perception::saveCloud(file, clouds[k]); !st) return ctx.fail(st.error());
    files.push_back({{"sensor", name}, {"file", file}, {"points", clouds[k].size()}});
  }
  if (o.json) {
    ctx.out << nlohmann::json{{"files", files}, {"T_world_part", poseJson(T_true)}, {"live", o.live}}.dump(2) << '\n';
  } else {
    for (const auto& f : files)
      ctx.out << f["sensor"].get<std::string>() << ": " << f["points"].get<std::size_t>() << " points -> "
              << f["file"].get<std::string>() << '\n';
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "Project file (.wcell)")->required();
  sub.add_option("--sensor", opt->sensor, "Only this sensor (default: every sensor of the cell)");
  sub.add_option("--part-offset", opt->offset,
                 "The real workpiece's offset from its virtual pose: x,y,z [m] in the world, yaw [deg] about world z");
  sub.add_option("--noise", opt->noise, "none | kinect (the sensor's noise model)");
  sub.add_option("--seed", opt->seed, "Noise seed");
  sub.add_option("--out", opt->out, "Folder for one <sensor>.pcd per sensor")->required();
  sub.add_flag("--live", opt->live, "Grab from a connected OpenNI2 device instead of the virtual sensor");
  sub.add_option("--device", opt->device,
                 "With --live and one sensor: its OpenNI2 device (URI, or #N for the N-th connected); default: the "
                 "cell's k-th sensor grabs from device #k");
  sub.add_flag("--json", opt->json, "Print the files and the true T_world_part as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"capture", "Capture the cell's real scene with its RGB-D sensors (virtual, or --live OpenNI2)", setup}};

}  // namespace capture_command
}  // namespace weldcell::cli
