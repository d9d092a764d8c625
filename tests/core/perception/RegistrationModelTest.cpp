// A model prepared once registers as the model cloud does; bad models are errors; a model
// prepared at another coarse voxel is prepared again; ICP stops once it has settled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "PerceptionTestScenes.hpp"
#include "common/Units.hpp"
#include "perception/Registration.hpp"
#include "perception/detail/GlobalSearch.hpp"
#include "perception/detail/Icp.hpp"
#include "perception/detail/PreparedModel.hpp"

namespace weldcell::perception {
namespace {


geometry::Pose shiftedTruth() {
  geometry::Pose T = scenes::nominalPose();
  T.translation() += Eigen::Vector3d(0.12, -0.05, 0.0);
  T.linear() = Eigen::AngleAxisd(units::degToRad(7.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

TEST(RegistrationModel, APreparedModelRegistersAsTheCloudDoes) {
  RegistrationSettings s;
  s.crop = scenes::benchCrop();
  const auto truth = shiftedTruth();
  const auto clouds = scenes::capture(truth, 31);
  auto model = prepareModel(scenes::jointModelCloud(), s);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_TRUE(model->cloud().hasNormals());
  EXPECT_EQ(detail::prepared(*model).tree.size(), model->cloud().size());
  EXPECT_LT(detail::prepared(*model).coarse.size(), model->cloud().size());
  EXPECT_EQ(detail::prepared(*model).coarseTree.size(), detail::prepared(*model).coarse.size());

  auto viaPrepared = registerModel(*model, clouds, s);
  auto viaCloud = registerModel(scenes::jointModelCloud(), clouds, s);
  ASSERT_TRUE(viaPrepared.ok()) << viaPrepared.error().message;
  ASSERT_TRUE(viaCloud.ok()) << viaCloud.error().message;
  EXPECT_TRUE(viaPrepared->converged) << viaPrepared->message;
  EXPECT_TRUE(viaPrepared->T_scene_model.isApprox(viaCloud->T_scene_model, 1e-9));
  const auto e = geometry::poseError(viaPrepared->T_scene_model, truth);
  EXPECT_LT(e.translation, 0.002);
  EXPECT_LT(e.rotation, units::degToRad(0.5));

  // the same prepared model again (as the sweep does): the same answer
  auto again = registerModel(*model, clouds, s);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->T_scene_model.isApprox(viaPrepared->T_scene_model, 1e-12));
}

TEST(RegistrationModel, AModelPreparedAtAnotherCoarseVoxelIsPreparedAgain) {
  RegistrationSettings s;
  s.crop = scenes::benchCrop();
  const auto clouds = scenes::capture(shiftedTruth(), 32);
  RegistrationSettings other = s;
  other.coarseVoxel = 0.03;
  auto model = prepareModel(scenes::jointModelCloud(), other);
  ASSERT_TRUE(model.ok());
  auto viaMismatch = registerModel(*model, clouds, s);
  auto viaCloud = registerModel(scenes::jointModelCloud(), clouds, s);
  ASSERT_TRUE(viaMismatch.ok() && viaCloud.ok());
  EXPECT_TRUE(viaMismatch->T_scene_model.isApprox(viaCloud->T_scene_model, 1e-9));
}

TEST(RegistrationModel, EmptyNaNAndBadParametersAreErrors) {
  auto r = RegistrationModel::prepare(PointCloud{}, 0.012, 0.012);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("the model cloud is empty"), std::string::npos);
  PointCloud nan;
  nan.points.assign(10, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  r = RegistrationModel::prepare(nan, 0.012, 0.012);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no finite point"), std::string::npos);
  r = RegistrationModel::prepare(scenes::jointModelCloud(), 0.0, 0.012);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("must be positive"), std::string::npos);
}

TEST(ChordTurnStarts, TurnThePoseAboutThePartsLongAxisThroughItsTop) {
  // A bar along x, 1 m long, with a post on top: its long axis is x, its top the post's tip.
  PointCloud bar;
  for (int i = 0; i <= 100; ++i) bar.points.emplace_back(0.01f * static_cast<float>(i) - 0.5f, 0.0f, 0.0f);
  for (int i = 0; i <= 20; ++i) bar.points.emplace_back(0.0f, 0.0f, 0.01f * static_cast<float>(i));
  auto model = RegistrationModel::prepare(bar, 0.005, 0.02);
  ASSERT_TRUE(model.ok()) << model.error().message;
  geometry::Pose T = geometry::Pose::Identity();  // T_model_scene
  T.translation() = Eigen::Vector3d(0.3, -0.2, 0.1);
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto starts = detail::chordTurnStarts(detail::prepared(*model), Eigen::Matrix3d::Identity(), T, units::degToRad(2.0));
  ASSERT_EQ(starts.size(), 2u);
  const Eigen::Vector3d top = detail::prepared(*model).coarse.centroid() +
                              Eigen::Vector3d(0, 0, 0.2 - detail::prepared(*model).coarse.centroid().z());
  for (const auto& S : starts) {
    const geometry::Pose turn = T * S.inverse();  // part-frame motion between the two T_scene_model
    EXPECT_NEAR(Eigen::AngleAxisd(turn.linear()).angle(), units::degToRad(2.0), 1e-9);
    EXPECT_NEAR(std::abs(Eigen::AngleAxisd(turn.linear()).axis().x()), 1.0, 1e-3);
    EXPECT_LT((turn * top - top).norm(), 1e-3) << "the top stays";
  }
}

TEST(ShiftStarts, ShiftThePartAlongEachSceneAxisBothWays) {
  geometry::Pose T = geometry::Pose::Identity();  // T_model_scene
  T.translation() = Eigen::Vector3d(0.3, -0.2, 0.1);
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto starts = detail::shiftStarts(T, 0.02);
  ASSERT_EQ(starts.size(), 6u);
  const Eigen::Vector3d origin = T.inverse().translation();  // the part's origin in the scene
  std::vector<Eigen::Vector3d> moves;
  for (const auto& S : starts) {
    EXPECT_TRUE(S.linear().isApprox(T.linear(), 1e-12)) << "the rotation stays";
    moves.push_back(S.inverse().translation() - origin);
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (const double a : {-0.02, 0.02}) {
      const Eigen::Vector3d want = a * Eigen::Vector3d::Unit(axis);
      EXPECT_TRUE(std::any_of(moves.begin(), moves.end(), [&](const Eigen::Vector3d& m) { return (m - want).norm() < 1e-12; }))
          << "axis " << axis << " by " << a;
    }
  }
}

TEST(TiltFromUpright, MeasuresHowFarThePartLeftUpright) {
  // upright as a part 45 deg about x (the demo K joint's roll): any yaw keeps it upright
  const Eigen::Matrix3d upright = Eigen::AngleAxisd(units::degToRad(-45.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto atRotation = [](const Eigen::Matrix3d& R) {  // T_model_scene of a part at rotation R
    geometry::Pose T_scene_model = geometry::Pose::Identity();
    T_scene_model.linear() = R;
    T_scene_model.translation() = Eigen::Vector3d(0.9, 0.1, 1.2);
    return geometry::Pose(T_scene_model.inverse());
  };
  for (const double yaw : {0.0, 37.0, 180.0, -90.0})
    EXPECT_NEAR(detail::tiltFromUpright(atRotation(Eigen::AngleAxisd(units::degToRad(yaw), Eigen::Vector3d::UnitZ()) * upright), upright),
                0.0, 1e-9)
        << yaw;
  const Eigen::Matrix3d tipped = Eigen::AngleAxisd(units::degToRad(20.0), Eigen::Vector3d::UnitY()).toRotationMatrix() * upright;
  EXPECT_NEAR(detail::tiltFromUpright(atRotation(tipped), upright), units::degToRad(20.0), 1e-9);
  const Eigen::Matrix3d over = Eigen::AngleAxisd(units::kPi, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix() * upright;
  EXPECT_NEAR(detail::tiltFromUpright(atRotation(over), upright), units::kPi, 1e-9);
}

TEST(HalfTurnStart, TurnsThePartRoundTheVerticalThroughItsOrigin) {
  const Eigen::Matrix3d upright = Eigen::AngleAxisd(units::degToRad(-45.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  geometry::Pose T_scene_model = geometry::Pose::Identity();
  T_scene_model.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix() * upright;
  T_scene_model.translation() = Eigen::Vector3d(0.9, 0.1, 1.2);
  const geometry::Pose T = T_scene_model.inverse();
  const geometry::Pose turned = detail::halfTurnStart(upright, T).inverse();  // T_scene_model'
  EXPECT_LT((turned.translation() - T_scene_model.translation()).norm(), 1e-12) << "the origin stays";
  const Eigen::AngleAxisd d(turned.linear() * T_scene_model.linear().transpose());  // in the scene
  EXPECT_NEAR(d.angle(), units::kPi, 1e-9);
  EXPECT_NEAR(std::abs(d.axis().z()), 1.0, 1e-9) << "about the vertical";
  EXPECT_NEAR(detail::tiltFromUpright(turned.inverse(), upright), 0.0, 1e-9);
  EXPECT_TRUE(detail::halfTurnStart(upright, detail::halfTurnStart(upright, T)).isApprox(T, 1e-12));
}

TEST(HalfTurnStart, SetsATiltedPartUprightAtTheTurnedYaw) {
  const Eigen::Matrix3d upright = Eigen::AngleAxisd(units::degToRad(-45.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const double yaw : {-170.0, -80.0, 0.0, 35.0, 100.0}) {
    geometry::Pose T_scene_model = geometry::Pose::Identity();  // yaw, then tipped 20 deg about a horizontal axis
    T_scene_model.linear() = Eigen::AngleAxisd(units::degToRad(20.0), Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix() *
                             Eigen::AngleAxisd(units::degToRad(yaw), Eigen::Vector3d::UnitZ()).toRotationMatrix() * upright;
    T_scene_model.translation() = Eigen::Vector3d(0.9, 0.1, 1.2);
    ASSERT_NEAR(detail::tiltFromUpright(T_scene_model.inverse(), upright), units::degToRad(20.0), 1e-9);
    const geometry::Pose turned = detail::halfTurnStart(upright, T_scene_model.inverse()).inverse();
    EXPECT_NEAR(detail::tiltFromUpright(turned.inverse(), upright), 0.0, 1e-9) << yaw;
    EXPECT_LT((turned.translation() - T_scene_model.translation()).norm(), 1e-12) << "the origin stays";
    // turned round: 180 deg from the tipped pose's heading, within the tilt
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(units::degToRad(yaw + 180.0), Eigen::Vector3d::UnitZ()).toRotationMatrix() * upright;
    EXPECT_LT(Eigen::AngleAxisd(turned.linear() * expected.transpose()).angle(), units::degToRad(20.0)) << yaw;
  }
}

TEST(DetailIcp, StopsWhenSettledAboveTheDistanceFloor) {
  // A noisy plane (sigma 5 mm) onto a clean one: 3 x rmse stays above the 10 mm floor, and the
  // run must end when its updates vanish, not at the iteration limit.
  PointCloud target;
  for (int i = -40; i <= 40; ++i)
    for (int j = -40; j <= 40; ++j) {
      target.points.emplace_back(0.005f * static_cast<float>(i), 0.005f * static_cast<float>(j),
                                 0.0005f * static_cast<float>(i % 3));
      target.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  const detail::KdTree tree(target.points);
  std::mt19937_64 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  std::vector<Eigen::Vector3f> source;
  for (std::size_t i = 0; i < target.points.size(); i += 3)
    source.push_back(target.points[i] + Eigen::Vector3f(0.0f, 0.0f, 0.01f + noise(rng)));
  detail::IcpOptions o;
  o.maxIterations = 60;
  o.maxDistance = 0.05;
  o.minDistance = 0.01;
  o.epsilon = 1e-6;
  const auto out = detail::icp(source, target, tree, geometry::Pose::Identity(), o, Progress::none());
  EXPECT_TRUE(out.converged);
  EXPECT_LT(out.iterations, 30);
  EXPECT_NEAR(out.T_target_source.translation().z(), -0.01, 0.002);
}

}  // namespace
}  // namespace weldcell::perception
