// Registration speed and accuracy: WeldCell's pipeline (crop, DoN, global + ICP, no initial
// guess) against PCL's default IterativeClosestPoint (from the virtual pose) and PCL's
// feature-based global registration (FPFH + SampleConsensusPrerejective + ICP, no initial
// guess) on the same two 512x424 virtual captures of a Y joint with a bench and clamps.
// Counters: pose errors [mm, deg], and in BM_SpeedRatio the time and pose error of each and
// the ratios in one run. The pipeline runs
// against the model prepared once (its kd-trees and coarse copy: BM_PrepareModel), as the
// sweep and the GUI do; BM_Pipeline_WithModelPreparation prepares it on every call.
// Diagnosis knobs (environment): WC_VERBOSE=1 prints stage timings; WC_NOISE_NONE, WC_NO_CLAMPS,
// WC_NO_DON, WC_DON_R1=<m>, WC_DON_T=<t>, WC_IT=<n>, WC_PTS=<n> vary the scene or the settings.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "common/Diagnostics.hpp"
#include "common/Units.hpp"
#include "geometry/TubularJoint.hpp"
#include "perception/ModelCloud.hpp"
#include "perception/PclFeatureRegistration.hpp"
#include "perception/PclIcp.hpp"
#include "perception/Registration.hpp"
#include "perception/VirtualSensor.hpp"

namespace {

using namespace weldcell;
using namespace weldcell::perception;

geometry::TriangleMesh boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

struct Fixture {
  PointCloud model;
  std::vector<PointCloud> scenes;
  geometry::Pose T_virtual = geometry::Pose::Identity();
  geometry::Pose T_true = geometry::Pose::Identity();
  RegistrationSettings settings;
  std::optional<RegistrationModel> prepared;
  std::vector<Eigen::Vector3f> croppedScene;  // what PCL's ICP gets: the same crop, full resolution

  static const Fixture& get() {
    static const Fixture f = make();
    return f;
  }

