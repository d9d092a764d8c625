#include "weld/RotationOptimiser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "common/Units.hpp"
#include "kinematics/InverseKinematics.hpp"
#include "weld/detail/CellCheck.hpp"
#include "weld/detail/JointTable.hpp"

namespace weldcell::weld {
namespace {

using detail::JointTable;
using detail::unwrapPiece;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBranches = 8;            // OPW configurations, indexed by ABB's cfx
constexpr double kSplitCost = 50.0;     // [rad] arc off, retract, re-orient, re-approach
constexpr double kNearWeight = 0.05;    // tie-break towards the configuration the section starts near
constexpr int kRunStart = -1;           // a node that starts a piece after a gap (or at the path start)

/// The usable solution of each branch in each cell: node (point i, rotation j, branch b).
struct Nodes {
  int rotations = 0;
  std::vector<const MapSolution*> at;  // [(i * rotations + j) * kBranches + b]
  [[nodiscard]] const MapSolution* get(int i, int node) const {
    return at[static_cast<std::size_t>(i) * static_cast<std::size_t>(rotations * kBranches) + static_cast<std::size_t>(node)];
  }
};

Nodes indexNodes(const RotationMap& map) {
  Nodes n;
  n.rotations = map.rotationCount();
  n.at.assign(static_cast<std::size_t>(map.pointCount) * static_cast<std::size_t>(n.rotations * kBranches), nullptr);
  for (int i = 0; i < map.pointCount; ++i)
    for (int j = 0; j < n.rotations; ++j)
      for (const auto& s : map.at(i, j).solutions) {
        const int b = s.configuration.cfx();
        auto& slot = n.at[(static_cast<std::size_t>(i) * static_cast<std::size_t>(n.rotations) + static_cast<std::size_t>(j)) *
                              kBranches + static_cast<std::size_t>(b)];
        if (!slot) slot = &s;
      }
  return n;
}

/// Why no rotation at points first..last is usable: the states of their cells.
std::string gapReason(const RotationMap& map, int first, int last) {
  int counts[5] = {0, 0, 0, 0, 0};
  int total = 0;
  for (int i = first; i <= last; ++i)
    for (int j = 0; j < map.rotationCount(); ++j) {
      ++counts[static_cast<int>(map.at(i, j).state)];
      ++total;
    }
  if (total == 0) return "no rotation sampled";
  std::ostringstream o;
  const CellState order[] = {CellState::Colliding, CellState::Singular, CellState::OutOfLimits, CellState::Unreachable};
  // the contact most colliding cells of the span name
  std::map<std::string, int> contacts;
  for (int i = first; i <= last; ++i)
    for (int j = 0; j < map.rotationCount(); ++j)
      if (!map.at(i, j).contact.empty()) ++contacts[map.at(i, j).contact];
  std::string contact;
  int most = 0;
  for (const auto& [name, count] : contacts)
    if (count > most) {
      most = count;
      contact = name;
    }
  const std::string touching = contact.empty() ? std::string() : " (most often " + contact + ")";
  for (CellState s : order)
    if (counts[static_cast<int>(s)] == total) {
      o << std::string(toString(s)) << " at every rotation" << (s == CellState::Colliding ? touching : std::string());
      return o.str();
    }
  o << "no usable rotation:";
  bool first_ = true;
  for (CellState s : order) {
    const int c = counts[static_cast<int>(s)];
    if (c == 0) continue;
    const int pct = (100 * c + total / 2) / total;
    o << (first_ ? " " : ", ") << (pct == 0 ? std::string("<1") : std::to_string(pct)) << " % " << toString(s) << (s == CellState::Colliding ? touching : std::string());
    first_ = false;
  }
  return o.str();
}

struct Layer {
  std::vector<double> vReg, v;         // best cost arriving regularly; best (regular or split here)
  std::vector<int> regParent, parent;  // regParent: node at i-1, or kRunStart; parent: the same, or
                                       // -2 - m: a split here from node m (which arrived regularly)
  int breakFrom = -1;                  // nothing at i follows from i-1: the piece ended at this node of i-1
};

/// The DP over points first..last (each with a usable cell); appends pieces and break gaps.
void optimiseRun(const WeldPath& path, const RotationMap& map, const Nodes& nodes, const JointTable& joints,
                 const OptimiserSettings& settings, const std::optional<kinematics::JointVector>& near, int first,
                 int last, WeldSolution& out) {
  const int R = map.rotationCount();
  const int perPoint = R * kBranches;
  const double rotationStep = R > 1 ? std::abs(map.rotations[1] - map.rotations[0]) : 2.0 * units::kPi;
  const bool cyclic = R > 1 && std::abs(map.rotations.back() + rotationStep - map.rotations.front() - 2.0 * units::kPi) < 1e-6;
  const auto idx = [](int node) { return static_cast<std::size_t>(node); };
  std::vector<Layer> layers(static_cast<std::size_t>(last - first + 1));
  for (int i = first; i <= last; ++i) {
    Layer& L = layers[static_cast<std::size_t>(i - first)];
    L.vReg.assign(idx(perPoint), kInf);
    L.regParent.assign(idx(perPoint), kRunStart);
    const Layer* P = i > first ? &layers[static_cast<std::size_t>(i - 1 - first)] : nullptr;
    const double ds_mm = P ? 1e3 * (path.points[static_cast<std::size_t>(i)].station.arcLength -
                                    path.points[static_cast<std::size_t>(i - 1)].station.arcLength)
                           : 0.0;
    const double maxStep = settings.maxJointStepPerMm * std::max(ds_mm, 1e-6);
    const int window = std::min(R / 2, static_cast<int>(std::ceil(2.0 * maxStep / rotationStep)) + 1);
    bool reached = false;
    for (int node = 0; node < perPoint && P; ++node) {
      const MapSolution* s = nodes.get(i, node);
      if (!s) continue;
      const int j = node / kBranches, b = node % kBranches;
      double best = kInf;
      int bestParent = kRunStart;
      for (int dj = -window; dj <= window; ++dj) {
        int jp = j + dj;
        if (cyclic) jp = (jp % R + R) % R;
        else if (jp < 0 || jp >= R) continue;
        const int pnode = jp * kBranches + b;
        const double pv = P->v[idx(pnode)];
        if (!std::isfinite(pv)) continue;
        const double motion = joints.stepCost(nodes.get(i - 1, pnode)->q, s->q, maxStep);
        if (!std::isfinite(motion)) continue;
        // a hair per column moved: of equal joint motions the steadier rotation
        const double cost = pv + motion + 1e-9 * std::abs(dj);
        if (cost < best) {
          best = cost;
          bestParent = pnode;
        }
      }
      if (std::isfinite(best)) {
        L.vReg[idx(node)] = best + joints.penalty(s->q, settings);
        L.regParent[idx(node)] = bestParent;
        reached = true;
      }
    }
    if (!reached) {  // the run's first point, or nothing here follows from i-1: a new piece starts
      double base = 0.0;
      if (P) {
        const auto it = std::min_element(P->v.begin(), P->v.end());
        L.breakFrom = static_cast<int>(it - P->v.begin());
        base = *it + kSplitCost;
      }
      for (int node = 0; node < perPoint; ++node)
        if (const MapSolution* s = nodes.get(i, node)) {
          const double nearCost = near && out.pieces.empty() && !P ? kNearWeight * kinematics::jointDistance(s->q, *near) : 0.0;
          L.vReg[idx(node)] = base + joints.penalty(s->q, settings) + nearCost;
        }
    }
    // A split at this point: the piece arriving here ends, a new one leaves in any configuration.
    L.v = L.vReg;
    L.parent = L.regParent;
    if (!P || !reached) continue;
    const auto bestIt = std::min_element(L.vReg.begin(), L.vReg.end());
    const int bestNode = static_cast<int>(bestIt - L.vReg.begin());
    for (int node = 0; node < perPoint; ++node) {
      const MapSolution* s = nodes.get(i, node);
      if (!s || node == bestNode) continue;
      const double viaSplit = *bestIt + kSplitCost + joints.penalty(s->q, settings);
      if (viaSplit < L.v[idx(node)]) {
        L.v[idx(node)] = viaSplit;
        L.parent[idx(node)] = -2 - bestNode;
      }
    }
  }

  // Backtrack from the best node of the last point into pieces (in reverse).
  std::vector<WeldPiece> pieces;
  WeldPiece cur;
  const Layer& end = layers.back();
  const auto endIt = std::min_element(end.v.begin(), end.v.end());
  int node = static_cast<int>(endIt - end.v.begin());
  bool regularOnly = false;  // after a split, the split's source node arrived regularly
  std::vector<std::pair<int, int>> breaks;
  int i = last;
  cur.last = last;
  const auto push = [&](int point, int n) {
    cur.rotationIndex.push_back(n / kBranches);
    cur.q.push_back(nodes.get(point, n)->q);
    cur.configuration = nodes.get(point, n)->configuration;
  };
  const auto close = [&](int firstPoint) {
    cur.first = firstPoint;
    std::reverse(cur.rotationIndex.begin(), cur.rotationIndex.end());
    std::reverse(cur.q.begin(), cur.q.end());
    pieces.push_back(std::move(cur));
    cur = WeldPiece{};
  };
  for (;;) {
    const Layer& L = layers[static_cast<std::size_t>(i - first)];
    push(i, node);
    const int parent = regularOnly ? L.regParent[idx(node)] : L.parent[idx(node)];
    regularOnly = false;
    if (parent <= -2) {  // split here: this piece starts at i; the previous one ends at i too
      close(i);
      cur.last = i;
      node = -2 - parent;
      regularOnly = true;
      continue;
    }
    if (parent == kRunStart) {
      close(i);
      if (i == first) break;
      breaks.emplace_back(i - 1, i);
      node = L.breakFrom;
      --i;
      cur.last = i;
      continue;
    }
    node = parent;
    --i;
  }
  std::reverse(pieces.begin(), pieces.end());
  for (auto& p : pieces) p.cost = detail::pieceCost(p, joints, settings);
  for (auto& p : pieces) out.pieces.push_back(std::move(p));
  for (auto it = breaks.rbegin(); it != breaks.rend(); ++it) {
    UnweldedSpan g;
    g.first = it->first;
    g.last = it->second;
    g.sFrom = path.points[static_cast<std::size_t>(g.first)].station.arcLength;
    g.sTo = path.points[static_cast<std::size_t>(g.last)].station.arcLength;
    g.reason = "no joint path within " + std::to_string(units::radToDeg(settings.maxJointStepPerMm)).substr(0, 4) +
               " deg/mm joins these points in one arm configuration";
    out.gaps.push_back(std::move(g));
  }
}

}  // namespace

WeldSolution optimiseRotation(const kinematics::RobotModel& robot, const WeldPath& path, const RotationMap& map,
                              const OptimiserSettings& settings, const std::optional<kinematics::JointVector>& near) {
  WeldSolution out;
  const int n = map.pointCount;
  if (n == 0 || map.rotationCount() == 0 || static_cast<int>(path.points.size()) != n) {
    out.message = "not welded: no path points or rotations";
    return out;
  }
  const Nodes nodes = indexNodes(map);
  const JointTable joints(robot, settings);
  const auto usable = [&](int i) {
    for (int node = 0; node < map.rotationCount() * kBranches; ++node)
      if (nodes.get(i, node)) return true;
    return false;
  };
  for (int i = 0; i < n;) {
    if (!usable(i)) {
      int j = i;
      while (j + 1 < n && !usable(j + 1)) ++j;
      UnweldedSpan g;
      g.first = i;
      g.last = j;
      g.sFrom = path.points[static_cast<std::size_t>(i)].station.arcLength;
      g.sTo = path.points[static_cast<std::size_t>(j)].station.arcLength;
      g.reason = gapReason(map, i, j);
      out.gaps.push_back(std::move(g));
      i = j + 1;
      continue;
    }
    int j = i;
    while (j + 1 < n && usable(j + 1)) ++j;
    optimiseRun(path, map, nodes, joints, settings, near, i, j, out);
    i = j + 1;
  }
  std::sort(out.gaps.begin(), out.gaps.end(), [](const UnweldedSpan& a, const UnweldedSpan& b) { return a.first < b.first; });
  // Whole turns of axes 4 and 6 (the optimiser worked on their shortest steps).
  for (auto it = out.pieces.begin(); it != out.pieces.end();) {
    if (unwrapPiece(*it, joints, it == out.pieces.begin() ? near : std::optional<kinematics::JointVector>{})) {
      ++it;
      continue;
    }
    UnweldedSpan g;
    g.first = it->first;
    g.last = it->last;
    g.sFrom = path.points[static_cast<std::size_t>(g.first)].station.arcLength;
    g.sTo = path.points[static_cast<std::size_t>(g.last)].station.arcLength;
    g.reason = "the wrist would turn beyond its axis limits along this span";
    out.gaps.push_back(std::move(g));
    it = out.pieces.erase(it);
  }
  std::ostringstream m;
  if (out.whole(n)) {
    m << "welded whole";
  } else if (out.pieces.empty()) {
    m << "not welded: " << (out.gaps.empty() ? "no usable rotation" : out.gaps.front().reason);
  } else {
    m << out.pieces.size() << " piece" << (out.pieces.size() > 1 ? "s" : "");
    for (std::size_t k = 1; k < out.pieces.size(); ++k)
      m << (k == 1 ? ", arc off at s = " : ", ") << units::fixedText(units::mToMm(path.points[static_cast<std::size_t>(out.pieces[k].first)].station.arcLength), 1) << " mm";
    if (out.pieces.size() > 1) m << " (retract, re-orient, re-approach)";
    for (const auto& g : out.gaps) m << "; not welded " << units::fixedText(units::mToMm(g.sFrom), 1) << ".." << units::fixedText(units::mToMm(g.sTo), 1) << " mm: " << g.reason;
  }
  out.message = m.str();
  return out;
}

namespace {

/// Checks every unchecked solution of point i; those that collide leave their cell.
void checkRow(RotationMap& map, int i, const ReachContext& context) {
  for (int j = 0; j < map.rotationCount(); ++j) detail::checkCell(map.at(i, j), context);
}

}  // namespace

WeldSolution optimiseRotationLazy(const kinematics::RobotModel& robot, const WeldPath& path, RotationMap& map,
                                  const ReachContext& context, const OptimiserSettings& settings,
                                  const std::optional<kinematics::JointVector>& near) {
  for (;;) {
    WeldSolution sol = optimiseRotation(robot, path, map, settings, near);
    if (!context.collisionFree) return sol;
    bool changed = false;
    for (const auto& piece : sol.pieces)
      for (int i = piece.first; i <= piece.last; ++i) {
        const auto k = static_cast<std::size_t>(i - piece.first);
        MapCell& cell = map.at(i, piece.rotationIndex[k]);
        for (auto& s : cell.solutions) {
          if (s.collisionChecked || !(s.configuration == piece.configuration)) continue;
          s.collisionChecked = true;
          if (context.collisionFree(s.q)) continue;
          s.collisionChecked = false;  // checkRow removes it with the rest of the row's
          checkRow(map, i, context);
          changed = true;
          break;
        }
      }
    if (!changed) return sol;
  }
}

}  // namespace weldcell::weld
