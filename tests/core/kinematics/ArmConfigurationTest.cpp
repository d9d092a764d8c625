// The arm configuration (IK branch) and ABB confdata of the bundled IRB 2600 class arm:
// hand-made configurations of each branch, an independent reference from the URDF's link
// frames, 8 distinct cfx among the analytic solutions of a pose, and the controller's round
// trip robtarget + confdata -> joint solution.
#include <gtest/gtest.h>

#include <set>

#include "KinematicsTestUtil.hpp"
#include "common/Units.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/InverseKinematics.hpp"

namespace weldcell::kinematics {
namespace {

using units::degToRad;

JointVector q6(double a, double b, double c, double d, double e, double f) {
  JointVector q(6);
  q << a, b, c, d, e, f;
  return q;
}

/// Independent reference from the URDF's link frames: the wrist centre is link_5's origin;
/// forward is link_1's x; the lower arm runs from link_2's origin (axis 2) to link_3's (axis 3)
/// with its forward normal link_2's x.
ArmConfiguration fromLinkFrames(const RobotModel& m, const JointVector& q) {
  std::vector<Pose> T;
  forwardKinematicsAll(m, q, T);
  const auto o = [&](const char* link) { return T[static_cast<std::size_t>(m.linkIndex(link))]; };
  const Eigen::Vector3d C = o("link_5").translation();
  const Eigen::Vector3d forward = o("link_1").linear().col(0);
  const Eigen::Vector3d P2 = o("link_2").translation();
  ArmConfiguration c;
  c.wristBehindAxis1 = (C - o("link_1").translation()).dot(forward) < 0.0;
  c.wristBehindLowerArm = (C - P2).dot(o("link_2").linear().col(0)) < 0.0;
  c.axis5Negative = q[4] < 0.0;
  return c;
}

TEST(ArmConfiguration, ZeroIsCfx0AndTheQuadrants) {
  const RobotModel& m = test::bundledRobot();
  ASSERT_TRUE(m.opw.has_value());
  const auto cd = abbConfData(m, JointVector::Zero(6));
  ASSERT_TRUE(cd.ok()) << cd.error().message;
  EXPECT_EQ(*cd, (std::array<int, 4>{0, 0, 0, 0}));
  EXPECT_EQ(quadrant(0.0), 0);
  EXPECT_EQ(quadrant(-1e-12), 0) << "within the tolerance of the border";
  EXPECT_EQ(quadrant(degToRad(89.9)), 0);
  EXPECT_EQ(quadrant(degToRad(90.0)), 1);
  EXPECT_EQ(quadrant(degToRad(-0.1)), -1);
  EXPECT_EQ(quadrant(degToRad(-90.1)), -2);
  EXPECT_EQ(quadrant(degToRad(179.0)), 1);
  EXPECT_EQ(quadrant(degToRad(-180.0)), -2);
  EXPECT_EQ(quadrant(degToRad(370.0)), 4);
  EXPECT_EQ(quadrant(degToRad(-370.0)), -5);
  const auto c = abbConfData(m, q6(degToRad(135), 0, 0, degToRad(-100), degToRad(20), degToRad(300)));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(*c, (std::array<int, 4>{1, -2, 3, 0}));
}

TEST(ArmConfiguration, HandMadeConfigurationsOfEachBranch) {
  const RobotModel& m = test::bundledRobot();
  struct Case {
    JointVector q;
    int cfx;
  };
  // IRB 2600: the elbow is behind the lower arm when q3 < -81.8 deg (atan(115/795) past -90);
  // q2 = -86 deg leans the arm back past axis 1
  const Case cases[] = {
      {q6(0, 0, 0, 0, degToRad(30), 0), 0},
      {q6(0, 0, 0, 0, degToRad(-30), 0), 1},
      {q6(0, degToRad(34), degToRad(-115), 0, degToRad(30), 0), 2},
      {q6(0, degToRad(34), degToRad(-115), 0, degToRad(-30), 0), 3},
      {q6(0, degToRad(-86), 0, 0, degToRad(30), 0), 4},
      {q6(0, degToRad(-86), 0, 0, degToRad(-30), 0), 5},
      {q6(0, degToRad(-86), degToRad(-115), 0, degToRad(30), 0), 6},
      {q6(0, degToRad(-86), degToRad(-115), 0, degToRad(-30), 0), 7},
      {q6(degToRad(150), degToRad(-86), degToRad(-115), degToRad(200), degToRad(-30), degToRad(-200)), 7},  // axis 1 turned: same branch
      {q6(degToRad(-120), degToRad(34), degToRad(-115), 0, degToRad(30), 0), 2},
  };
  for (const auto& c : cases) {
    const auto a = armConfiguration(m, c.q);
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_EQ(a->cfx(), c.cfx) << "q = " << c.q.transpose() << ": " << a->describe();
    EXPECT_EQ(*a, fromLinkFrames(m, c.q)) << "q = " << c.q.transpose();
  }
  EXPECT_EQ(armConfiguration(m, q6(0, degToRad(-86), degToRad(-115), 0, degToRad(-30), 0))->describe(), "back/back/-");
}

TEST(ArmConfiguration, AgreesWithTheLinkFramesOnRandomConfigurations) {
  const RobotModel& m = test::bundledRobot();
  std::mt19937_64 rng(7);
  std::set<int> seen;
  for (int n = 0; n < 500; ++n) {
    const JointVector q = test::randomConfig(m, rng);
    const auto a = armConfiguration(m, q);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(*a, fromLinkFrames(m, q)) << "q = " << q.transpose();
    seen.insert(a->cfx());
  }
  EXPECT_EQ(seen.size(), 8u) << "random configurations within the limits visit every branch";
}

TEST(ArmConfiguration, ErrorsForBadInput) {
  RobotModel m = test::bundledRobot();
  EXPECT_FALSE(armConfiguration(m, JointVector::Zero(5)).ok());
  JointVector bad = JointVector::Zero(6);
  bad[2] = std::nan("");
  EXPECT_FALSE(armConfiguration(m, bad).ok());
  m.opw.reset();
  const auto r = abbConfData(m, JointVector::Zero(6));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("OPW"), std::string::npos);
}

/// The bundled arm with limits wide enough for all 8 analytic solutions of most poses.
RobotModel wideArm() {
  RobotModel m = test::bundledRobot();
  for (int i = 0; i < 3; ++i) {
    auto& l = m.joints[static_cast<std::size_t>(m.activeJoints[static_cast<std::size_t>(i)])].limits;
    l.lower = -units::kPi;
    l.upper = units::kPi;
  }
  auto& l5 = m.joints[static_cast<std::size_t>(m.activeJoints[4])].limits;
  l5.lower = -units::kPi;
  l5.upper = units::kPi;
  return m;
}

TEST(ArmConfiguration, TheSolutionsOfAPoseHaveDistinctCfx) {
  std::mt19937_64 rng(11);
  IkOptions noTurns;
  noTurns.includeTurns = false;
  const RobotModel wide = wideArm();
  for (const bool isWide : {false, true}) {
    const RobotModel& m = isWide ? wide : test::bundledRobot();
    int eight = 0;
    for (int n = 0; n < 100; ++n) {
      const JointVector q = test::randomConfig(m, rng, units::kPi);
      const IkResult r = solveIk(m, forwardKinematics(m, q), &q, noTurns);
      ASSERT_TRUE(r.ok());
      if (r.status == IkStatus::Singular) continue;
      std::set<int> cfx;
      for (const auto& s : r.solutions) cfx.insert(armConfiguration(m, s)->cfx());
      EXPECT_EQ(cfx.size(), r.solutions.size()) << "q = " << q.transpose();
      if (r.solutions.size() == 8) ++eight;
    }
    if (isWide) {
      EXPECT_GT(eight, 50) << "the wide arm reaches most poses in all 8 branches";
    }
  }
}

/// What the controller does with a robtarget: among the IK solutions of the pose, the one
/// whose [cf1, cf4, cf6, cfx] match.
TEST(ArmConfiguration, ConfDataPicksTheOriginalSolutionBack) {
  const RobotModel& m = test::bundledRobot();
  std::mt19937_64 rng(3);
  int checked = 0;
  for (int n = 0; n < 300; ++n) {
    const JointVector q = test::randomConfig(m, rng);
    if (std::abs(std::sin(q[4])) < 1e-3) continue;  // wrist singular: q4/q6 split undetermined
    const Pose T = forwardKinematics(m, q);
    const auto conf = abbConfData(m, q).value();
    const IkResult r = solveIk(m, T);  // no `near`: the controller only has the robtarget
    ASSERT_TRUE(r.ok());
    std::vector<JointVector> matching;
    for (const auto& s : r.solutions)
      if (abbConfData(m, s).value() == conf) matching.push_back(s);
    ASSERT_EQ(matching.size(), 1u) << "q = " << q.transpose();
    EXPECT_LT((matching.front() - q).cwiseAbs().maxCoeff(), 1e-6) << "q = " << q.transpose();
    const auto d = test::poseDiff(forwardKinematics(m, matching.front()), T);
    EXPECT_LT(d.translation, 1e-9);
    EXPECT_LT(d.rotation, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

}  // namespace
}  // namespace weldcell::kinematics
