#include <gtest/gtest.h>

#include <random>

#include "PerceptionTestScenes.hpp"
#include "common/Units.hpp"
#include "perception/Registration.hpp"

namespace weldcell::perception {
namespace {


RegistrationSettings settingsFor(RegistrationMethod m) {
  RegistrationSettings s;
  s.method = m;
  s.crop = scenes::benchCrop();
  return s;
}

geometry::Pose perturbation(std::mt19937_64& rng, double maxT, double maxR) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  geometry::Pose d = geometry::Pose::Identity();
  d.linear() = Eigen::AngleAxisd(maxR * u(rng), axis).toRotationMatrix();
  d.translation() = maxT * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return d;
}

geometry::Pose offsetTruth() {
  geometry::Pose T = scenes::nominalPose();
  T.translation().x() += 0.05;
  T.linear() = Eigen::AngleAxisd(units::degToRad(4.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

/// ICP variants started from seeded perturbed guesses, the truth offset "forward" (guess =
/// truth * d) and "backward" (guess = truth * d^-1).
class IcpRecovers : public ::testing::TestWithParam<RegistrationMethod> {};

TEST_P(IcpRecovers, KnownTransformFromSeededPerturbationsInBothDirections) {
  const geometry::Pose truth = offsetTruth();
  const auto clouds = scenes::capture(truth, 11);
  std::mt19937_64 rng(1234);
  for (int trial = 0; trial < 2; ++trial) {
    const geometry::Pose d = perturbation(rng, 0.02, units::degToRad(3.0));
    for (const geometry::Pose& guess : {geometry::Pose(truth * d), geometry::Pose(truth * d.inverse())}) {
      RegistrationSettings s = settingsFor(GetParam());
      s.initialGuess = guess;
      if (GetParam() == RegistrationMethod::Icp) {
        s.maxIterations = 40;
        s.maxCorrespondenceDistance = 0.015;  // point-to-point: a tight gate keeps the clamp out
      }
      auto r = registerModel(scenes::jointModelCloud(), clouds, s);
      ASSERT_TRUE(r.ok()) << r.error().message;
      EXPECT_TRUE(r->converged) << r->message;
      const auto e = geometry::poseError(r->T_scene_model, truth);
      EXPECT_LT(e.translation, 0.002) << "trial " << trial;
      EXPECT_LT(e.rotation, units::degToRad(0.5)) << "trial " << trial;
      EXPECT_GT(r->inlierRatio, 0.6);
      EXPECT_LT(r->rmse, 0.006);
      EXPECT_GE(r->iterations, 1);
      EXPECT_LE(r->iterations, s.maxIterations);
    }
  }
}

TEST(IcpIterations, AreTheIterationsRunNotTheLimit) {
  // Started at the truth with a 0.1-mm update threshold, both ICPs stop well before the 40
  // allowed (point-to-point ICP creeps along the surfaces at 1e-6: it runs all 40 then).
  const geometry::Pose truth = offsetTruth();
  const auto clouds = scenes::capture(truth, 11);
  for (auto m : {RegistrationMethod::Icp, RegistrationMethod::IcpPlane}) {
    RegistrationSettings s = settingsFor(m);
    s.initialGuess = truth;
    s.maxIterations = 40;
    s.maxCorrespondenceDistance = 0.015;
    s.transformationEpsilon = 1e-4;
    auto r = registerModel(scenes::jointModelCloud(), clouds, s);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_GE(r->iterations, 1) << toString(m);
    EXPECT_LT(r->iterations, 40) << toString(m);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, IcpRecovers,
                         ::testing::Values(RegistrationMethod::Icp, RegistrationMethod::IcpPlane),
                         [](const ::testing::TestParamInfo<RegistrationMethod>& p) { return std::string(p.param == RegistrationMethod::Icp ? "PclPointToPoint" : "PointToPlane"); });

TEST(GlobalRegistration, RecoversThePapers200mmOffsetWithoutAGuess) {
  geometry::Pose truth = scenes::nominalPose();
  truth.translation().x() += 0.2;
  truth.linear() = Eigen::AngleAxisd(units::degToRad(3.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto clouds = scenes::capture(truth, 21);
  auto r = registerModel(scenes::jointModelCloud(), clouds, settingsFor(RegistrationMethod::GlobalIcp));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->converged) << r->message;
  const auto e = geometry::poseError(r->T_scene_model, truth);
  EXPECT_LT(e.translation, 0.002);
  EXPECT_LT(e.rotation, units::degToRad(0.5));
}

TEST(GlobalRegistration, PlainIcpFromTheVirtualPoseFailsThere) {
  // The paper's finding: ICP alone does not survive 200 mm. Guards that the global stage is
  // what makes the difference (the test would pass trivially if ICP always converged).
  geometry::Pose truth = scenes::nominalPose();
  truth.translation().x() += 0.2;
  truth.linear() = Eigen::AngleAxisd(units::degToRad(12.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto clouds = scenes::capture(truth, 22);
  RegistrationSettings s = settingsFor(RegistrationMethod::Icp);
  s.initialGuess = scenes::nominalPose();
  s.maxIterations = 10;
  auto r = registerModel(scenes::jointModelCloud(), clouds, s);
  ASSERT_TRUE(r.ok());
  const auto e = geometry::poseError(r->T_scene_model, truth);
  EXPECT_GT(e.translation, 0.01);
}

TEST(RegistrationInput, EmptyAndAllNaNScenesAreErrors) {
  PointCloud empty;
  auto r = registerModel(scenes::jointModelCloud(), {empty});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("scene cloud 1 is empty"), std::string::npos);
  PointCloud nan;
  nan.points.assign(100, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  r = registerModel(scenes::jointModelCloud(), {scenes::capture(scenes::nominalPose(), 1)[0], nan});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("scene cloud 2 has no finite point"), std::string::npos);
  r = registerModel(PointCloud{}, scenes::capture(scenes::nominalPose(), 1));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("model cloud is empty"), std::string::npos);
  EXPECT_FALSE(registerModel(scenes::jointModelCloud(), {}).ok());
}

TEST(RegistrationInput, ACropThatLeavesNothingIsAnError) {
  RegistrationSettings s;
  s.crop = CropBox{Eigen::AlignedBox3d(Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(6, 6, 6)), geometry::Pose::Identity()};
  auto r = registerModel(scenes::jointModelCloud(), scenes::capture(scenes::nominalPose(), 1), s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("crop box"), std::string::npos);
  EXPECT_NE(r.error().message.find("leaves no point"), std::string::npos);
}

TEST(RegistrationInput, AModelMuchLargerThanTheSceneIsNotConverged) {
  // The scene: a 10 cm patch of the chord only.
  PointCloud scene;
  for (auto& c : scenes::capture(scenes::nominalPose(), 1)) scene.append(c);
  RegistrationSettings s;
  s.crop = CropBox{Eigen::AlignedBox3d(Eigen::Vector3d(-0.3, -0.05, 0.9), Eigen::Vector3d(-0.2, 0.05, 1.0)),
                   geometry::Pose::Identity()};
  s.don.reset();
  auto r = registerModel(scenes::jointModelCloud(), {scene}, s);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->converged);
  EXPECT_NE(r->message.find("much larger than the scene"), std::string::npos);
}

TEST(RegistrationInput, AWrongModelIsNotConverged) {
  // Register a box model to the joint scene: the answer must not be trusted.
  auto box = makeModelCloud(scenes::box({-0.3, -0.3, -0.05}, {0.3, 0.3, 0.05}));
  ASSERT_TRUE(box.ok());
  auto r = registerModel(*box, scenes::capture(scenes::nominalPose(), 1), settingsFor(RegistrationMethod::GlobalIcp));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->converged);
  // the verdict names the test that failed and by how much
  EXPECT_NE(r->message.find("needed"), std::string::npos) << r->message;
}

TEST(RegistrationInput, CancellationIsReported) {
  Progress p;
  p.cancel.cancel();
  auto r = registerModel(scenes::jointModelCloud(), scenes::capture(scenes::nominalPose(), 1), settingsFor(RegistrationMethod::GlobalIcp), p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, Error::Code::Cancelled);
}

TEST(RegistrationInput, ProgressIsReported) {
  Progress p;
  int calls = 0;
  double last = -1;
  p.onProgress = [&](double f, std::string_view) {
    ++calls;
    last = f;
  };
  auto r = registerModel(scenes::jointModelCloud(), scenes::capture(scenes::nominalPose(), 1), settingsFor(RegistrationMethod::GlobalIcp), p);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(calls, 3);
  EXPECT_EQ(last, 1.0);
}

TEST(RegistrationMethod, NamesRoundTrip) {
  for (auto m : {RegistrationMethod::Icp, RegistrationMethod::IcpPlane, RegistrationMethod::GlobalIcp})
    EXPECT_EQ(registrationMethodFromString(toString(m)), m);
  EXPECT_FALSE(registrationMethodFromString("ndt").has_value());
}

}  // namespace
}  // namespace weldcell::perception

namespace weldcell::perception {
namespace {

TEST(RegistrationVerdict, APoseTiltedBeyondTheVerdictsLimitIsNotConvergedThoughFound) {
  geometry::Pose truth = scenes::nominalPose();
  truth.linear() = Eigen::AngleAxisd(units::degToRad(15.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto clouds = scenes::capture(truth, 5);
  RegistrationSettings s = settingsFor(RegistrationMethod::IcpPlane);
  s.initialGuess = truth;
  auto free = registerModel(scenes::jointModelCloud(), clouds, s);
  ASSERT_TRUE(free.ok()) << free.error().message;
  ASSERT_TRUE(free->converged) << free->message;  // the pose is right: tilted as the part is
  EXPECT_NEAR(free->tilt, units::degToRad(15.0), units::degToRad(0.5));
  s.maxVerdictTilt = kRestingVerdictTilt;  // a part resting on its bench cannot be tilted so
  auto resting = registerModel(scenes::jointModelCloud(), clouds, s);
  ASSERT_TRUE(resting.ok()) << resting.error().message;
  EXPECT_FALSE(resting->converged);
  EXPECT_NE(resting->message.find("tilt: the pose is tilted by"), std::string::npos) << resting->message;
  EXPECT_LT(geometry::poseError(resting->T_scene_model, free->T_scene_model).translation, 1e-9);  // same pose, other verdict
}

}  // namespace
}  // namespace weldcell::perception
