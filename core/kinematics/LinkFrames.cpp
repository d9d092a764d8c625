#include "kinematics/LinkFrames.hpp"

#include <cassert>
#include <cmath>

namespace weldcell::kinematics {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

}  // namespace

LinkFrames::LinkFrames(const RobotModel& model, const Pose& T_world_base) : links_(model.links.size()) {
  base_.R = T_world_base.linear();
  base_.p = T_world_base.translation();
  int active = 0;
  for (const Joint& j : model.joints) {
    Step s;
    s.parent = j.parentLink;
    s.child = j.childLink;
    s.R0 = j.T_parent_joint.linear();
    s.p0 = j.T_parent_joint.translation();
    const Eigen::Vector3d a = j.axis.normalized();
    const Eigen::Matrix3d S = skew(a);
    s.Rsin = s.R0 * S;
    s.Rcos = s.R0 * S * S;
    s.dp = s.R0 * a;
    s.prismatic = j.type == Joint::Type::Prismatic;
    if (j.movable()) s.active = active++;
    steps_.push_back(s);
  }
}

void LinkFrames::evaluate(const JointVector& q, std::vector<Frame>& T_world_links) const {
  T_world_links.resize(links_);
  T_world_links[0] = base_;
  Frame local;
  for (const Step& s : steps_) {
    local.R = s.R0;
    local.p = s.p0;
    if (s.active >= 0) {
      const double v = q[s.active];
      if (s.prismatic) {
        local.p += v * s.dp;
      } else {
        local.R += std::sin(v) * s.Rsin + (1.0 - std::cos(v)) * s.Rcos;
      }
    }
    T_world_links[static_cast<std::size_t>(s.child)] = compose(T_world_links[static_cast<std::size_t>(s.parent)], local);
  }
}

}  // namespace weldcell::kinematics