  static Fixture make() {
    Fixture f;
    geometry::TubularJointParameters p = geometry::TubularJointParameters::defaults(geometry::TubularJointType::Y);
    p.chordOuterDiameter = 0.3;
    p.chordWallThickness = 0.012;
    p.chordLength = 1.2;
    p.braces[0].outerDiameter = 0.168;
    p.braces[0].wallThickness = 0.008;
    p.braces[0].length = 0.5;
    p.braces[0].angle = units::degToRad(60.0);
    const geometry::TriangleMesh joint = *geometry::makeTubularJointMesh(p);
    f.model = *makeModelCloud(joint);
    f.T_virtual.translation() = Eigen::Vector3d(0.0, 0.0, 0.75 + 0.15);
    f.T_true = f.T_virtual;
    f.T_true.translation() += Eigen::Vector3d(0.03, -0.02, 0.0);
    f.T_true.linear() = Eigen::AngleAxisd(units::degToRad(3.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<SceneObject> objects{
        {"bench", boxMesh({-1.5, -1.0, 0.0}, {1.5, 1.0, 0.75}), geometry::Pose::Identity()},
        {std::getenv("WC_NO_CLAMPS") ? "x" : "clamp_a", boxMesh({-0.5, -0.2, 0.75}, {-0.4, 0.2, 0.82}), geometry::Pose::Identity()},
        {"clamp_b", boxMesh({0.4, -0.2, 0.75}, {0.5, 0.2, 0.82}), geometry::Pose::Identity()},
        {"workpiece", joint, f.T_true}};
    auto vs = VirtualSensor::create(objects);
    SensorSpec a, b;
    a.name = "front";
    a.T_world_sensor = lookAt({0.3, -1.5, 1.8}, {0, 0, 0.9});
    b.name = "side";
    b.T_world_sensor = lookAt({1.5, 0.3, 1.8}, {0, 0, 0.9});
    if (std::getenv("WC_NOISE_NONE")) a.noise.type = b.noise.type = NoiseModel::Type::None;
    f.scenes = {vs->capture(a, 1), vs->capture(b, 2)};
    f.settings.crop = CropBox{Eigen::AlignedBox3d(Eigen::Vector3d(-1.0, -0.8, 0.755), Eigen::Vector3d(1.0, 0.8, 1.6)),
                              geometry::Pose::Identity()};
    PointCloud merged;
    for (const auto& s : f.scenes) merged.append(s);
    f.croppedScene = cropBox(merged, *f.settings.crop).points;
    f.prepared = *prepareModel(f.model, f.settings);
    return f;
  }
};

void report(benchmark::State& state, const geometry::Pose& T, const geometry::Pose& truth) {
  const auto e = geometry::poseError(T, truth);
  state.counters["trans_err_mm"] = e.translation * 1000.0;
  state.counters["rot_err_deg"] = units::radToDeg(e.rotation);
}

geometry::Pose runPipeline(const Fixture& f, bool prepareEachTime = false) {
  RegistrationSettings s = f.settings;
  if (std::getenv("WC_NO_DON")) s.don.reset();
  if (std::getenv("WC_IT")) s.maxIterations = std::atoi(std::getenv("WC_IT"));
  if (std::getenv("WC_DON_R1")) s.don->r1 = std::atof(std::getenv("WC_DON_R1"));
  if (std::getenv("WC_DON_T")) s.don->threshold = std::atof(std::getenv("WC_DON_T"));
  if (std::getenv("WC_VERBOSE")) {
    auto pre = preprocessScene(f.scenes, s, horizontalExtent(f.model, Eigen::Matrix3d::Identity()));
    if (pre) std::fprintf(stderr, "DoN kept %zu\n", pre->size());
  }
  if (std::getenv("WC_PTS")) s.maxScenePoints = std::strtoul(std::getenv("WC_PTS"), nullptr, 10);
  std::optional<diagnostics::ScopedHandler> h;
  if (std::getenv("WC_VERBOSE")) h.emplace([](const Diagnostic& d) { std::fprintf(stderr, "%s\n", d.message.c_str()); });
  auto r = prepareEachTime ? registerModel(f.model, f.scenes, s) : registerModel(*f.prepared, f.scenes, s);
  if (std::getenv("WC_VERBOSE") && r) std::fprintf(stderr, "conv %d inl %.3f rmse %.2f mm it %d %s\n", r->converged, r->inlierRatio, r->rmse * 1000, r->iterations, r->message.c_str());
  return r ? r->T_scene_model : geometry::Pose::Identity();
}

geometry::Pose runPclDefault(const Fixture& f) {
  PclIcpOptions o;
  o.pclDefaults = true;
  // Source: the cropped scene, target: the model, from the virtual pose.
  const auto out = pclIcp(f.croppedScene, f.model.points, f.T_virtual.inverse(), o);
  return out.T_target_source.inverse();
}

geometry::Pose runPclFeature(const Fixture& f) {
  // Source: the cropped scene, target: the model; no initial guess.
  PclFeatureRegistrationOptions o;
  if (const char* v = std::getenv("WC_FPFH_VOXEL")) {  // every length scaled with the voxel
    const double k = std::atof(v) / o.voxel;
    o.voxel *= k;
    o.normalRadius *= k;
    o.featureRadius *= k;
    o.maxCorrespondenceDistance *= k;
  }
  const auto out = pclFeatureRegistration(f.croppedScene, f.model.points, o);
  if (std::getenv("WC_VERBOSE"))
    std::fprintf(stderr, "fpfh: features %.3f s, ransac %.3f s (converged %d, inliers %.2f), icp %.3f s\n",
                 out.featureSeconds, out.ransacSeconds, out.converged, out.inlierFraction, out.icpSeconds);
  return out.T_target_source.inverse();
}

void BM_Pipeline_CropDonGlobalIcp(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  geometry::Pose T;
  for (auto _ : state) benchmark::DoNotOptimize(T = runPipeline(f));
  report(state, T, f.T_true);
  state.counters["scene_points"] = static_cast<double>(f.scenes[0].size() + f.scenes[1].size());
}

void BM_Preprocess_CropVoxelDon(benchmark::State& state) {  // the pipeline's first stage alone
  const Fixture& f = Fixture::get();
  std::size_t kept = 0;
  for (auto _ : state) {
    auto p = preprocessScene(f.scenes, f.settings, horizontalExtent(f.model, Eigen::Matrix3d::Identity()));
    kept = p ? p->size() : 0;
    benchmark::DoNotOptimize(kept);
  }
  state.counters["don_kept"] = static_cast<double>(kept);
}

void BM_Pipeline_WithModelPreparation(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  geometry::Pose T;
  for (auto _ : state) benchmark::DoNotOptimize(T = runPipeline(f, true));
  report(state, T, f.T_true);
}

void BM_PrepareModel(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  for (auto _ : state) benchmark::DoNotOptimize(prepareModel(f.model, f.settings));
  state.counters["model_points"] = static_cast<double>(f.model.size());
}

void BM_PclDefaultIcp(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  geometry::Pose T;
  for (auto _ : state) benchmark::DoNotOptimize(T = runPclDefault(f));
  report(state, T, f.T_true);
  state.counters["scene_points"] = static_cast<double>(f.croppedScene.size());
}

void BM_PclFeatureGlobal(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  geometry::Pose T;
  for (auto _ : state) benchmark::DoNotOptimize(T = runPclFeature(f));
  report(state, T, f.T_true);
}

void BM_SpeedRatio(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  double tp = 0, tq = 0, tf = 0;
  int n = 0;
  geometry::Pose Tp, Tq, Tf;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(Tp = runPipeline(f));
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(Tq = runPclDefault(f));
    const auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(Tf = runPclFeature(f));
    const auto t3 = std::chrono::steady_clock::now();
    tp += std::chrono::duration<double>(t1 - t0).count();
    tq += std::chrono::duration<double>(t2 - t1).count();
    tf += std::chrono::duration<double>(t3 - t2).count();
    ++n;
  }
  state.counters["pipeline_s"] = tp / n;
  state.counters["pcl_default_icp_s"] = tq / n;
  state.counters["speedup"] = tq / tp;
  state.counters["pcl_fpfh_s"] = tf / n;
  state.counters["speedup_vs_fpfh"] = tf / tp;
  const auto ef = geometry::poseError(Tf, f.T_true);
  state.counters["fpfh_err_mm"] = ef.translation * 1000.0;
  state.counters["fpfh_err_deg"] = units::radToDeg(ef.rotation);
  const auto ep = geometry::poseError(Tp, f.T_true), eq = geometry::poseError(Tq, f.T_true);
  state.counters["pipeline_err_mm"] = ep.translation * 1000.0;
  state.counters["pipeline_err_deg"] = units::radToDeg(ep.rotation);
  state.counters["pcl_err_mm"] = eq.translation * 1000.0;
  state.counters["pcl_err_deg"] = units::radToDeg(eq.rotation);
}

BENCHMARK(BM_Pipeline_CropDonGlobalIcp)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Preprocess_CropVoxelDon)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Pipeline_WithModelPreparation)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PrepareModel)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_PclDefaultIcp)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PclFeatureGlobal)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SpeedRatio)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
