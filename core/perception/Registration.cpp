#include "perception/Registration.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "common/Diagnostics.hpp"
#include "common/Units.hpp"
#include "perception/PclIcp.hpp"
#include "perception/detail/Coverage.hpp"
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

constexpr double kChordTurn = units::degToRad(2.0);  ///< [rad] see chordTurnStarts
constexpr double kShiftStep = 0.02;                   ///< [m] see shiftStarts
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
  PointCloud voxels;    ///< merged, cropped, voxel-filtered, the support plane removed
  PointCloud filtered;  ///< the same after DoN (== voxels without DoN)
  SupportPlaneResult supportPlane;
  std::size_t supportPlaneRemoved = 0;  ///< voxels removed with the plane
};

/// Finds (or takes) the support plane on the voxels and removes it with its margin from the
/// voxels and the dense cloud DoN fits its normals on.
void removeSupport(Prepared& out, PointCloud& merged, const RegistrationSettings& s, double partExtent) {
  out.supportPlane = findSupportPlane(out.voxels, partExtent, s.supportPlane);
  if (!out.supportPlane.plane) return;
  const std::size_t before = out.voxels.size();
  out.voxels = removeSupportPlane(out.voxels, *out.supportPlane.plane, s.supportPlane.margin);
  merged = removeSupportPlane(merged, *out.supportPlane.plane, s.supportPlane.margin);
  out.supportPlaneRemoved = before - out.voxels.size();
  diagnostics::debug("registration", out.supportPlane.note + ": " + std::to_string(out.supportPlaneRemoved) +
                                         " of " + std::to_string(before) + " voxels removed");
}

