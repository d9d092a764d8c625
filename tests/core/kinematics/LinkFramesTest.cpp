// LinkFrames (the collision check's fast forward kinematics) against forwardKinematicsAll on
// the bundled arm, the shared-data arms and a hand-made chain with oblique axes, a prismatic
// joint and fixed joints.
#include <gtest/gtest.h>

#include "KinematicsTestUtil.hpp"
#include "kinematics/LinkFrames.hpp"

namespace weldcell::kinematics {
namespace {

geometry::Pose somePlacement() {
  geometry::Pose T = geometry::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.4, -1.2, 0.75);
  return T;
}

void expectSameAsForwardKinematics(const RobotModel& m, std::uint64_t seed) {
  const geometry::Pose T_world_base = somePlacement();
  const LinkFrames frames(m, T_world_base);
  std::mt19937_64 rng(seed);
  std::vector<Pose> reference;
  std::vector<Frame> fast;
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::randomConfig(m, rng, 6.0);
    forwardKinematicsAll(m, q, reference);
    frames.evaluate(q, fast);
    ASSERT_EQ(fast.size(), reference.size());
    for (std::size_t l = 0; l < fast.size(); ++l) {
      const Pose expected = T_world_base * reference[l];
      EXPECT_LT((fast[l].R - expected.linear()).cwiseAbs().maxCoeff(), 1e-12) << m.links[l].name;
      EXPECT_LT((fast[l].p - expected.translation()).norm(), 1e-12) << m.links[l].name;
    }
  }
}

TEST(LinkFrames, MatchForwardKinematicsOnTheBundledArm) { expectSameAsForwardKinematics(test::bundledRobot(), 1); }

TEST(LinkFrames, MatchForwardKinematicsOnTheSharedDataArms) {
  bool any = false;
  for (const auto& path : {test::irb2400Urdf(), test::kr16Urdf()}) {
    if (!std::filesystem::exists(path)) continue;
    auto m = loadUrdf(path);
    ASSERT_TRUE(m) << m.error().message;
    expectSameAsForwardKinematics(*m, 2);
    any = true;
  }
  if (!any) GTEST_SKIP() << "shared data absent: " << test::sharedDataDir();
}

TEST(LinkFrames, MatchForwardKinematicsWithObliqueAxesPrismaticAndFixedJoints) {
  const std::string urdf = R"(<robot name="odd">
    <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="tip"/>
    <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0.1 0 0.3" rpy="0.2 -0.1 0.4"/>
      <axis xyz="0.3 0.4 0.866"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    <joint name="fixed1" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0.2 0" rpy="0 1.1 0"/></joint>
    <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="0.5 0 0" rpy="0.3 0 0"/>
      <axis xyz="1 1 0"/><limit lower="-0.4" upper="0.6" velocity="1" effort="1"/></joint>
    <joint name="j3" type="continuous"><parent link="c"/><child link="d"/><origin xyz="0 0 0.25" rpy="0 0 -0.9"/>
      <axis xyz="-1 0 0"/></joint>
    <joint name="fixed2" type="fixed"><parent link="d"/><child link="tip"/><origin xyz="0 0 0.1"/></joint>
  </robot>)";
  auto m = loadUrdfFromString(urdf);
  ASSERT_TRUE(m) << m.error().message;
  ASSERT_EQ(m->dof(), 3);
  expectSameAsForwardKinematics(*m, 3);
}

}  // namespace
}  // namespace weldcell::kinematics
