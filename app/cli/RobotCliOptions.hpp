#pragma once
// Shared by the fk and ik subcommands: --robot / --package-path / --link, and joint lists in
// degrees checked joint by joint.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "common/Units.hpp"
#include "kinematics/UrdfLoader.hpp"

namespace weldcell::cli {

struct RobotArgs {
  std::string robot;
  std::vector<std::string> packagePaths;
  std::string link;
};

inline void addRobotOptions(CLI::App& sub, RobotArgs& a) {
  sub.add_option("--robot", a.robot, "Robot URDF file")->required();
  sub.add_option("--package-path", a.packagePaths,
                 "Folder holding packages for package:// URIs (repeatable; ROS_PACKAGE_PATH is searched too)");
  sub.add_option("--link", a.link, "Link whose pose is meant (default: the chain's tip)");
}

struct LoadedRobot {
  kinematics::RobotModel model;
  int link = -1;
};

/// Loads the chain; a --link off the default chain becomes the chain's tip.
inline Result<LoadedRobot> loadRobot(const RobotArgs& a) {
  kinematics::UrdfLoadOptions o;
  for (const auto& p : a.packagePaths) o.packagePaths.emplace_back(p);
  o.useRosPackagePathEnv = true;
  o.loadMeshes = false;
  auto m = kinematics::loadUrdf(a.robot, o);
  if (!m) return m.error();
  if (!a.link.empty() && m->linkIndex(a.link) < 0) {
    o.tipLink = a.link;
    m = kinematics::loadUrdf(a.robot, o);
    if (!m) return m.error();
  }
  if (m->dof() == 0)
    return Error::invalid(a.robot + ": robot '" + m->name + "' has no movable joint between its base link '" +
                          (m->links.empty() ? std::string("?") : m->links.front().name) +
                          "' and its tip: fk and ik need a chain of revolute or prismatic joints");
  LoadedRobot r{std::move(*m), -1};
  r.link = a.link.empty() ? r.model.tipLink : r.model.linkIndex(a.link);
  return r;
}

/// "10,20,..." in degrees -> radians; errors name the flag and the joint.
inline Result<kinematics::JointVector> parseJointsDeg(const std::string& text, const kinematics::RobotModel& m,
                                                      const std::string& flag, bool checkLimits) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) items.push_back(item);
  const auto names = m.activeJointNames();
  if (items.size() != static_cast<std::size_t>(m.dof())) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return Error::invalid(flag + ": robot '" + m.name + "' has " + std::to_string(m.dof()) + " joints (" + list +
                          "), got " + std::to_string(items.size()) + " values");
  }
  kinematics::JointVector q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    const std::string& name = names[static_cast<std::size_t>(i)];
    std::string t = items[static_cast<std::size_t>(i)];
    t.erase(0, t.find_first_not_of(" \t"));
    t.erase(t.find_last_not_of(" \t") + 1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v))
      return Error::invalid(flag + ": joint '" + name + "' value '" + t + "' is not a finite number of degrees");
    q[i] = units::degToRad(v);
    const auto& l = m.limits(i);
    if (checkLimits && (q[i] < l.lower - 1e-9 || q[i] > l.upper + 1e-9)) {
      std::ostringstream s;
      s << flag << ": joint '" << name << "' = " << v << " deg is outside its limits [" << units::radToDeg(l.lower) << ", "
        << units::radToDeg(l.upper) << "] deg";
      return Error::invalid(s.str());
    }
  }
  return q;
}

}  // namespace weldcell::cli
