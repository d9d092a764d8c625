#include "perception/Registration.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "common/Diagnostics.hpp"
#include "perception/PclIcp.hpp"
#include "perception/detail/GlobalSearch.hpp"
#include "perception/detail/Icp.hpp"
#include "perception/detail/KdTree.hpp"
#include "perception/detail/PreparedModel.hpp"

namespace weldcell::perception {

std::string toString(RegistrationMethod m) {
  switch (m) {
    case RegistrationMethod::Icp: return "icp";
    case RegistrationMethod::IcpPlane: return "icp-plane";
    case RegistrationMethod::GlobalIcp: return "global-icp";
  }
  return "?";
}

std::optional<RegistrationMethod> registrationMethodFromString(const std::string& s) {
  if (s == "icp") return RegistrationMethod::Icp;
  if (s == "icp-plane") return RegistrationMethod::IcpPlane;
  if (s == "global-icp") return RegistrationMethod::GlobalIcp;
  return std::nullopt;
}

namespace {

constexpr double kChordTurn = 2.0 * M_PI / 180.0;  ///< [rad] see chordTurnStarts
/// The final ICP's starts run this many iterations before the clearly worse are dropped, and
/// go on only within this factor of the best truncated cost.
constexpr int kFinalFirstIterations = 10;
constexpr double kFinalAmbiguity = 1.5;
/// A found part reaching this far beyond the crop box is reported in the message [m].
constexpr double kCropReachTolerance = 0.02;

std::string mm(double m) {
  std::ostringstream s;
  s.precision(4);
  s << m * 1000.0 << " mm";
  return s.str();
}

std::vector<Eigen::Vector3f> subsample(const std::vector<Eigen::Vector3f>& pts, std::size_t maxCount, std::uint64_t seed) {
  if (maxCount == 0 || pts.size() <= maxCount) return pts;
  std::vector<std::size_t> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < maxCount; ++i) {  // partial Fisher-Yates
    std::uniform_int_distribution<std::size_t> d(i, idx.size() - 1);
    std::swap(idx[i], idx[d(rng)]);
  }
  idx.resize(maxCount);
  std::sort(idx.begin(), idx.end());
  std::vector<Eigen::Vector3f> out;
  out.reserve(maxCount);
  for (auto i : idx) out.push_back(pts[i]);
  return out;
}

}  // namespace

namespace {

struct Prepared {
  PointCloud voxels;    ///< merged, cropped, voxel-filtered
  PointCloud filtered;  ///< the same after DoN (== voxels without DoN)
};

Result<Prepared> prepare(const std::vector<PointCloud>& scenes, const RegistrationSettings& s, const Progress& progress) {

  if (scenes.empty()) return Error::invalid("registration: no scene cloud given");
  if (s.crop && s.crop->box.isEmpty()) return Error::invalid("registration: the crop box is empty (min > max)");
  PointCloud merged;
  std::size_t before = 0;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const PointCloud& in = scenes[k];
    if (in.empty()) return Error::invalid("registration: scene cloud " + std::to_string(k + 1) + " is empty");
    std::vector<std::size_t> keep;
    keep.reserve(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
      if (in.points[i].allFinite()) keep.push_back(i);
    if (keep.empty())
      return Error::invalid("registration: scene cloud " + std::to_string(k + 1) + " has no finite point (all " +
                            std::to_string(in.size()) + " are NaN)");
    before += keep.size();
    PointCloud c;
    c.points.reserve(keep.size());
    for (auto i : keep) c.points.push_back(in.points[i]);
    if (s.crop) c = cropBox(c, *s.crop);  // crop first: the merged cloud stays small
    merged.append(c);
  }
  merged.frame = scenes.front().frame;
  if (s.crop && merged.empty()) {
    std::ostringstream m;
    m << "registration: the crop box [" << s.crop->box.min().transpose() << "] .. [" << s.crop->box.max().transpose()
      << "] m (work frame) leaves no point of the " << before << " scene points";
    return Error::invalid(m.str());
  }
  if (progress.cancelled()) return Error::cancelled("registration: cancelled by the user");
  Prepared out;
  out.voxels = s.voxel > 0.0 ? voxelGrid(merged, s.voxel) : merged;
  const PointCloud& voxels = out.voxels;
  out.filtered = out.voxels;
  if (s.don) {
    progress.report(0.1, "difference of normals");
    auto don = differenceOfNormals(voxels, merged, *s.don, progress);
    if (!don) return don.error();
    if (don->kept.size() < 30) {
      diagnostics::warning("registration", "DoN kept only " + std::to_string(don->kept.size()) + " of " +
                                               std::to_string(voxels.size()) +
                                               " points; registering the unfiltered cloud instead");
    } else {
      out.filtered = std::move(don->kept);
    }
  }
  return out;
}

}  // namespace

