// The IK front: ordering by distance, limits, links behind the flange, the DLS fallback for
// chains that are not OPW, and the torch (Tool) with its TCP.
#include <gtest/gtest.h>

#include <fstream>

#include "KinematicsTestUtil.hpp"
#include "common/Units.hpp"
#include "kinematics/DlsSolver.hpp"
#include "kinematics/InverseKinematics.hpp"
#include "kinematics/Tool.hpp"

namespace weldcell::kinematics {
namespace {

TEST(InverseKinematics, SolutionsAreSortedNearestFirst) {
  const RobotModel& m = test::bundledRobot();
  std::mt19937_64 rng(21);
  for (int n = 0; n < 50; ++n) {
    const JointVector q = test::randomConfig(m, rng);
    const JointVector ref = test::randomConfig(m, rng);
    const IkResult r = solveIk(m, forwardKinematics(m, q), &ref);
    ASSERT_TRUE(r.ok());
    for (std::size_t i = 1; i < r.solutions.size(); ++i)
      EXPECT_LE(jointDistance(r.solutions[i - 1], ref), jointDistance(r.solutions[i], ref) + 1e-12);
    // weighted: heavy weight on axis 1 puts solutions with axis 1 near the reference first
    IkOptions o;
    o.weights = Eigen::VectorXd::Ones(6);
    o.weights[0] = 1e6;
    const IkResult w = solveIk(m, forwardKinematics(m, q), &ref, o);
    ASSERT_TRUE(w.ok());
    for (const auto& s : w.solutions) EXPECT_LE(std::abs(w.solutions.front()[0] - ref[0]), std::abs(s[0] - ref[0]) + 1e-9);
  }
}

TEST(InverseKinematics, LinkBehindTheFlangeAndBadArguments) {
  const RobotModel& m = test::bundledRobot();
  JointVector q(6);
  q << 0.1, 0.4, -0.2, 1.0, -0.7, 2.0;
  IkOptions o;
  o.link = m.linkIndex("link_6");
  const IkResult r = solveIk(m, forwardKinematics(m, q, o.link), &q, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT((r.solutions.front() - q).norm(), 1e-9);
  o.link = m.linkIndex("link_3");
  o.solver = IkSolverKind::Opw;
  EXPECT_EQ(solveIk(m, forwardKinematics(m, q, o.link), &q, o).status, IkStatus::InvalidInput);
  const JointVector shortRef = JointVector::Zero(5);
  EXPECT_EQ(solveIk(m, forwardKinematics(m, q), &shortRef).status, IkStatus::InvalidInput);
}

TEST(InverseKinematics, WideLimitsKeepTheTurnsNearTheReference) {
  RobotModel m = test::bundledRobot();
  for (int i : {3, 5}) {
    m.joints[static_cast<std::size_t>(m.activeJoints[static_cast<std::size_t>(i)])].limits.lower = -100;
    m.joints[static_cast<std::size_t>(m.activeJoints[static_cast<std::size_t>(i)])].limits.upper = 100;
  }
  JointVector q(6);
  q << 0.1, 0.3, -0.2, 50.0, 0.8, -70.0;
  const IkResult r = solveIk(m, forwardKinematics(m, q), &q);
  ASSERT_TRUE(r.ok());
  EXPECT_LE(r.solutions.size(), 8u * 9u);
  EXPECT_LT((r.solutions.front() - q).cwiseAbs().maxCoeff(), 1e-9);
}

RobotModel nonOpwRobot() {
  RobotModel m = test::bundledRobot();
  m.opw.reset();
  m.joints[5].T_parent_joint.translation().z() += 0.02;  // axis 6 off the wrist centre
  return m;
}

TEST(DlsIk, SolvesChainsThatAreNotOpw) {
  const RobotModel m = nonOpwRobot();
  std::mt19937_64 rng(5);
  int sourceFound = 0;
  const int trials = 25;
  for (int n = 0; n < trials; ++n) {
    const JointVector q = test::randomConfig(m, rng, 3.0);
    const Pose T = forwardKinematics(m, q);
    // seeded near the answer: converges to it
    JointVector seed = q;
    seed.array() += 0.05;
    const DlsResult d = solveDls(m, T, seed);
    ASSERT_TRUE(d.converged) << d.iterations << " " << d.positionError;
    EXPECT_LT((d.q - q).cwiseAbs().maxCoeff(), 1e-6);
    // the front, with restarts, returns several solutions, all exact
    const IkResult r = solveIk(m, T, &q);
    ASSERT_TRUE(r.ok()) << r.message;
    for (const auto& s : r.solutions) {
      EXPECT_TRUE(m.withinLimits(s));
      const auto e = test::poseDiff(forwardKinematics(m, s), T);
      EXPECT_LT(e.translation, 1e-9);
      EXPECT_LT(e.rotation, 1e-9);
    }
    if ((r.solutions.front() - q).cwiseAbs().maxCoeff() < 1e-6) ++sourceFound;
  }
  EXPECT_EQ(sourceFound, trials);  // seeded with q itself, the nearest is q
}

TEST(DlsIk, IterationBoundedOnUnreachablePoses) {
  const RobotModel m = nonOpwRobot();
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(4, 0, 0);
  DlsOptions o;
  o.maxIterations = 50;
  const DlsResult d = solveDls(m, far, JointVector::Zero(6), o);
  EXPECT_FALSE(d.converged);
  EXPECT_EQ(d.iterations, 50);
  IkOptions io;
  io.dlsRestarts = 3;
  io.dls.maxIterations = 50;
  const IkResult r = solveIk(m, far, nullptr, io);
  EXPECT_EQ(r.status, IkStatus::NotConverged);
  EXPECT_FALSE(r.message.empty());
}

TEST(Tool, SwanNeckTorchLoadsAndItsTcpIsReachable) {
  auto t = loadTool(test::torchFile());
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->name, "swan_neck_torch");
  const double reach = t->T_flange_tcp.translation().norm();
  EXPECT_GT(reach, 0.35);
  EXPECT_LT(reach, 0.45);
  const double bend = units::radToDeg(std::acos(t->T_flange_tcp.linear().col(2).z()));
  EXPECT_GT(bend, 22.0);
  EXPECT_LT(bend, 45.0);
  ASSERT_EQ(t->visuals.size(), 1u);
  ASSERT_TRUE(t->visuals[0].mesh);
  EXPECT_GT(t->visuals[0].mesh->signedVolume(), 0.0);
  // the nozzle tip of the mesh is close to the TCP
  double nearest = 1e9;
  for (const auto& v : t->visuals[0].mesh->vertices) nearest = std::min(nearest, (v - t->T_flange_tcp.translation()).norm());
  EXPECT_LT(nearest, 0.02);
  EXPECT_GE(t->collisions.size(), 2u);

  const RobotModel& m = test::bundledRobot();
  JointVector q(6);
  q << 0.2, 0.5, 0.1, 0.3, 0.9, -0.4;
  const Pose T_base_tcp = tcpPose(forwardKinematics(m, q), *t);
  EXPECT_TRUE(flangePoseForTcp(T_base_tcp, *t).isApprox(forwardKinematics(m, q), 1e-12));
  const IkResult r = solveIkForTcp(m, *t, T_base_tcp, &q);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r.solutions.front() - q).norm(), 1e-9);
}

