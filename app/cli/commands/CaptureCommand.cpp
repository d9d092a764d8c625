// weldcell-cli capture: virtual RGB-D captures of the cell's real scene (or live, OpenNI2).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "CliOptions.hpp"
#include "Command.hpp"
#include "PerceptionCell.hpp"
#include "perception/CloudIO.hpp"
#include "perception/LiveCapture.hpp"
#include "project/CellPerception.hpp"

namespace weldcell::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::function<int(const Context&)> setup(CLI::App& sub) {
  struct Options {
    std::string project, sensor, offset, noise = "kinect", out;
    std::uint64_t seed = 1;
    bool live = false;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "Project file (.wcell)")->required();
  sub.add_option("--sensor", opt->sensor, "Only this sensor (default: every sensor of the cell)");
  sub.add_option("--part-offset", opt->offset,
                 "The real workpiece's offset from its virtual pose: x,y,z [m] in the world, yaw [deg] about world z");
  sub.add_option("--noise", opt->noise, "none | kinect (the sensor's noise model)");
  sub.add_option("--seed", opt->seed, "Noise seed");
  sub.add_option("--out", opt->out, "Folder for one <sensor>.pcd per sensor")->required();
  sub.add_flag("--live", opt->live, "Grab from a connected OpenNI2 device instead of the virtual sensor");
  sub.add_flag("--json", opt->json, "Print the files and the true T_world_part as JSON");
  return [opt](const Context& ctx) {
    auto pc = loadPerceptionCell(opt->project);
    if (!pc) return ctx.fail(pc.error());
    if (opt->noise != "none" && opt->noise != "kinect")
      return ctx.fail(Error::invalid("--noise: '" + opt->noise + "' is not none or kinect"));
    geometry::Pose T_true = pc->cell.workpiece.T_world_part;
    if (!opt->offset.empty()) {
      auto v = parseNumberList(opt->offset, "--part-offset", 4);
      if (!v) return ctx.fail(v.error());
      T_true = project::offsetPartPose(T_true, Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]), (*v)[3] * kDeg);
    }
    std::vector<perception::SensorSpec> sensors;
    for (const auto& s : pc->sensors)
      if (opt->sensor.empty() || s.name == opt->sensor) sensors.push_back(s);
    if (sensors.empty()) return ctx.fail(Error::notFound(opt->project + ": no sensor named '" + opt->sensor + "'"));
    std::error_code ec;
    std::filesystem::create_directories(opt->out, ec);
    if (ec) return ctx.fail(Error::io(opt->out + ": cannot create the folder: " + ec.message()));

    std::optional<perception::VirtualSensor> vs;
    if (!opt->live) {
      auto objects = pc->fixed;
      objects.push_back({pc->cell.workpiece.name, pc->workpiece, T_true});
      auto created = perception::VirtualSensor::create(objects);
      if (!created) return ctx.fail(created.error().withContext(opt->project));
      vs.emplace(std::move(*created));
    }
    nlohmann::json files = nlohmann::json::array();
    std::uint64_t k = 0;
    for (auto s : sensors) {
      if (opt->noise == "none") s.noise.type = perception::NoiseModel::Type::None;
      perception::PointCloud cloud;
      if (opt->live) {
        auto c = perception::captureLive(s);
        if (!c) return ctx.fail(c.error());
        cloud = std::move(*c);
      } else {
        cloud = vs->capture(s, opt->seed + k++);
      }
      const auto file = (std::filesystem::path(opt->out) / (s.name + ".pcd")).string();
      if (cloud.empty()) return ctx.fail(Error::failed("capture: sensor '" + s.name + "' sees nothing (check its pose and range)"));
      if (auto st = perception::saveCloud(file, cloud); !st) return ctx.fail(st.error());
      files.push_back({{"sensor", s.name}, {"file", file}, {"points", cloud.size()}});
    }
    if (opt->json) {
      ctx.out << nlohmann::json{{"files", files}, {"T_world_part", poseJson(T_true)}, {"live", opt->live}}.dump(2) << '\n';
    } else {
      for (const auto& f : files)
        ctx.out << f["sensor"].get<std::string>() << ": " << f["points"].get<std::size_t>() << " points -> "
                << f["file"].get<std::string>() << '\n';
    }
    return kExitOk;
  };
}

const Registrar registrar{{"capture", "Capture the cell's real scene with its RGB-D sensors (virtual, or --live OpenNI2)", setup}};

}  // namespace
}  // namespace weldcell::cli
