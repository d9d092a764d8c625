// weldcell-cli ik: every inverse-kinematics solution of a pose, nearest to --near first.
#include <iomanip>
#include <nlohmann/json.hpp>

#include "CliOptions.hpp"
#include "Command.hpp"
#include "RobotCliOptions.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "kinematics/InverseKinematics.hpp"

namespace weldcell::cli {
namespace ik_command {  // file-local (named: the CLI is a unity build)

struct Options {
  RobotArgs robot;
  std::string pose, near;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  auto robot = loadRobot(o.robot);
  if (!robot) return ctx.fail(robot.error());
  const auto& m = robot->model;
  auto p = parseNumberList(o.pose, "--pose", 7);
  if (!p) return ctx.fail(p.error());
  const auto& v = *p;
  const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
  if (quat.norm() < 1e-9) return ctx.fail("--pose: the quaternion (qw,qx,qy,qz) is zero");
  const geometry::Pose T = geometry::poseFromPositionQuaternion({v[0], v[1], v[2]}, quat);
  kinematics::JointVector nearQ;
  if (!o.near.empty()) {
    auto n = parseJointsDeg(o.near, m, "--near", false);
    if (!n) return ctx.fail(n.error());
    nearQ = *n;
  }
  kinematics::IkOptions ik;
  ik.link = robot->link;
  const auto r = kinematics::solveIk(m, T, nearQ.size() ? &nearQ : nullptr, ik);
  const std::string link = m.links[static_cast<std::size_t>(robot->link)].name;
  if (o.json) {
    nlohmann::json sols = nlohmann::json::array();
    for (const auto& s : r.solutions) {
      nlohmann::json row = nlohmann::json::array();
      for (int i = 0; i < s.size(); ++i) row.push_back(units::radToDeg(s[i]));
      sols.push_back(row);
    }
    nlohmann::json j{{"link", link},
                     {"solver", m.opw ? "opw" : "dls"},
                     {"status", std::string(kinematics::toString(r.status))},
                     {"message", r.message},
                     {"joints", m.activeJointNames()},
                     {"solutions", sols}};
    ctx.out << j.dump(2) << '\n';
  } else {
    ctx.out << "link " << link << ": " << r.solutions.size() << " solution(s), " << kinematics::toString(r.status)
            << (r.message.empty() ? "" : " (" + r.message + ")") << (m.opw ? ", analytic" : ", numerical") << '\n';
    ctx.out << std::fixed << std::setprecision(4);
    for (const auto& s : r.solutions) {
      ctx.out << " ";
      for (int i = 0; i < s.size(); ++i) ctx.out << ' ' << std::setw(10) << units::radToDeg(s[i]);
      ctx.out << '\n';
    }
  }
  if (!r.ok()) return ctx.fail(Error::failed("no IK solution for link '" + link + "': " +
                                             std::string(kinematics::toString(r.status)) +
                                             (r.message.empty() ? "" : " (" + r.message + ")")));
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  addRobotOptions(sub, opt->robot);
  sub.add_option("--pose", opt->pose, "Pose of the link in the base frame: x,y,z [m],qw,qx,qy,qz")->required();
  sub.add_option("--near", opt->near, "Reference joints j1,...,jn [deg]: solutions nearest to it first");
  sub.add_flag("--json", opt->json, "Print {\"solutions\": [[deg,...],...], \"status\", ...} as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"ik", "Inverse kinematics: every joint solution (deg) of a link pose, nearest first", setup}};

}  // namespace ik_command
}  // namespace weldcell::cli
