// Queries of CollisionWorld: the planner's inner loop (update, early outs, FCL narrow phase),
// distances, and the sampled allowed-collision matrix.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "collision/CollisionWorld.hpp"
#include "collision/detail/CollisionWorldImpl.hpp"
#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::collision {

namespace {

/// Squared distance from a point to an axis-aligned box (0 inside).
double squaredDistance(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (box.min() - p).cwiseMax(Eigen::Vector3d::Zero()).cwiseMax(p - box.max());
  return d.squaredNorm();
}

bool spheresOverlap(const detail::Body& a, const detail::Body& b) {
  const double r = a.sphereRadius + b.sphereRadius;
  return (a.sphereCenterWorld - b.sphereCenterWorld).squaredNorm() <= r * r;
}

bool sphereTouchesBox(const detail::Body& robotBody, const detail::Body& envBody) {
  return squaredDistance(envBody.aabbWorld, robotBody.sphereCenterWorld) <= robotBody.sphereRadius * robotBody.sphereRadius;
}

/// Separating-axis test of the bodies' oriented boxes (Gottschalk et al.; Ericson, RTCD 4.4.1):
/// false only when they are apart, so a pair it rejects cannot touch.
bool orientedBoxesOverlap(const detail::Body& a, const detail::Body& b) {
  const auto& Ta = a.object->getTransform();
  const auto& Tb = b.object->getTransform();
  const Eigen::Matrix3d Ra = Ta.linear();
  const Eigen::Matrix3d R = Ra.transpose() * Tb.linear();  // b's axes in a's frame
  const Eigen::Vector3d t = Ra.transpose() * (Tb * b.boxCenterLocal - Ta * a.boxCenterLocal);
  const Eigen::Matrix3d AbsR = R.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d& ea = a.boxHalf;
  const Eigen::Vector3d& eb = b.boxHalf;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ea[i] + AbsR.row(i).dot(eb)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > AbsR.col(j).dot(ea) + eb[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * AbsR(i2, j) + ea[i2] * AbsR(i1, j);
      const double rb = eb[j1] * AbsR(i, j2) + eb[j2] * AbsR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

}  // namespace

void CollisionWorld::Impl::update(const JointVector& q) const {
  frames.evaluate(q, linkFrames);
  for (const auto& b : robotBodies) {
    const kinematics::Frame& L = linkFrames[static_cast<std::size_t>(b.link)];
    Eigen::Matrix3d R;
    R.noalias() = L.R.lazyProduct(b.T_link_body.linear());
    Eigen::Vector3d p = L.p;
    p.noalias() += L.R.lazyProduct(b.T_link_body.translation());
    b.object->setTransform(R, p);
    Eigen::Vector3d c = p;
    c.noalias() += R.lazyProduct(b.sphereCenterLocal);
    const_cast<detail::Body&>(b).sphereCenterWorld = c;
  }
}

bool CollisionWorld::Impl::collideBodies(const detail::Body& a, const detail::Body& b) const {
  ++stats.narrowPhase;
  result.clear();
  return fcl::collide(a.object.get(), b.object.get(), request, result) > 0;
}

bool CollisionWorld::Impl::collideEnv(std::size_t k) const {
  const auto& [r, e] = envPairs[k];
  const auto& rb = robotBodies[static_cast<std::size_t>(r)];
  const auto& eb = env[static_cast<std::size_t>(e)];
  if (!sphereTouchesBox(rb, eb) || !orientedBoxesOverlap(rb, eb)) {
    ++stats.pairsCulled;
    return false;
  }
  return collideBodies(rb, eb);
}

bool CollisionWorld::Impl::collideSelf(std::size_t k) const {
  const auto& [i, j] = selfPairs[k];
  const auto& a = robotBodies[static_cast<std::size_t>(i)];
  const auto& b = robotBodies[static_cast<std::size_t>(j)];
  if (!spheresOverlap(a, b) || !orientedBoxesOverlap(a, b)) {
    ++stats.pairsCulled;
    return false;
  }
  return collideBodies(a, b);
}

CollisionPair CollisionWorld::Impl::pairName(int robotBody, int other, bool self) const {
  const auto& a = robotBodies[static_cast<std::size_t>(robotBody)];
  const auto& b = self ? robotBodies[static_cast<std::size_t>(other)] : env[static_cast<std::size_t>(other)];
  return {a.name, b.name, self};
}

namespace {

/// The first k in [0, n) with hit(k), tried from `last` on and then wrapping round (no modulo
/// per pair: the loop is the inner loop of every check); `last` becomes the hit.
template <class Hit>
std::optional<std::size_t> firstHit(std::size_t n, std::size_t& last, Hit&& hit) {
  for (std::size_t k = last; k < n; ++k)
    if (hit(k)) return last = k;
  for (std::size_t k = 0; k < std::min(last, n); ++k)
    if (hit(k)) return last = k;
  return std::nullopt;
}

}  // namespace

std::optional<CollisionPair> CollisionWorld::firstCollision(const JointVector& q) const {
  auto& I = *impl_;
  ++I.stats.stateChecks;
  I.update(q);
  // The pair that collided last time is tried first: neighbouring states tend to share it.
  if (const auto k = firstHit(I.envPairs.size(), I.lastEnvHit, [&I](std::size_t p) { return I.collideEnv(p); }))
    return I.pairName(I.envPairs[*k].first, I.envPairs[*k].second, false);
  if (const auto k = firstHit(I.selfPairs.size(), I.lastSelfHit, [&I](std::size_t p) { return I.collideSelf(p); }))
    return I.pairName(I.selfPairs[*k].first, I.selfPairs[*k].second, true);
  return std::nullopt;
}

bool CollisionWorld::isValid(const JointVector& q) const {
  if (!impl_->robot->withinLimits(q)) return false;
  return !firstCollision(q).has_value();
}

std::vector<CollisionPair> CollisionWorld::allCollisions(const JointVector& q) const {
  auto& I = *impl_;
  I.update(q);
  std::vector<CollisionPair> out;
  for (std::size_t k = 0; k < I.envPairs.size(); ++k)
    if (I.collideEnv(k)) out.push_back(I.pairName(I.envPairs[k].first, I.envPairs[k].second, false));
  for (std::size_t k = 0; k < I.selfPairs.size(); ++k)
    if (I.collideSelf(k)) out.push_back(I.pairName(I.selfPairs[k].first, I.selfPairs[k].second, true));
  return out;
}

DistanceReport CollisionWorld::distance(const JointVector& q) const {
  auto& I = *impl_;
  I.update(q);
  DistanceReport best;
  best.distance = std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd req;
  req.enable_nearest_points = true;
  req.enable_signed_distance = true;
  auto consider = [&](const detail::Body& a, const detail::Body& b, double lowerBound, CollisionPair names) {
    if (lowerBound >= best.distance) return;  // bounding volumes already farther than the best
    double d = 0.0;
    Eigen::Vector3d pa = a.sphereCenterWorld, pb = b.sphereCenterWorld;
    if (!I.collideBodies(a, b)) {
      fcl::DistanceResultd res;
      fcl::distance(a.object.get(), b.object.get(), req, res);
      d = std::max(res.min_distance, 0.0);
      pa = res.nearest_points[0];
      pb = res.nearest_points[1];
    }
    if (d < best.distance) best = {d, std::move(names), pa, pb};
  };
  for (const auto& [r, e] : I.envPairs) {
    const auto& a = I.robotBodies[static_cast<std::size_t>(r)];
    const auto& b = I.env[static_cast<std::size_t>(e)];
    const double lb = std::sqrt(squaredDistance(b.aabbWorld, a.sphereCenterWorld)) - a.sphereRadius;
    consider(a, b, lb, I.pairName(r, e, false));
  }
  for (const auto& [i, j] : I.selfPairs) {
    const auto& a = I.robotBodies[static_cast<std::size_t>(i)];
    const auto& b = I.robotBodies[static_cast<std::size_t>(j)];
    const double lb = (a.sphereCenterWorld - b.sphereCenterWorld).norm() - a.sphereRadius - b.sphereRadius;
    consider(a, b, lb, I.pairName(i, j, true));
  }
  return best;
}

namespace {
bool involvesTool(const CollisionPair& p) { return p.first == "tool" || p.second == "tool"; }
}  // namespace

AllowedCollisionMatrix CollisionWorld::computeAllowedCollisions(int samples, std::uint64_t seed) const {
  return sampleAllowedCollisions(AllowedCollisionMatrix{}, samples, seed, false);
}

AllowedCollisionMatrix CollisionWorld::completeAllowedCollisions(const AllowedCollisionMatrix& robotPairs, int samples,
                                                                 std::uint64_t seed) const {
  return sampleAllowedCollisions(robotPairs, samples, seed, true);
}

AllowedCollisionMatrix CollisionWorld::sampleAllowedCollisions(AllowedCollisionMatrix acm, int samples, std::uint64_t seed,
                                                               bool toolPairsOnly) const {
  Impl I = *impl_;  // private copy: the caller's world and its caches stay untouched
  const auto& robot = *I.robot;
  if (!toolPairsOnly) {
    acm.samples = samples;
    acm.seed = seed;
  }
  // Adjacent: a link and its nearest ancestor that has collision geometry; the tool and its link.
  std::vector<bool> hasGeometry(robot.links.size(), false);
  for (const auto& b : I.robotBodies)
    if (b.name != "tool") hasGeometry[static_cast<std::size_t>(b.link)] = true;
  std::vector<int> parentOf(robot.links.size(), -1);
  for (const auto& j : robot.joints) parentOf[static_cast<std::size_t>(j.childLink)] = j.parentLink;
  auto geometricAncestor = [&](int link) {
    int p = parentOf[static_cast<std::size_t>(link)];
    while (p >= 0 && !hasGeometry[static_cast<std::size_t>(p)]) p = parentOf[static_cast<std::size_t>(p)];
    return p;
  };
  for (std::size_t l = 0; l < robot.links.size() && !toolPairsOnly; ++l) {
    if (!hasGeometry[l]) continue;
    const int p = geometricAncestor(static_cast<int>(l));
    if (p >= 0)
      acm.allow(robot.links[l].name, robot.links[static_cast<std::size_t>(p)].name, AllowedCollisionMatrix::Reason::Adjacent);
  }
  const bool hasTool =
      std::any_of(I.robotBodies.begin(), I.robotBodies.end(), [](const auto& b) { return b.name == "tool"; });
  if (hasTool && robot.tipLink >= 0) {
    const int tip = robot.tipLink;
    const int l = hasGeometry[static_cast<std::size_t>(tip)] ? tip : geometricAncestor(tip);
    if (l >= 0) acm.allow("tool", robot.links[static_cast<std::size_t>(l)].name, AllowedCollisionMatrix::Reason::Adjacent);
  }
  // Sampled: count contacts of every remaining robot pair over random configurations.
  I.acm = acm;
  I.env.clear();
  I.objects.clear();
  I.rebuildPairs();
  const std::size_t np = I.selfPairs.size();
  std::vector<int> hits(np, 0);
  std::vector<std::size_t> sampled;
  for (std::size_t k = 0; k < np; ++k)
    if (!toolPairsOnly || involvesTool(I.pairName(I.selfPairs[k].first, I.selfPairs[k].second, true))) sampled.push_back(k);
  std::mt19937_64 rng(seed);
  const JointVector lo = robot.lowerLimits(), hi = robot.upperLimits();
  JointVector q(robot.dof());
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < q.size(); ++i) {
      const double a = std::max(lo[i], -4.0 * units::kPi), b = std::min(hi[i], 4.0 * units::kPi);
      q[i] = std::uniform_real_distribution<double>(a, b)(rng);
    }
    I.update(q);
    for (std::size_t k : sampled)
      if (I.collideSelf(k)) ++hits[k];
  }
  // A name pair may consist of several body pairs: "never" needs every one never to touch,
  // "always" one that touches in every sample.
  std::map<std::pair<std::string, std::string>, int> maxHits;
  for (std::size_t k = 0; k < np; ++k) {
    const auto names = I.pairName(I.selfPairs[k].first, I.selfPairs[k].second, true);
    if (toolPairsOnly && !involvesTool(names)) continue;  // decided by the stored matrix: checked
    const auto key = std::minmax(names.first, names.second);
    int& m = maxHits[{key.first, key.second}];
    m = std::max(m, hits[k]);
  }
  for (const auto& [names, m] : maxHits) {
    if (samples > 0 && m == 0) acm.allow(names.first, names.second, AllowedCollisionMatrix::Reason::Never);
    else if (samples > 0 && m == samples) acm.allow(names.first, names.second, AllowedCollisionMatrix::Reason::Always);
  }
  return acm;
}

}  // namespace weldcell::collision
