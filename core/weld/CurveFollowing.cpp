#include "weld/CurveFollowing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "common/Units.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/InverseKinematics.hpp"
#include "weld/detail/CellCheck.hpp"
#include "weld/detail/JointTable.hpp"

namespace weldcell::weld {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kConfigurations = 8;   // OPW configurations, indexed by ABB's cfx
constexpr double kNearTieBreak = 0.05;  // as the optimiser's: towards the configuration the section starts near

/// "112", "112.5": one decimal, a trailing ".0" dropped (messages).
std::string compact(double v) {
  std::string s = units::fixedText(v, 1);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

/// "rotation curve: at s = 112 mm the rotation 35 deg" of point i at column j.
std::string where(const WeldPath& path, const RotationMap& map, int i, int j) {
  return "rotation curve: at s = " + compact(units::mToMm(path.points[static_cast<std::size_t>(i)].station.arcLength)) +
         " mm the rotation " + compact(units::radToDeg(map.rotations[static_cast<std::size_t>(j)])) + " deg";
}

/// The first usable solution of each configuration in a cell (nullptr where there is none).
std::array<const MapSolution*, kConfigurations> byConfiguration(const MapCell& cell) {
  std::array<const MapSolution*, kConfigurations> out{};
  for (const auto& s : cell.solutions) {
    auto& slot = out[static_cast<std::size_t>(s.configuration.cfx())];
    if (!slot) slot = &s;
  }
  return out;
}

/// One configuration followed along the columns: its joint path, cost, or why it cannot be.
struct Candidate {
  bool feasible = false;
  WeldPiece piece;
  double score = kInf;     // cost + the tie-break towards `near`
  int stepPoint = -1;      // the first point whose step from the previous exceeds the bound
  int stepJoint = -1;
  double stepRate = 0.0;   // [rad/mm] of that step
  bool wristTurns = false;  // the wrist's turns leave the axis limits
};

/// The joint path of configuration `b` at the curve's own rotations rather than the nearest
/// columns': at each point the analytic solution of that configuration nearest to the column's
/// (the map's columns are 5 deg apart; a curve between them would otherwise step the wrist by a
/// whole column at once). Where the exact pose has no such solution within the limits and clear
/// of the wrist singularity, the column's solution stays.
void followExactly(std::vector<kinematics::JointVector>& q, std::vector<double>& rotations, int b,
                   const kinematics::RobotModel& robot, const WeldPath& path, const RotationMap& map,
                   const std::vector<int>& columns, const RotationCurve& curve, const ReachContext& context) {
  if (!robot.opw) return;
  rotations.resize(q.size());
  kinematics::IkOptions o;
  o.solver = kinematics::IkSolverKind::Opw;
  o.includeTurns = false;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& p = path.points[i];
    rotations[i] = map.rotations[static_cast<std::size_t>(columns[i])];  // the column's, unless solved below
    const double rotation = curve.at(p.station.arcLength);
    const geometry::Pose T_base_tcp = context.T_base_part * p.T_part_tcp * Eigen::AngleAxisd(rotation, Eigen::Vector3d::UnitZ());
    const geometry::Pose T_base_flange = T_base_tcp * context.T_flange_tcp.inverse();
    const auto ik = kinematics::solveIk(robot, T_base_flange, &q[i], o);
    const Eigen::Vector3d wrist = kinematics::opwWristCentre(*robot.opw, T_base_flange);
    for (const auto& s : ik.solutions) {  // nearest to the column's first
      if (std::abs(s[4]) < context.singularityBound) continue;
      if (kinematics::armConfigurationAt(*robot.opw, s, wrist).cfx() != b) continue;
      q[i] = s;
      rotations[i] = rotation;
      break;
    }
  }
}

}  // namespace

RotationCurve curveOf(const WeldPath& path, const RotationMap& map, const WeldPiece& piece, int count) {
  RotationCurve curve;
  const int n = static_cast<int>(piece.rotationIndex.size());
  if (n == 0 || piece.first < 0 || piece.first + n > static_cast<int>(path.points.size())) return curve;
  // The piece's rotations unwrapped along it (a piece may cross the map's +-pi seam).
  std::vector<double> r(static_cast<std::size_t>(n));
  r[0] = map.rotations[static_cast<std::size_t>(piece.rotationIndex[0])];
  for (std::size_t k = 1; k < r.size(); ++k)
    r[k] = r[k - 1] + detail::wrapToPi(map.rotations[static_cast<std::size_t>(piece.rotationIndex[k])] - r[k - 1]);
  // whole turns so that the curve lies as near zero as it can (within [-2 pi, 2 pi])
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  const double shift = -2.0 * units::kPi * std::round(0.5 * (*lo + *hi) / (2.0 * units::kPi));
  count = std::clamp(count, 2, std::max(2, n));
  int previous = -1;
  for (int c = 0; c < count; ++c) {
    const int k = n == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(c) * (n - 1) / (count - 1)));
    if (k == previous) continue;
    previous = k;
    curve.points.push_back({path.points[static_cast<std::size_t>(piece.first + k)].station.arcLength,
                            r[static_cast<std::size_t>(k)] + shift});
  }
  return curve;
}

