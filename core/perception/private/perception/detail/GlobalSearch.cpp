#include "perception/detail/GlobalSearch.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "common/Units.hpp"
#include "perception/Preprocess.hpp"
#include "perception/detail/Icp.hpp"
#include "perception/detail/KdTree.hpp"

namespace weldcell::perception::detail {
namespace {

std::vector<Eigen::Vector3f> pick(const std::vector<Eigen::Vector3f>& pts, std::size_t n, std::uint64_t seed) {
  if (pts.size() <= n) return pts;
  std::vector<Eigen::Vector3f> out = pts;
  std::mt19937_64 rng(seed);
  std::shuffle(out.begin(), out.end(), rng);
  out.resize(n);
  return out;
}

struct Candidate {
  geometry::Pose T = geometry::Pose::Identity();
  Score score;
};

constexpr double kSameBasinAngle = units::degToRad(1.5);  ///< [rad]

/// The coarse ICP runs accept neighbours up to three times as far as the nearest, and may find
/// none for a point whose nearest lies beyond a third of the correspondence distance (a coarse
/// alignment from a wrong yaw needs no exact ones, and far queries get much cheaper); the answer
/// moves by < 0.01 mm, and the demo cell's sweeps fail in nearly the same cases as with exact
/// neighbours.
constexpr float kCoarseApproximation = 2.0f;

/// The coarse ICP runs: every hypothesis this many iterations, then the best third (of those not
/// yet settled) up to kCoarseIterations: about half the coarse iterations of running all to the
/// limit, with the same pose.
constexpr int kCoarseFirstIterations = 8;
constexpr int kCoarseIterations = 25;

bool better(const Score& a, const Score& b) { return a.truncatedCost < b.truncatedCost; }

/// Two poses in one basin: closer than `scale` coarse voxels and `scale` x kSameBasinAngle.
bool sameBasin(const geometry::Pose& a, const geometry::Pose& b, double coarseVoxel, double scale) {
  const auto e = geometry::poseError(a, b);
  return e.translation < scale * coarseVoxel && e.rotation < scale * kSameBasinAngle;
}

/// Drops the candidates tilted further than maxTilt from upright, unless none would be left
/// (then the caller's inlier check decides). The order is kept.
void dropTilted(std::vector<Candidate>& cands, const Eigen::Matrix3d& upright, double maxTilt) {
  if (maxTilt >= units::kPi) return;
  std::vector<Candidate> kept;
  for (const Candidate& c : cands)
    if (tiltFromUpright(c.T, upright) <= maxTilt) kept.push_back(c);
  if (!kept.empty()) cands = std::move(kept);
}

}  // namespace

double tiltFromUpright(const geometry::Pose& T_model_scene, const Eigen::Matrix3d& uprightRotation) {
  const Eigen::Matrix3d R = T_model_scene.linear().transpose();  // the part's rotation in the scene
  const Eigen::Vector3d up = R * uprightRotation.transpose() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(up.z() / up.norm(), -1.0, 1.0));
}

