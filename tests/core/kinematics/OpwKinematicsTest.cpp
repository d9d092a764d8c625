// Analytic OPW IK: parameters detected from URDFs, IK∘FK round trips, singular and
// unreachable poses, and chains that are not OPW.
#include <gtest/gtest.h>

#include "KinematicsTestUtil.hpp"
#include "common/Units.hpp"
#include "kinematics/InverseKinematics.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "kinematics/RobotDescription.hpp"

namespace weldcell::kinematics {
namespace {

using units::degToRad;

TEST(OpwDetection, BundledRobotHasTheDocumentedParameters) {
  const RobotModel& m = test::bundledRobot();
  ASSERT_TRUE(m.opw);
  auto d = loadRobotDescription(descriptionPathFor(test::bundledRobotUrdf()));
  ASSERT_TRUE(d) << d.error().message;
  ASSERT_TRUE(d->opw);
  const OpwParameters& p = *m.opw;
  const OpwParameters& e = *d->opw;
  EXPECT_NEAR(p.a1, 0.150, 1e-12);
  EXPECT_NEAR(p.a1, e.a1, 1e-12);
  EXPECT_NEAR(p.a2, e.a2, 1e-12);
  EXPECT_NEAR(p.b, e.b, 1e-12);
  EXPECT_NEAR(p.c1, e.c1, 1e-12);
  EXPECT_NEAR(p.c2, e.c2, 1e-12);
  EXPECT_NEAR(p.c3, e.c3, 1e-12);
  EXPECT_NEAR(p.c4, e.c4, 1e-12);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(p.offsets[i], e.offsets[i], 1e-12) << i;
    EXPECT_EQ(p.signCorrections[i], e.signCorrections[i]) << i;
  }
  EXPECT_TRUE(p.T_base_opw.isApprox(Pose::Identity(), 1e-12));
  EXPECT_TRUE(p.T_flange_tip.isApprox(Pose::Identity(), 1e-12));
  EXPECT_LT(p.modelResidual, 1e-12);
}

/// Every solution reproduces the pose; the source configuration is among them.
void roundTrips(const RobotModel& m, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int checked = 0, singular = 0;
  for (int n = 0; n < count; ++n) {
    const JointVector q = test::randomConfig(m, rng);
    const Pose T = forwardKinematics(m, q);
    const IkResult r = solveIk(m, T, &q);
    ASSERT_TRUE(r.ok()) << toString(r.status) << " " << r.message << " q = " << q.transpose();
    ASSERT_GE(r.solutions.size(), 1u);
    if (r.status == IkStatus::Singular) ++singular;
    bool found = false;
    for (const JointVector& s : r.solutions) {
      ASSERT_TRUE(m.withinLimits(s));
      const auto e = test::poseDiff(forwardKinematics(m, s), T);
      ASSERT_LT(e.translation, 1e-9) << "q = " << q.transpose() << " s = " << s.transpose();
      ASSERT_LT(e.rotation, 1e-9) << "q = " << q.transpose() << " s = " << s.transpose();
      found = found || (s - q).cwiseAbs().maxCoeff() < 1e-6;
    }
    ASSERT_TRUE(found) << "source configuration missing: q = " << q.transpose();
    // nearest first: the source configuration itself
    EXPECT_LT((r.solutions.front() - q).cwiseAbs().maxCoeff(), 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, count);
  EXPECT_EQ(singular, 0);
}

TEST(OpwIk, BundledRobotRoundTripsOverThousandsOfConfigurations) { roundTrips(test::bundledRobot(), 5000, 11); }

TEST(OpwIk, RealRosIndustrialRobotsAgreeWithTheirForwardKinematics) {
  WELDCELL_REQUIRE_SHARED_DATA();
  for (const auto& path : {test::irb2400Urdf(), test::kr16Urdf()}) {
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
    UrdfLoadOptions o;
    o.loadMeshes = false;
    auto m = loadUrdf(path, o);
    ASSERT_TRUE(m) << m.error().message;
    ASSERT_TRUE(m->opw) << path;
    EXPECT_LT(m->opw->modelResidual, 1e-12);
    roundTrips(*m, 1000, 5);
  }
}

TEST(OpwIk, KukaKr16ParametersAndSignCorrections) {
  WELDCELL_REQUIRE_SHARED_DATA();
  if (!std::filesystem::exists(test::kr16Urdf())) GTEST_SKIP();
  UrdfLoadOptions o;
  o.loadMeshes = false;
  auto m = loadUrdf(test::kr16Urdf(), o);
  ASSERT_TRUE(m && m->opw);
  const OpwParameters& p = *m->opw;
  // this URDF: axis 2 at 260 mm ahead of and 675 mm above axis 1, upper arm 680 mm
  // (horizontal at q = 0), axis 4 35 mm below axis 3, wrist 670 mm further, flange 158 mm
  EXPECT_NEAR(p.a1, 0.260, 1e-9);
  EXPECT_NEAR(p.a2, 0.035, 1e-9);
  EXPECT_NEAR(p.offsets[1], -units::kPi / 2, 1e-12);
  EXPECT_NEAR(p.c1, 0.675, 1e-9);
  EXPECT_NEAR(p.c2, 0.680, 1e-9);
  EXPECT_NEAR(p.c3, 0.670, 1e-9);
  EXPECT_NEAR(p.c4, 0.158, 1e-9);
  EXPECT_EQ(p.signCorrections[0], -1);  // axis 1 is -z in the URDF
  EXPECT_EQ(p.signCorrections[3], -1);  // axis 4 is -x
}

TEST(OpwIk, AllEightBranchesOfAGenericPose) {
  const RobotModel& m = test::bundledRobot();
  const OpwParameters& p = *m.opw;
  // poses close to the base are reachable over the shoulder too: 2 x 2 x 2 branches
  std::mt19937_64 rng(9);
  int eight = 0;
  for (int n = 0; n < 200; ++n) {
    const JointVector qr = test::randomConfig(m, rng, 3.0);
    const OpwSolutions s = opwInverse(p, forwardKinematics(m, qr));
    ASSERT_GE(s.count, 2);
    EXPECT_EQ(s.count % 2, 0);
    EXPECT_FALSE(s.wristSingular || s.shoulderSingular || s.unreachable);
    if (s.count == 8) ++eight;
    for (int i = 0; i < s.count; ++i) {
      const auto e = test::poseDiff(opwForward(p, s.q[static_cast<std::size_t>(i)]), forwardKinematics(m, qr));
      EXPECT_LT(e.translation, 1e-12);
      EXPECT_LT(e.rotation, 1e-12);
    }
  }
  EXPECT_GT(eight, 10);
  JointVector q(6);
  q << 0.3, 0.2, -0.4, 0.5, 0.6, 0.7;
  // ±400° on axes 4 and 6: extra turns within the limits appear in the IK front
  const IkResult r = solveIk(m, forwardKinematics(m, q), &q);
  EXPECT_GT(r.solutions.size(), 8u);
  JointVector turned = q;
  turned[5] -= 2 * units::kPi;
  bool hasTurn = false;
  for (const auto& sol : r.solutions) hasTurn = hasTurn || (sol - turned).cwiseAbs().maxCoeff() < 1e-9;
  EXPECT_TRUE(hasTurn);
}

TEST(OpwIk, WristSingularityIsReportedWithARepresentative) {
  const RobotModel& m = test::bundledRobot();
  JointVector q(6);
  q << 0.2, 0.3, -0.5, 0.4, 0.0, 0.9;
  const Pose T = forwardKinematics(m, q);
  const IkResult r = solveIk(m, T, &q);
  EXPECT_EQ(r.status, IkStatus::Singular) << r.message;
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r.message.find("wrist"), std::string::npos);
  for (const auto& s : r.solutions) EXPECT_LT(test::poseDiff(forwardKinematics(m, s), T).translation, 1e-9);
  // the representative keeps axis 4 of the reference: the nearest solution is q itself
  EXPECT_LT((r.solutions.front() - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(OpwIk, NearlySingularWristStaysExact) {
  const RobotModel& m = test::bundledRobot();
  for (const double q5 : {1e-3, 1e-6, 1e-8, 3e-10, -1e-7}) {
    JointVector q(6);
    q << 0.4, -0.3, 0.6, 1.2, q5, -2.1;
    const Pose T = forwardKinematics(m, q);
    const IkResult r = solveIk(m, T, &q);
    ASSERT_TRUE(r.ok()) << q5;
    for (const auto& s : r.solutions) {
      const auto e = test::poseDiff(forwardKinematics(m, s), T);
      EXPECT_LT(e.translation, 1e-9) << q5;
      EXPECT_LT(e.rotation, 1e-9) << q5;
    }
    EXPECT_LT(test::poseDiff(forwardKinematics(m, r.solutions.front()), T).rotation, 1e-9);
  }
}

TEST(OpwIk, UnreachableAndOutOfLimitPoses) {
  const RobotModel& m = test::bundledRobot();
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 1.0);
  const IkResult r = solveIk(m, far);
  EXPECT_EQ(r.status, IkStatus::Unreachable);
  EXPECT_FALSE(r.ok());
  // reachable geometrically but only with axis 5 beyond ±120°
  JointVector q(6);
  q << 0, 0.2, -0.3, 0, 0, 0;
  Pose T = forwardKinematics(m, q);
  T.linear() = T.linear() * Eigen::AngleAxisd(degToRad(179), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const IkResult o = solveIk(m, T);
  for (const auto& s : o.solutions) EXPECT_TRUE(m.withinLimits(s));
  if (!o.ok()) {
    EXPECT_EQ(o.status, IkStatus::OutOfLimits);
  }
  Pose nan = Pose::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_EQ(solveIk(m, nan).status, IkStatus::InvalidInput);
}

TEST(OpwDetection, NearlyOpwChainsArePolishedOnTheChain) {
  RobotModel m = test::bundledRobot();
  // a URDF written with rounded angles: axis 3 tilted by 2e-5 rad
  m.joints[2].axis = Eigen::Vector3d(0, std::cos(2e-5), std::sin(2e-5));
  auto p = detectOpwParameters(m);
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_GT(p->modelResidual, 1e-9);
  m.opw = *p;
  roundTrips(m, 300, 17);
}

TEST(OpwDetection, DocumentedParametersFitTheChain) {
  const RobotModel& m = test::bundledRobot();
  auto d = loadRobotDescription(descriptionPathFor(test::bundledRobotUrdf()));
  ASSERT_TRUE(d && d->opw);
  auto fitted = fitOpwFrames(m, *d->opw);
  ASSERT_TRUE(fitted) << fitted.error().message;
  EXPECT_LT(fitted->modelResidual, 1e-12);
  OpwParameters wrong = *d->opw;
  wrong.c2 = 0.8;
  auto bad = fitOpwFrames(m, wrong);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("not an OPW arm"), std::string::npos) << bad.error().message;
}

TEST(OpwDetection, RejectsChainsThatAreNotOpw) {
  RobotModel m = test::bundledRobot();
  m.opw.reset();
  // tilt axis 3 by a degree: axes 2 and 3 no longer parallel
  m.joints[2].axis = Eigen::Vector3d(0, std::cos(degToRad(1)), std::sin(degToRad(1)));
  auto r = detectOpwParameters(m);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("not an OPW arm"), std::string::npos);
  EXPECT_NE(r.error().message.find("axis 3"), std::string::npos) << r.error().message;
  // move axis 6 off the wrist centre
  RobotModel w = test::bundledRobot();
  w.joints[5].T_parent_joint.translation().z() += 0.01;
  auto rw = detectOpwParameters(w);
  ASSERT_FALSE(rw);
  EXPECT_NE(rw.error().message.find("spherical wrist"), std::string::npos) << rw.error().message;
}

}  // namespace
}  // namespace weldcell::kinematics