Result<Prepared> prepare(const std::vector<PointCloud>& scenes, const RegistrationSettings& s, double partExtent,
                         const Progress& progress) {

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
  removeSupport(out, merged, s, partExtent);
  if (out.voxels.empty())
    return Error::invalid("registration: removing the support plane (" + out.supportPlane.note +
                          ") leaves no scene point: the crop holds nothing above it");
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

double horizontalExtent(const PointCloud& model, const Eigen::Matrix3d& uprightRotation) {
  Eigen::AlignedBox2d box;
  for (const auto& p : model.points) box.extend((uprightRotation * p.cast<double>()).head<2>());
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

Result<PointCloud> preprocessScene(const std::vector<PointCloud>& scenes, const RegistrationSettings& s,
                                   double partExtent, const Progress& progress) {
  auto p = prepare(scenes, s, partExtent, progress);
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
  if (r) r->time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();  // with preparing
  return r;
}

namespace {

/// Wall time since the registration started.
class Stopwatch {
 public:
  [[nodiscard]] double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

Error cancelled() { return Error::cancelled("registration: cancelled by the user"); }

/// What the stages run on: the model at this call's coarse voxel and the preprocessed scene.
struct Inputs {
  RegistrationModel model;  ///< the caller's, or prepared again at the settings' coarse voxel
  Prepared scene;
};

/// The settings checked, the model at the settings' coarse voxel, the scene preprocessed and
/// large enough.
Result<Inputs> checkInputs(const RegistrationModel& given, const std::vector<PointCloud>& scenes,
                           const RegistrationSettings& s, const Progress& progress, const Stopwatch& clock) {
  if (s.maxIterations < 1) return Error::invalid("registration: max iterations must be at least 1");
  if (!(s.maxCorrespondenceDistance > 0.0) || !(s.inlierDistance > 0.0))
    return Error::invalid("registration: correspondence and inlier distances must be positive");
  if (!(s.minInlierRatio >= 0.0 && s.minInlierRatio <= 1.0) || !(s.minCoverage >= 0.0 && s.minCoverage <= 1.0))
    return Error::invalid("registration: the minimum inlier ratio and coverage must lie in [0, 1]");
  if (!(s.coverageDistance > 0.0)) return Error::invalid("registration: the coverage distance must be positive");
  if (s.supportPlane.enabled && !s.supportPlane.known && (!(s.supportPlane.distance > 0.0) || !(s.supportPlane.margin >= 0.0)))
    return Error::invalid("registration: the support plane's RANSAC distance must be positive and its margin not negative");
  std::optional<RegistrationModel> again;  // prepared at another coarse voxel: prepare for this call
  if (std::abs(given.coarseVoxel() - s.coarseVoxel) > 1e-9) {
    auto m = prepareModel(given.cloud(), s);
    if (!m) return m.error();
    again = std::move(*m);
  }
  const RegistrationModel& model = again ? *again : given;
  auto scene = prepare(scenes, s, horizontalExtent(model.cloud(), s.uprightRotation), progress);
  if (!scene) return scene.error();
  if (scene->filtered.size() < 30)
    return Error::invalid("registration: only " + std::to_string(scene->filtered.size()) +
                          " scene points remain after preprocessing; at least 30 are needed");
  diagnostics::debug("registration", "preprocessing done at " + std::to_string(clock.seconds()) + " s: " +
                                         std::to_string(scene->voxels.size()) + " voxels, " +
                                         std::to_string(scene->filtered.size()) + " after DoN");
  return Inputs{again ? std::move(*again) : given, std::move(*scene)};
}

/// Why the scene cannot locate the model, when it shows too little of it.
std::optional<std::string> tooLittleOfTheModel(const PointCloud& model, const PointCloud& scene,
                                               const RegistrationSettings& s) {
  const double modelDiag = model.bounds().diagonal().norm();
  const double sceneDiag = scene.bounds().diagonal().norm();
  if (modelDiag <= s.maxModelToSceneExtent * sceneDiag) return std::nullopt;
  return "the model (extent " + mm(modelDiag) + ") is much larger than the scene (extent " + mm(sceneDiag) +
         "): the scene shows too little of the workpiece to locate it";
}

detail::GlobalSearchOptions globalSearchOptions(const RegistrationSettings& s) {
  detail::GlobalSearchOptions g;
  g.yawHypotheses = s.yawHypotheses;
  g.uprightRotation = s.uprightRotation;
  g.maxTilt = s.maxTilt;
  g.seed = s.seed;
  return g;
}

PclIcpOptions pclIcpOptions(const RegistrationSettings& s) {
  PclIcpOptions o;
  o.maxIterations = s.maxIterations;
  o.maxCorrespondenceDistance = s.maxCorrespondenceDistance;
  o.transformationEpsilon = s.transformationEpsilon * s.transformationEpsilon;
  return o;
}

/// Point-to-plane ICP for `iterations` from the correspondence distance `distance`.
detail::IcpOptions icpOptions(const RegistrationSettings& s, int iterations, double distance) {
  detail::IcpOptions o;
  o.maxIterations = iterations;
  o.maxDistance = distance;
  o.minDistance = s.inlierDistance;
  o.epsilon = s.transformationEpsilon;
  o.pointToPlane = true;
  return o;
}

/// The final ICP's starts (T_model_scene: ICP moves the scene points onto the complete model
/// surface) and how they were found.
struct Starts {
  std::vector<geometry::Pose> T_model_scene;
  std::string how;  ///< "global search (...) + ", or empty
};

/// The initial guess alone, or the global search's hypotheses and the turned variants of the best.
Result<Starts> findStarts(const detail::PreparedModel& pm, const Prepared& scene, const PointCloud& refineCloud,
                          const RegistrationSettings& s, bool global, const geometry::Pose& T_scene_guess,
                          const Progress& progress, const Stopwatch& clock) {
  Starts out{{T_scene_guess.inverse()}, {}};
  if (!global) return out;
  progress.report(0.3, "global search");
  auto found = detail::globalSearch(scene.filtered, refineCloud, pm, globalSearchOptions(s), progress);
  diagnostics::debug("registration", "global search done at " + std::to_string(clock.seconds()) + " s");
  if (!found) return found.error();
  std::vector<geometry::Pose>& starts = out.T_model_scene;
  starts = found->T_model_scene;
  out.how = "global search (" + std::to_string(found->hypotheses) + " hypotheses, " + std::to_string(starts.size()) +
            " refined) + ";
  if (s.method != RegistrationMethod::Icp) {
    // More starts out of a near basin: the best turned about the part's long axis (see
    // chordTurnStarts) and shifted along each axis (see shiftStarts).
    const geometry::Pose best = starts.front();
    const auto turned = detail::chordTurnStarts(pm, s.uprightRotation, best, kChordTurn);
    const auto shifted = detail::shiftStarts(best, kShiftStep);
    starts.insert(starts.end(), turned.begin(), turned.end());
    starts.insert(starts.end(), shifted.begin(), shifted.end());
    if (s.maxTilt < units::kPi) starts.push_back(detail::halfTurnStart(s.uprightRotation, starts.front()));
  }
  return out;
}

/// One start after the final ICP.
struct Refined {
  geometry::Pose T = geometry::Pose::Identity();  ///< T_model_scene
  int iterations = 0;
  detail::Score score;
};

/// The final ICP from each start, scored by the truncated cost at the inlier distance.
std::vector<Refined> refine(const std::vector<Eigen::Vector3f>& source, const detail::PreparedModel& pm,
                            const std::vector<geometry::Pose>& starts, const RegistrationSettings& s,
                            const Progress& progress) {
  std::vector<Refined> refined(starts.size());
  if (s.method == RegistrationMethod::Icp) {  // PCL's ICP: one at a time (its own internals)
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const auto out = pclIcp(source, pm.cloud.points, starts[k], pclIcpOptions(s));
      refined[k].T = out.T_target_source;
      refined[k].iterations = out.iterations;
      refined[k].score = detail::score(source, pm.tree, refined[k].T, s.inlierDistance);
    }
    return refined;
  }
  // Every start runs a few iterations; only those still moving and within kFinalAmbiguity of
  // the best truncated cost go on to the iteration limit (a start left in a near basin would
  // otherwise iterate to it).
  std::vector<double> distance(starts.size(), s.maxCorrespondenceDistance);
  const auto run = [&](std::size_t k, const geometry::Pose& from, int iterations) {
    const auto out = detail::icp(source, pm.cloud, pm.tree, from, icpOptions(s, iterations, distance[k]), progress);
    refined[k].T = out.T_target_source;
    refined[k].iterations += out.iterations;
    refined[k].score = detail::score(source, pm.tree, refined[k].T, s.inlierDistance);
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
  return refined;
}

/// A pose the part cannot rest in: tilted from upright beyond maxTilt (global search only).
bool tilted(const Refined& x, const RegistrationSettings& s, bool global) {
  return global && s.maxTilt < units::kPi && detail::tiltFromUpright(x.T, s.uprightRotation) > s.maxTilt;
}

/// Upright poses first (the final ICP may turn a start over, as the coarse one can), then the
/// lowest truncated cost.
const Refined& pick(const std::vector<Refined>& refined, const RegistrationSettings& s, bool global) {
  return *std::min_element(refined.begin(), refined.end(), [&](const Refined& a, const Refined& b) {
    const bool ta = tilted(a, s, global), tb = tilted(b, s, global);
    if (ta != tb) return tb;
    return a.score.truncatedCost < b.score.truncatedCost;
  });
}

std::string percent(double f) {
  std::ostringstream m;
  m.precision(3);
  m << 100.0 * f << "%";
  return m.str();
}

/// The verdict on the best start: converged only when the pose explains the scene (inliers),
/// the model's visible surface is covered and a resting part is not tilted beyond maxTilt;
/// the message names every test that failed and by how much.
RegistrationResult describe(const Refined& best, const RegistrationSettings& s, const std::string& how,
                            const detail::PreparedModel& pm, const Prepared& scene, const detail::KdTree& sceneTree) {
  RegistrationResult r;
  const detail::Score& sc = best.score;
  r.T_scene_model = best.T.inverse();
  r.iterations = best.iterations;
  r.fitness = sc.fitness;
  r.rmse = std::sqrt(sc.fitness);
  r.inlierRatio = sc.inlierRatio;
  r.supportPlane = scene.supportPlane.plane;
  r.supportPlanePoints = scene.supportPlaneRemoved;
  r.supportPlaneNote = scene.supportPlane.note;
  if (!geometry::isFinite(r.T_scene_model)) {
    r.message = "registration diverged (non-finite transform)";
    return r;
  }
  r.tilt = detail::tiltFromUpright(best.T, s.uprightRotation);
  r.coverage = detail::topSurfaceCoverage(pm.coarse, r.T_scene_model, sceneTree, s.coverageDistance, pm.coarseVoxel,
                                          s.crop, r.supportPlane, s.supportPlane.margin)
                   .ratio();
  std::vector<std::string> failed;
  std::ostringstream m;
  m.precision(3);
  if (sc.inlierRatio < s.minInlierRatio) {
    m << "inliers: only " << percent(sc.inlierRatio) << " of the scene points (cropped, support plane removed) lie within "
      << mm(s.inlierDistance) << " of the model, " << percent(s.minInlierRatio) << " needed ("
      << percent(s.minInlierRatio - sc.inlierRatio) << " short)";
    failed.push_back(m.str());
    m.str("");
  }
  if (r.coverage < s.minCoverage) {
    m << "coverage: only " << percent(r.coverage) << " of the model's top surface has a scene point within "
      << mm(s.coverageDistance) << ", " << percent(s.minCoverage) << " needed (" << percent(s.minCoverage - r.coverage)
      << " short)";
    failed.push_back(m.str());
    m.str("");
  }
  // A resting part (a part cut by the crop leaves a piece that fits turned over) is not
  // passed off as found tilted.
  const double tiltLimit = std::min(s.maxTilt, s.maxVerdictTilt);
  if (tiltLimit < units::kPi && r.tilt > tiltLimit) {
    m << "tilt: the pose is tilted by " << units::radToDeg(r.tilt) << " deg from upright, at most "
      << units::radToDeg(tiltLimit) << " deg allowed (" << units::radToDeg(r.tilt - tiltLimit)
      << " deg over): the part was not found resting";
    failed.push_back(m.str());
    m.str("");
  }
  r.converged = failed.empty();
  if (r.converged) {
    m << how << "; inliers " << percent(sc.inlierRatio) << ", coverage " << percent(r.coverage) << ", tilt "
      << units::radToDeg(r.tilt) << " deg";
    r.message = m.str();
  } else {
    for (std::size_t k = 0; k < failed.size(); ++k) r.message += (k ? "; " : "") + failed[k];
  }
  return r;
}

/// A part cut by the crop box registers badly (or not at all): the message says how far the
/// found part reaches out of it.
void noteCropReach(RegistrationResult& r, const detail::PreparedModel& pm, const RegistrationSettings& s) {
  if (!s.crop || !geometry::isFinite(r.T_scene_model)) return;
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

}  // namespace

Result<RegistrationResult> registerModel(const RegistrationModel& preparedModel, const std::vector<PointCloud>& scenes,
                                         const RegistrationSettings& s, const Progress& progress) {
  const Stopwatch clock;
  auto in = checkInputs(preparedModel, scenes, s, progress, clock);
  if (!in) return in.error();
  const detail::PreparedModel& pm = detail::prepared(in->model);
  const geometry::Pose T_scene_guess = s.initialGuess.value_or(geometry::Pose::Identity());
  if (auto why = tooLittleOfTheModel(pm.cloud, in->scene.filtered, s)) {
    RegistrationResult r;
    r.T_scene_model = T_scene_guess;
    r.message = std::move(*why);
    r.time = clock.seconds();
    return r;
  }
  // The DoN-filtered points drive the global search; the final ICP runs on the filtered or,
  // by default, on the whole cropped cloud (DoN favours edges, where flying pixels live).
  const PointCloud& refineCloud = s.refineOnFiltered ? in->scene.filtered : in->scene.voxels;
  const std::vector<Eigen::Vector3f> source = subsample(refineCloud.points, s.maxScenePoints, s.seed);
  const bool global = s.method == RegistrationMethod::GlobalIcp || !s.initialGuess;

  auto starts = findStarts(pm, in->scene, refineCloud, s, global, T_scene_guess, progress, clock);
  if (!starts) return starts.error();
  if (progress.cancelled()) return cancelled();
  progress.report(0.7, "ICP");
  const std::vector<Refined> refined = refine(source, pm, starts->T_model_scene, s, progress);
  diagnostics::debug("registration", "final ICP done at " + std::to_string(clock.seconds()) + " s");
  const Refined& best = pick(refined, s, global);
  if (progress.cancelled()) return cancelled();
  const std::string how =
      starts->how + (s.method == RegistrationMethod::Icp ? "PCL point-to-point ICP" : "point-to-plane ICP");
  const detail::KdTree sceneTree(in->scene.voxels.points);
  RegistrationResult r = describe(best, s, how, pm, in->scene, sceneTree);
  r.scenePoints = source.size();
  noteCropReach(r, pm, s);
  r.time = clock.seconds();
  progress.report(1.0, "registration done");
  return r;
}

}  // namespace weldcell::perception