int nearestColumn(const RotationMap& map, double rotation) {
  int best = 0;
  double bestDistance = kInf;
  // whole turns: the rotation itself first, so that a map wider than a turn keeps its column
  for (const int turn : {0, -1, 1, -2, 2, -3, 3}) {
    const double r = rotation + 2.0 * units::kPi * turn;
    for (int j = 0; j < map.rotationCount(); ++j) {
      const double d = std::abs(r - map.rotations[static_cast<std::size_t>(j)]);
      if (d < bestDistance - 1e-12) {
        bestDistance = d;
        best = j;
      }
    }
  }
  return best;
}

Result<WeldSolution> followRotationCurve(const kinematics::RobotModel& robot, const WeldPath& path, RotationMap& map,
                                         const RotationCurve& curve, const ReachContext* context,
                                         const OptimiserSettings& settings,
                                         const std::optional<kinematics::JointVector>& near) {
  if (auto valid = validate(curve, "rotation curve"); !valid) return valid.error();
  const int n = map.pointCount;
  if (n == 0 || map.rotationCount() == 0 || static_cast<int>(path.points.size()) != n)
    return Error::invalid("rotation curve: the map (" + std::to_string(n) + " points, " +
                          std::to_string(map.rotationCount()) + " rotations) does not cover the path '" + path.section +
                          "' (" + std::to_string(path.points.size()) + " points)");
  if (robot.dof() < 1) return Error::invalid("rotation curve: the robot has no joints");

  std::vector<int> columns(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    columns[static_cast<std::size_t>(i)] = nearestColumn(map, curve.at(path.points[static_cast<std::size_t>(i)].station.arcLength));
  const auto cellAt = [&](int i) -> MapCell& { return map.at(i, columns[static_cast<std::size_t>(i)]); };
  const bool lazy = context && context->collisionFree;
  const detail::JointTable joints(robot, settings);

  // Collision-checks every unchecked solution on the curve; true when something was checked.
  // Before an error is given, so that a lazy map refuses exactly as the fully checked one does.
  const auto checkAll = [&]() {
    if (!lazy) return false;
    bool any = false;
    for (int i = 0; i < n; ++i) {
      MapCell& cell = cellAt(i);
      const bool unchecked = std::any_of(cell.solutions.begin(), cell.solutions.end(),
                                         [](const MapSolution& s) { return !s.collisionChecked; });
      if (!unchecked) continue;
      detail::checkCell(cell, *context);
      any = true;
    }
    return any;
  };

  for (;;) {
    // 1. Every cell on the curve must offer a usable solution.
    int blocked = -1;
    for (int i = 0; i < n && blocked < 0; ++i)
      if (cellAt(i).state != CellState::Reachable || cellAt(i).solutions.empty()) blocked = i;
    if (blocked >= 0) {
      if (checkAll()) continue;
      const MapCell& cell = cellAt(blocked);
      const std::string contact = cell.state == CellState::Colliding && !cell.contact.empty() ? " (" + cell.contact + ")" : std::string();
      std::string state(toString(cell.state));  // "out_of_limits" -> "out of limits"
      std::replace(state.begin(), state.end(), '_', ' ');
      return Error::failed(where(path, map, blocked, columns[static_cast<std::size_t>(blocked)]) + " is " + state + contact);
    }

    // 2. The configurations offered at every point.
    std::vector<std::array<const MapSolution*, kConfigurations>> nodes(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) nodes[static_cast<std::size_t>(i)] = byConfiguration(cellAt(i));
    int reach = 0;  // the furthest point any one configuration reaches from the start
    std::array<bool, kConfigurations> throughout{};
    for (int b = 0; b < kConfigurations; ++b) {
      int i = 0;
      while (i < n && nodes[static_cast<std::size_t>(i)][static_cast<std::size_t>(b)]) ++i;
      throughout[static_cast<std::size_t>(b)] = i == n;
      reach = std::max(reach, i);
    }
    if (reach < n) {
      if (checkAll()) continue;
      return Error::failed(where(path, map, reach, columns[static_cast<std::size_t>(reach)]) + " changes the arm configuration");
    }

    // 3. Each such configuration's joint path: the step bound, the wrist's turns, the cost.
    std::array<Candidate, kConfigurations> candidates;
    int chosen = -1;
    for (int b = 0; b < kConfigurations; ++b) {
      if (!throughout[static_cast<std::size_t>(b)]) continue;
      Candidate& c = candidates[static_cast<std::size_t>(b)];
      WeldPiece& piece = c.piece;
      piece.first = 0;
      piece.last = n - 1;
      piece.rotationIndex = columns;
      piece.configuration = nodes[0][static_cast<std::size_t>(b)]->configuration;
      for (int i = 0; i < n; ++i) piece.q.push_back(nodes[static_cast<std::size_t>(i)][static_cast<std::size_t>(b)]->q);
      if (context) followExactly(piece.q, piece.rotations, b, robot, path, map, columns, curve, *context);
      for (int i = 1; i < n && c.stepPoint < 0; ++i) {
        const double ds_mm = std::max(1e3 * (path.points[static_cast<std::size_t>(i)].station.arcLength -
                                             path.points[static_cast<std::size_t>(i - 1)].station.arcLength),
                                      1e-6);
        const Eigen::VectorXd d = joints.step(piece.q[static_cast<std::size_t>(i - 1)], piece.q[static_cast<std::size_t>(i)]);
        const double maxStep = settings.maxJointStepPerMm * ds_mm;
        for (int k = 0; k < joints.dof; ++k)
          if (std::abs(d[k]) > maxStep && (c.stepJoint < 0 || std::abs(d[k]) > c.stepRate * ds_mm)) {
            c.stepPoint = i;
            c.stepJoint = k;
            c.stepRate = std::abs(d[k]) / ds_mm;
          }
      }
      if (c.stepPoint >= 0) continue;
      const kinematics::JointVector start = piece.q.front();
      if (!detail::unwrapPiece(piece, joints, near)) {
        c.wristTurns = true;
        continue;
      }
      piece.cost = detail::pieceCost(piece, joints, settings);
      c.score = piece.cost + (near ? kNearTieBreak * kinematics::jointDistance(start, *near) : 0.0);
      c.feasible = true;
      if (chosen < 0 || c.score < candidates[static_cast<std::size_t>(chosen)].score) chosen = b;
    }
    if (chosen < 0) {
      if (checkAll()) continue;
      // The configuration that goes furthest before a step over the bound names the problem.
      int worst = -1;
      for (int b = 0; b < kConfigurations; ++b) {
        const Candidate& c = candidates[static_cast<std::size_t>(b)];
        if (!throughout[static_cast<std::size_t>(b)] || c.stepPoint < 0) continue;
        if (worst < 0 || c.stepPoint > candidates[static_cast<std::size_t>(worst)].stepPoint) worst = b;
      }
      if (worst < 0)
        return Error::failed("rotation curve: from s = " + compact(units::mToMm(path.points.front().station.arcLength)) +
                             " mm to " + compact(units::mToMm(path.length())) +
                             " mm the wrist would turn beyond its axis limits in every arm configuration");
      const Candidate& c = candidates[static_cast<std::size_t>(worst)];
      return Error::failed(where(path, map, c.stepPoint, columns[static_cast<std::size_t>(c.stepPoint)]) + ": joint " +
                           std::to_string(c.stepJoint + 1) + " steps " + compact(units::radToDeg(c.stepRate)) +
                           " deg/mm (limit " + compact(units::radToDeg(settings.maxJointStepPerMm)) + " deg/mm)");
    }

    // 4. A lazy map: the chosen solutions collision-checked; where one collides, its cell is
    // checked whole and marked, and the configuration chosen again.
    if (lazy) {
      bool collided = false;
      const int b = chosen;
      for (int i = 0; i < n; ++i) {
        MapCell& cell = cellAt(i);
        // the node's solution: the cell's first of that configuration (byConfiguration)
        const auto s = std::find_if(cell.solutions.begin(), cell.solutions.end(),
                                    [&](const MapSolution& m) { return m.configuration.cfx() == b; });
        if (s == cell.solutions.end() || s->collisionChecked) continue;
        if (context->collisionFree(s->q)) {
          s->collisionChecked = true;
          continue;
        }
        detail::checkCell(cell, *context);  // every unchecked solution of the cell, the colliding ones out
        collided = true;
      }
      if (collided) continue;
    }

    WeldSolution out;
    out.pieces.push_back(std::move(candidates[static_cast<std::size_t>(chosen)].piece));
    out.message = "follows the operator's rotation curve";
    return out;
  }
}

}  // namespace weldcell::weld
