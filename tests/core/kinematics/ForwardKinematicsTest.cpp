// Forward kinematics of the bundled robot against hand-computed poses; the Jacobian against
// finite differences.
#include <gtest/gtest.h>

#include "KinematicsTestUtil.hpp"
#include "common/Units.hpp"
#include "kinematics/Jacobian.hpp"

namespace weldcell::kinematics {
namespace {

using units::degToRad;

JointVector joints(const std::vector<double>& degrees) {
  JointVector q(static_cast<Eigen::Index>(degrees.size()));
  Eigen::Index i = 0;
  for (double d : degrees) q[i++] = degToRad(d);
  return q;
}

struct HandPose {
  std::vector<double> q;
  Eigen::Vector3d position;
  Eigen::Vector3d toolZ;  // the flange's z axis in the base frame
};

TEST(ForwardKinematics, BundledRobotMatchesHandComputedPoses) {
  const RobotModel& m = test::bundledRobot();
  // a1 = 0.150, c1 = 0.445, c2 = 0.700, a2 = -0.115 (axis 4 above axis 3), c3 = 0.795, c4 = 0.085
  const std::vector<HandPose> cases = {
      {{0, 0, 0, 0, 0, 0}, {1.030, 0, 1.260}, {1, 0, 0}},
      {{90, 0, 0, 0, 0, 0}, {0, 1.030, 1.260}, {0, 1, 0}},
      {{0, 90, 0, 0, 0, 0}, {0.965, 0, -0.435}, {0, 0, -1}},   // upper arm forward, forearm down
      {{0, 0, -90, 0, 0, 0}, {0.035, 0, 2.025}, {0, 0, 1}},    // forearm straight up
      {{0, 0, 0, 0, 90, 0}, {0.945, 0, 1.175}, {0, 0, -1}},    // torch pointing down
      {{0, 0, 0, 90, 90, 0}, {0.945, 0.085, 1.260}, {0, 1, 0}},  // wrist rolled, then bent sideways
  };
  for (const auto& c : cases) {
    const Pose T = forwardKinematics(m, joints(c.q));
    EXPECT_LT((T.translation() - c.position).norm(), 1e-12) << T.translation().transpose();
    EXPECT_LT((T.linear().col(2) - c.toolZ).norm(), 1e-12) << T.linear().col(2).transpose();
  }
  // axis 6 rolls the flange about its own z: the position stays
  const Pose a = forwardKinematics(m, joints({10, 20, -30, 40, 50, 0}));
  const Pose b = forwardKinematics(m, joints({10, 20, -30, 40, 50, 77}));
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-12);
  EXPECT_LT((a.linear().col(2) - b.linear().col(2)).norm(), 1e-12);
}

TEST(ForwardKinematics, AllLinksAgreeWithSingleLinkQueries) {
  const RobotModel& m = test::bundledRobot();
  std::mt19937_64 rng(3);
  const JointVector q = test::randomConfig(m, rng);
  std::vector<Pose> all;
  forwardKinematicsAll(m, q, all);
  ASSERT_EQ(all.size(), m.links.size());
  for (int l = 0; l < static_cast<int>(m.links.size()); ++l)
    EXPECT_TRUE(all[static_cast<std::size_t>(l)].isApprox(forwardKinematics(m, q, l), 1e-12)) << l;
}

TEST(ForwardKinematics, CheckedVariantNamesTheBadJoint) {
  const RobotModel& m = test::bundledRobot();
  auto bad = forwardKinematicsChecked(m, joints({0, 0, 100, 0, 0, 0}));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("joint_3"), std::string::npos) << bad.error().message;
  JointVector nan = JointVector::Zero(6);
  nan[4] = std::nan("");
  auto n = forwardKinematicsChecked(m, nan);
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("joint_5"), std::string::npos);
  EXPECT_FALSE(forwardKinematicsChecked(m, JointVector::Zero(5)));
}

TEST(Jacobian, MatchesFiniteDifferencesAtTipAndLinks) {
  const RobotModel& m = test::bundledRobot();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = test::randomConfig(m, rng, 3.0);
    for (int link : {-1, 3, m.linkIndex("link_6")}) {
      const Eigen::Vector3d p(0.01, 0.02, 0.3);
      const Jacobian J = geometricJacobian(m, q, link, p);
      const double h = 1e-6;
      for (int i = 0; i < m.dof(); ++i) {
        JointVector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Pose Tp = forwardKinematics(m, qp, link), Tm = forwardKinematics(m, qm, link);
        const Eigen::Vector3d v = (Tp * p - Tm * p) / (2 * h);
        const Eigen::AngleAxisd w(Tp.linear() * Tm.linear().transpose());
        EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7) << "link " << link << " joint " << i;
        EXPECT_LT((J.col(i).tail<3>() - w.angle() * w.axis() / (2 * h)).norm(), 1e-7) << "link " << link << " joint " << i;
      }
    }
  }
}

TEST(Jacobian, LosesRankAtTheWristSingularity) {
  const RobotModel& m = test::bundledRobot();
  EXPECT_LT(inverseConditionNumber(geometricJacobian(m, joints({0, 10, -20, 30, 0, 10}))), 1e-9);
  EXPECT_GT(inverseConditionNumber(geometricJacobian(m, joints({0, 10, -20, 30, 40, 10}))), 1e-3);
}

}  // namespace
}  // namespace weldcell::kinematics