TEST(Tool, BadToolFilesNameTheFieldAndFile) {
  test::TempDir dir;
  struct Case {
    std::string json, expected;
  };
  const std::vector<Case> cases = {
      {"{", "malformed JSON"},
      {R"({"format": "other", "version": 1})", "'format'"},
      {R"({"format": "weldcell-tool", "version": 7, "T_flange_tcp": {}})", "'version'"},
      {R"({"format": "weldcell-tool", "version": 1})", "'T_flange_tcp' is missing"},
      {R"({"format": "weldcell-tool", "version": 1, "T_flange_tcp": {"xyz": [1, 2]}})", "'T_flange_tcp.xyz'"},
      {R"({"format": "weldcell-tool", "version": 1, "T_flange_tcp": {}, "collision": [{"type": "cylinder", "radius": 0.1}]})",
       "'collision[0].length'"},
      {R"({"format": "weldcell-tool", "version": 1, "T_flange_tcp": {}, "visual": [{"type": "mesh", "file": "none.stl"}]})",
       "'visual[0].file'"},
  };
  for (const auto& c : cases) {
    const auto path = dir / "t.tool.json";
    std::ofstream(path) << c.json;
    auto r = loadTool(path);
    ASSERT_FALSE(r) << c.json;
    EXPECT_NE(r.error().message.find(path.string()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(c.expected), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace weldcell::kinematics