Result<PointCloud> preprocessScene(const std::vector<PointCloud>& scenes, const RegistrationSettings& s,
                                   const Progress& progress) {
  auto p = prepare(scenes, s, progress);
  if (!p) return p.error();
  return std::move(p->filtered);
}


Result<RegistrationModel> prepareModel(const PointCloud& model, const RegistrationSettings& s) {
  return RegistrationModel::prepare(model, s.coarseVoxel, std::max(3.0 * s.voxel, 0.01));
}

Result<RegistrationResult> registerModel(const PointCloud& model, const std::vector<PointCloud>& scenes,
                                         const RegistrationSettings& s, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto prepared = prepareModel(model, s);
  if (!prepared) return prepared.error();
  diagnostics::debug("registration", "model prepared in " +
                                         std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) +
                                         " s (" + std::to_string(model.size()) + " points)");
  auto r = registerModel(*prepared, scenes, s, progress);
  if (r) r->time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();  // with preparing
  return r;
}

Result<RegistrationResult> registerModel(const RegistrationModel& preparedModel, const std::vector<PointCloud>& scenes,
                                         const RegistrationSettings& s, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (s.maxIterations < 1) return Error::invalid("registration: max iterations must be at least 1");
  if (!(s.maxCorrespondenceDistance > 0.0) || !(s.inlierDistance > 0.0))
    return Error::invalid("registration: correspondence and inlier distances must be positive");
  std::optional<RegistrationModel> again;  // prepared at another coarse voxel: prepare for this call
  if (std::abs(preparedModel.coarseVoxel() - s.coarseVoxel) > 1e-9) {
    auto m = prepareModel(preparedModel.cloud(), s);
    if (!m) return m.error();
    again = std::move(*m);
  }
  const detail::PreparedModel& pm = detail::prepared(again ? *again : preparedModel);
  const PointCloud& model = pm.cloud;
  const detail::KdTree& tree = pm.tree;

  const bool global = s.method == RegistrationMethod::GlobalIcp || !s.initialGuess;
  auto prepared = prepare(scenes, s, progress);
  if (!prepared) return prepared.error();
  const PointCloud& scene = prepared->filtered;
  if (scene.size() < 30)
    return Error::invalid("registration: only " + std::to_string(scene.size()) +
                          " scene points remain after preprocessing; at least 30 are needed");

  diagnostics::debug("registration", "preprocessing done at " + std::to_string(elapsed()) + " s: " +
                                         std::to_string(prepared->voxels.size()) + " voxels, " +
                                         std::to_string(scene.size()) + " after DoN");
  RegistrationResult r;
  r.T_scene_model = s.initialGuess.value_or(geometry::Pose::Identity());
  const double modelDiag = model.bounds().diagonal().norm();
  const double sceneDiag = scene.bounds().diagonal().norm();
  if (modelDiag > s.maxModelToSceneExtent * sceneDiag) {
    r.converged = false;
    r.message = "the model (extent " + mm(modelDiag) + ") is much larger than the scene (extent " + mm(sceneDiag) +
                "): the scene shows too little of the workpiece to locate it";
    r.time_s = elapsed();
    return r;
  }

  // The DoN-filtered points drive the global search; the final ICP runs on the filtered or,
  // by default, on the whole cropped cloud (DoN favours edges, where flying pixels live).
  const PointCloud& refineCloud = s.refineOnFiltered ? scene : prepared->voxels;
  const std::vector<Eigen::Vector3f> source = subsample(refineCloud.points, s.maxScenePoints, s.seed);
  r.scenePoints = source.size();

  // T_model_scene is what ICP estimates (scene points onto the complete model surface).
  std::vector<geometry::Pose> starts{r.T_scene_model.inverse()};
  std::string how;
  if (global) {
    progress.report(0.3, "global search");
    detail::GlobalSearchOptions g;
    g.yawHypotheses = s.yawHypotheses;
    g.uprightRotation = s.uprightRotation;
    g.maxTilt = s.maxTilt;
    g.seed = s.seed;
    auto found = detail::globalSearch(scene, refineCloud, pm, g, progress);
    diagnostics::debug("registration", "global search done at " + std::to_string(elapsed()) + " s");
    if (!found) return found.error();
    starts = found->T_model_scene;
    how = "global search (" + std::to_string(found->hypotheses) + " hypotheses, " + std::to_string(starts.size()) +
          " refined) + ";
    if (s.method != RegistrationMethod::Icp) {
      // Two more starts: the best turned about the part's long axis, out of a near basin (see
      // chordTurnStarts). Measured: 11 -> 4 misses in 128 demo-cell sweep registrations.
      const auto more = detail::chordTurnStarts(pm, s.uprightRotation, starts.front(), kChordTurn);
      starts.insert(starts.end(), more.begin(), more.end());
      if (s.maxTilt < M_PI) starts.push_back(detail::halfTurnStart(s.uprightRotation, starts.front()));
    }
  }
  if (progress.cancelled()) return Error::cancelled("registration: cancelled by the user");
  progress.report(0.7, "ICP");
  // The final ICP from each start; the lowest truncated cost at the inlier distance wins.
  struct Refined {
    geometry::Pose T = geometry::Pose::Identity();
    int iterations = 0;
    detail::Score score;
  };
  std::vector<Refined> refined(starts.size());
  if (s.method == RegistrationMethod::Icp) {  // PCL's ICP: one at a time (its own internals)
    for (std::size_t k = 0; k < starts.size(); ++k) {
      PclIcpOptions o;
      o.maxIterations = s.maxIterations;
      o.maxCorrespondenceDistance = s.maxCorrespondenceDistance;
      o.transformationEpsilon = s.transformationEpsilon * s.transformationEpsilon;
      const auto out = pclIcp(source, model.points, starts[k], o);
      refined[k].T = out.T_target_source;
      refined[k].iterations = out.iterations;
      refined[k].score = detail::score(source, tree, refined[k].T, s.inlierDistance);
    }
  } else {
    // Every start runs a few iterations; only those still moving and within kFinalAmbiguity of
    // the best truncated cost go on to the iteration limit (a start left in a near basin would
    // otherwise iterate to it: on the demo-cell sweep many ran all 40; the sweep 0.455 -> 0.42 s).
    std::vector<double> distance(starts.size(), s.maxCorrespondenceDistance);
    const auto run = [&](std::size_t k, const geometry::Pose& from, int iterations) {
      detail::IcpOptions o;
      o.maxIterations = iterations;
      o.maxDistance = distance[k];
      o.minDistance = s.inlierDistance;
      o.epsilon = s.transformationEpsilon;
      o.pointToPlane = true;
      const auto out = detail::icp(source, model, tree, from, o, progress);
      refined[k].T = out.T_target_source;
      refined[k].iterations += out.iterations;
      refined[k].score = detail::score(source, tree, refined[k].T, s.inlierDistance);
      distance[k] = out.distance;
      return out.iterations == iterations;  // still moving
    };
    const int first = starts.size() > 1 ? std::min(s.maxIterations, kFinalFirstIterations) : s.maxIterations;
    std::vector<char> moving(starts.size(), 0);
    tbb::parallel_for(std::size_t{0}, starts.size(), [&](std::size_t k) { moving[k] = run(k, starts[k], first) ? 1 : 0; });
    if (first < s.maxIterations) {
      double bestCost = std::numeric_limits<double>::infinity();
      for (const Refined& x : refined) bestCost = std::min(bestCost, x.score.truncatedCost);
      tbb::parallel_for(std::size_t{0}, starts.size(), [&](std::size_t k) {
        if (moving[k] && refined[k].score.truncatedCost <= kFinalAmbiguity * bestCost)
          run(k, refined[k].T, s.maxIterations - first);
      });
    }
  }
  diagnostics::debug("registration", "final ICP done at " + std::to_string(elapsed()) + " s");
  // Upright poses first (the final ICP may turn a start over, as the coarse one can), then
  // the lowest truncated cost.
  const auto tilted = [&](const Refined& x) {
    return global && s.maxTilt < M_PI && detail::tiltFromUpright(x.T, s.uprightRotation) > s.maxTilt;
  };
  const auto best = std::min_element(refined.begin(), refined.end(), [&](const Refined& a, const Refined& b) {
    const bool ta = tilted(a), tb = tilted(b);
    if (ta != tb) return tb;
    return a.score.truncatedCost < b.score.truncatedCost;
  });
  const geometry::Pose T_model_scene = best->T;
  r.iterations = best->iterations;
  how += s.method == RegistrationMethod::Icp ? "PCL point-to-point ICP" : "point-to-plane ICP";
  if (progress.cancelled()) return Error::cancelled("registration: cancelled by the user");
  const detail::Score& sc = best->score;
  r.T_scene_model = T_model_scene.inverse();
  r.fitness = sc.fitness;
  r.rmse = std::sqrt(sc.fitness);
  r.inlierRatio = sc.inlierRatio;
  // Every start may end tilted (a part cut by the crop leaves a piece that fits turned over):
  // the part rests upright, so such a pose is not passed off as found.
  const bool bestTilted = tilted(*best);
  r.converged = geometry::isFinite(r.T_scene_model) && sc.inlierRatio >= s.minInlierRatio && !bestTilted;
  if (!geometry::isFinite(r.T_scene_model)) {
    r.message = "registration diverged (non-finite transform)";
  } else if (bestTilted) {
    std::ostringstream m;
    m.precision(3);
    m << "the best pose found is tilted by " << detail::tiltFromUpright(best->T, s.uprightRotation) * 180.0 / M_PI
      << " deg from upright (at most " << s.maxTilt * 180.0 / M_PI
      << " deg allowed): the part was not found resting as the virtual one does";
    r.message = m.str();
  } else if (!r.converged) {
    std::ostringstream m;
    m.precision(3);
    m << "only " << 100.0 * sc.inlierRatio << "% of the scene points lie within " << mm(s.inlierDistance)
      << " of the model (need " << 100.0 * s.minInlierRatio << "%): the model was not found in the scene";
    r.message = m.str();
  } else {
    r.message = how;
  }
  if (s.crop && geometry::isFinite(r.T_scene_model)) {
    // A part cut by the crop box registers badly (or not at all): say how far it reaches out.
    const Eigen::AlignedBox3d& box = s.crop->box;
    const geometry::Pose T_work_model = s.crop->T_world_work.inverse() * r.T_scene_model;
    double beyond = 0.0;
    for (const auto& p : pm.coarse.points) {
      const Eigen::Vector3d q = T_work_model * p.cast<double>();
      beyond = std::max(beyond, (q - q.cwiseMax(box.min()).cwiseMin(box.max())).norm());
    }
    if (beyond > kCropReachTolerance) {
      std::ostringstream m;
      m.precision(3);
      m << "; the part found reaches " << mm(beyond) << " beyond the crop box: if it lies there, widen the crop";
      r.message += m.str();
    }
  }
  r.time_s = elapsed();
  progress.report(1.0, "registration done");
  return r;
}

}  // namespace weldcell::perception