Result<GlobalSearchResult> globalSearch(const PointCloud& scene, const PointCloud& refineScene,
                                        const PreparedModel& prepared, const GlobalSearchOptions& o,
                                        const Progress& progress) {
  if (o.yawHypotheses < 1) return Error::invalid("global search: at least one yaw hypothesis is needed");
  const PointCloud& model = prepared.cloud;
  const KdTree& fineTree = prepared.tree;
  const PointCloud& coarseModel = prepared.coarse;
  const KdTree& coarseTree = prepared.coarseTree;
  const double coarseVoxel = prepared.coarseVoxel;
  const PointCloud coarseScene = voxelGrid(scene, coarseVoxel);
  // Two sets of hypotheses: driven by the given (DoN-filtered) points, whose edges pin the
  // braces, and by the whole visible surface, which the fixtures' corners do not distract. Both
  // are ranked on the whole surface. On the demo cell either set alone lands in a
  // wrong basin somewhere in the sweep (DoN alone: 23 mm off or turned by 180 deg with the part
  // 200 mm toward the robot or 600 mm up; the surface alone: 10 mm off at -600 mm in x).
  const PointCloud coarseSurface = voxelGrid(refineScene, coarseVoxel);
  const std::vector<Eigen::Vector3f> drivers[2] = {pick(coarseScene.points, o.maxPoints, o.seed),
                                                   pick(coarseSurface.points, o.maxPoints, o.seed + 3)};
  const auto rankSrc = pick(coarseSurface.points, 2 * o.maxPoints, o.seed + 2);
  const Eigen::Vector3d cs = coarseScene.centroid();
  const Eigen::Vector3d cm = coarseModel.centroid();
  const double modelRadius = 0.5 * coarseModel.bounds().diagonal().norm();

  const auto yaws = static_cast<std::size_t>(o.yawHypotheses);
  std::vector<Candidate> cands(2 * yaws);
  IcpOptions icpO;
  icpO.maxIterations = kCoarseFirstIterations;
  icpO.maxDistance = std::max(4.0 * coarseVoxel, 0.5 * modelRadius);
  icpO.minDistance = 2.0 * coarseVoxel;
  icpO.epsilon = 1e-5;
  icpO.approximation = kCoarseApproximation;
  std::vector<IcpOutcome> first(cands.size());
  tbb::parallel_for(std::size_t{0}, cands.size(), [&](std::size_t k) {
    if (progress.cancelled()) return;
    const double yaw = 2.0 * units::kPi * static_cast<double>(k % yaws) / static_cast<double>(yaws);
    geometry::Pose T_scene_model = geometry::Pose::Identity();
    T_scene_model.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * o.uprightRotation;
    T_scene_model.translation() = cs - T_scene_model.linear() * cm;
    first[k] = icp(drivers[k / yaws], coarseModel, coarseTree, T_scene_model.inverse(), icpO, progress);
    cands[k].T = first[k].T_target_source;
    cands[k].score = score(rankSrc, coarseTree, cands[k].T, 1.5 * coarseVoxel);
  });
  // The best third of the hypotheses still moving go on from where they stopped.
  std::vector<std::size_t> order(cands.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return better(cands[a].score, cands[b].score); });
  order.resize((order.size() + 2) / 3);
  tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t i) {
    const std::size_t k = order[i];
    if (progress.cancelled() || first[k].iterations < kCoarseFirstIterations) return;  // settled
    IcpOptions more = icpO;
    more.maxIterations = kCoarseIterations - kCoarseFirstIterations;
    more.maxDistance = first[k].distance;
    cands[k].T = icp(drivers[k / yaws], coarseModel, coarseTree, cands[k].T, more, progress).T_target_source;
    cands[k].score = score(rankSrc, coarseTree, cands[k].T, 1.5 * coarseVoxel);
  });
  if (progress.cancelled()) return Error::cancelled("global search: cancelled by the user");
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return better(a.score, b.score); });
  // A coarse ICP from a yaw far off can turn the part over (the chord's cylinder fits either
  // way up); such a pose may even score best on the coarse copy (in the demo-cell sweep: turned
  // by 180 deg about a horizontal axis, braces down into the bench).
  dropTilted(cands, o.uprightRotation, o.maxTilt);

  // Neighbouring yaw hypotheses often slide into the same basin; refining copies of one
  // (possibly wrong) pose wastes the refinement. Keep the best of each basin only (the demo
  // cell with the part 200 mm toward the robot had its right basin behind four copies of a
  // pose 23 mm / 2.3 deg off).
  std::vector<Candidate> distinct;
  for (const Candidate& c : cands) {
    const bool seen = std::any_of(distinct.begin(), distinct.end(),
                                  [&](const Candidate& d) { return sameBasin(c.T, d.T, coarseVoxel, 1.0); });
    if (!seen) distinct.push_back(c);
  }
  cands = std::move(distinct);

  // Refine the best few at full model resolution and keep the best.
  const auto fineSrc = pick(refineScene.points, 4 * o.maxPoints, o.seed + 1);
  const double fineInlier = std::max(0.004, 0.75 * coarseVoxel);
  IcpOptions fineO;
  fineO.maxIterations = 15;
  fineO.maxDistance = 3.0 * coarseVoxel;
  fineO.minDistance = fineInlier;
  fineO.epsilon = 1e-5;
  const std::size_t keep = std::min<std::size_t>(cands.size(), static_cast<std::size_t>(std::max(1, o.keep)));
  std::vector<Candidate> fine(keep);
  tbb::parallel_for(std::size_t{0}, keep, [&](std::size_t k) {
    const auto out = icp(fineSrc, model, fineTree, cands[k].T, fineO, progress);
    fine[k].T = out.T_target_source;
    fine[k].score = score(fineSrc, fineTree, out.T_target_source, fineInlier);
  });
  std::sort(fine.begin(), fine.end(), [](const Candidate& a, const Candidate& b) { return better(a.score, b.score); });
  dropTilted(fine, o.uprightRotation, o.maxTilt);
  // Refinement often pulls two coarse basins into one pose; and a pose clearly worse than the
  // best would only cost the caller a full ICP to the iteration limit.
  GlobalSearchResult r;
  for (const Candidate& c : fine) {
    if (c.score.truncatedCost > o.ambiguity * fine.front().score.truncatedCost) break;
    const bool seen = std::any_of(r.T_model_scene.begin(), r.T_model_scene.end(),
                                  [&](const geometry::Pose& T) { return sameBasin(c.T, T, coarseVoxel, 0.25); });
    if (!seen) r.T_model_scene.push_back(c.T);
  }
  r.inlierRatio = fine.front().score.inlierRatio;
  r.hypotheses = o.yawHypotheses;
  return r;
}

