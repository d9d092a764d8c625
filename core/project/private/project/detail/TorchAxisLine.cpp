#include "project/detail/TorchAxisLine.hpp"

#include <cmath>

#include "common/Units.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/Tool.hpp"

namespace weldcell::project::detail {
namespace {

constexpr double kMaxJointStep = 0.35;  // [rad] per line step: more is a jump, not a line

std::string at(double metres) { return " at " + units::fixedText(units::mToMm(metres), 1) + " mm from the seam"; }

}  // namespace

Result<std::vector<weld::ProgramTarget>> torchAxisLine(const CellModel& model, const collision::CollisionWorld& world,
                                                       const geometry::Pose& T_base_part, const weld::ProgramTarget& atSeam,
                                                       double distance, double step, const std::string& what) {
  const auto conf = kinematics::armConfiguration(model.robot, atSeam.q);
  if (!conf) return conf.error().withContext(what);
  const int n = std::max(1, static_cast<int>(std::ceil(distance / std::max(step, 1e-4) - 1e-9)));
  std::vector<weld::ProgramTarget> out{atSeam};
  for (int k = 1; k <= n; ++k) {
    const double d = distance * k / n;
    weld::ProgramTarget t;
    t.T_part_tcp = atSeam.T_part_tcp * Eigen::Translation3d(0.0, 0.0, -d);
    const kinematics::JointVector& prev = out.back().q;
    const auto ik = kinematics::solveIkForTcp(model.robot, model.tool, T_base_part * t.T_part_tcp, &prev);
    if (ik.solutions.empty()) return Error::failed(what + ": no IK solution" + at(d) + " (" + ik.message + ")");
    const kinematics::JointVector& q = ik.solutions.front();
    const auto c = kinematics::armConfiguration(model.robot, q);
    if (!c || !(*c == *conf) || (q - prev).cwiseAbs().maxCoeff() > kMaxJointStep)
      return Error::failed(what + ": the arm would change its configuration" + at(d));
    if (const auto hit = world.firstCollision(q))
      return Error::failed(what + ": " + hit->first + " touches " + hit->second + at(d));
    t.q = q;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace weldcell::project::detail
