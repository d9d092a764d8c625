// weldcell-cli fk: forward kinematics of a URDF chain; joints in degrees, pose in metres.
#include <iomanip>
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "RobotCliOptions.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::cli {
namespace fk_command {  // file-local (named: the CLI is a unity build)

struct Options {
  RobotArgs robot;
  std::string joints;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  auto robot = loadRobot(o.robot);
  if (!robot) return ctx.fail(robot.error());
  const auto& m = robot->model;
  auto q = parseJointsDeg(o.joints, m, "--joints", true);
  if (!q) return ctx.fail(q.error());
  auto T = kinematics::forwardKinematicsChecked(m, *q, robot->link);
  if (!T) return ctx.fail(T.error());
  const auto x = geometry::toXyzQuat(*T);
  const std::string link = m.links[static_cast<std::size_t>(robot->link)].name;
  if (o.json) {
    nlohmann::json j{{"link", link}, {"position", {x[0], x[1], x[2]}}, {"quaternion", {x[3], x[4], x[5], x[6]}}};
    ctx.out << j.dump(2) << '\n';
  } else {
    ctx.out << std::setprecision(9) << "link " << link << " in " << m.links.front().name << '\n'
            << "  position [m]:            " << x[0] << ' ' << x[1] << ' ' << x[2] << '\n'
            << "  quaternion [w x y z]:    " << x[3] << ' ' << x[4] << ' ' << x[5] << ' ' << x[6] << '\n';
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  addRobotOptions(sub, opt->robot);
  sub.add_option("--joints", opt->joints, "Joint values j1,...,jn [deg]")->required();
  sub.add_flag("--json", opt->json, "Print {\"link\", \"position\" [m], \"quaternion\" [w,x,y,z]} as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"fk", "Forward kinematics: the pose of a link for joint values in degrees", setup}};

}  // namespace fk_command
}  // namespace weldcell::cli