geometry::Pose halfTurnStart(const Eigen::Matrix3d& uprightRotation, const geometry::Pose& T_model_scene) {
  geometry::Pose T_scene_model = T_model_scene.inverse();
  // The yaw of the part's rotation from upright: the twist about the vertical of its swing-twist
  // decomposition (exact for an upright pose, the nearest yaw for a tilted one).
  const Eigen::Quaterniond q(T_scene_model.linear() * uprightRotation.transpose());
  const double yaw = 2.0 * std::atan2(q.z(), q.w());
  T_scene_model.linear() = Eigen::AngleAxisd(yaw + units::kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix() * uprightRotation;
  return T_scene_model.inverse();  // the origin stays
}

std::vector<geometry::Pose> shiftStarts(const geometry::Pose& T_model_scene, double step) {
  std::vector<geometry::Pose> starts;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double a : {-step, step}) {
      geometry::Pose shift = geometry::Pose::Identity();  // in the scene frame
      shift.translation()[axis] = a;
      starts.push_back(T_model_scene * shift.inverse());  // T_model_scene' = (shift * T_scene_model)^-1
    }
  }
  return starts;
}

std::vector<geometry::Pose> chordTurnStarts(const PreparedModel& model, const Eigen::Matrix3d& uprightRotation,
                                            const geometry::Pose& T_model_scene, double angle) {
  const PointCloud& m = model.coarse;
  if (m.size() < 3) return {};
  const Eigen::Vector3d& c = model.coarseCentroid;
  const Eigen::Vector3d& axis = model.longAxis;
  const Eigen::Vector3d up = uprightRotation.transpose() * Eigen::Vector3d::UnitZ();  // world up, part frame
  double height = 0.0;
  for (const auto& p : m.points) height = std::max(height, (p.cast<double>() - c).dot(up));
  const Eigen::Vector3d top = c + height * up;
  std::vector<geometry::Pose> starts;
  for (const double a : {-angle, angle}) {
    geometry::Pose turn = geometry::Pose::Identity();  // about `axis` through `top` (part frame)
    turn.linear() = Eigen::AngleAxisd(a, axis).toRotationMatrix();
    turn.translation() = top - turn.linear() * top;
    starts.push_back(turn.inverse() * T_model_scene);  // T_model_scene' = (T_scene_model * turn)^-1
  }
  return starts;
}

}  // namespace weldcell::perception::detail
