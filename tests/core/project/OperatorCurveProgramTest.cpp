// The operator's program on the demo cell: the optimiser's choice sampled into a curve and
// followed gives that joint path again (one configuration, within a column); a curve through a
// colliding or out-of-limits column is refused naming the seam position and the state, never
// optimised instead; a lazy and a full map follow alike; the program welds its sections in the
// program order without the skipped ones and follows a stored curve.
#include <gtest/gtest.h>

#include <algorithm>

#include "TestData.hpp"
#include "common/Units.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "project/CellCollision.hpp"
#include "project/ProjectFile.hpp"
#include "project/WeldProgramPlanner.hpp"
#include "weld/CurveFollowing.hpp"

namespace weldcell::project {
namespace {

struct CurveCell {
  CellModel model;
  std::optional<collision::CollisionWorld> world;
};

/// The demo cell loaded once; the tests change its workpiece's program fields (reset each time).
CurveCell& curveDemo() {
  static CurveCell c = [] {
    CurveCell l;
    l.model = loadCellModel(test::demoCellFile()).value();
    l.world = makeCollisionWorld(l.model).value();
    return l;
  }();
  Workpiece& w = c.model.cell.workpiece;
  w.rotationCurves.clear();
  w.programOrder.clear();
  w.skippedSections.clear();
  return c;
}

/// Columns apart on the map's circle.
int columnDistance(const weld::RotationMap& map, int a, int b) {
  const int d = std::abs(a - b);
  return std::min(d, map.rotationCount() - d);
}

constexpr const char* kCurveSection = "b0_saddle_+y";

/// As the follower writes numbers in its messages: one decimal, a trailing ".0" dropped.
std::string curveNumber(double v) {
  std::string s = units::fixedText(v, 1);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

/// The index of the path point at arc length s.
std::size_t pointAt(const weld::WeldPath& path, double s) {
  for (std::size_t k = 0; k < path.points.size(); ++k)
    if (std::abs(path.points[k].station.arcLength - s) < 1e-12) return k;
  ADD_FAILURE() << "no path point at s = " << s;
  return 0;
}

TEST(OperatorCurveProgram, TheOptimisersChoiceSampledAndFollowedIsThatPathAgain) {
  auto& l = curveDemo();
  const int index = findSection(l.model, kCurveSection).value();
  const auto optimised = planSectionWeld(l.model, *l.world, index, 0).value();
  const int n = static_cast<int>(optimised.path.points.size());
  ASSERT_TRUE(optimised.solution.whole(n)) << optimised.solution.message;
  EXPECT_FALSE(optimised.operatorCurve);
  const auto& piece = optimised.solution.pieces.front();
  const weld::RotationCurve curve = weld::curveOf(optimised.path, optimised.map, piece, 5);
  ASSERT_EQ(curve.points.size(), 5u);

  l.model.cell.workpiece.rotationCurves[kCurveSection] = curve;
  const auto followed = planSectionWeld(l.model, *l.world, index, 0).value();
  EXPECT_TRUE(followed.operatorCurve);
  ASSERT_TRUE(followed.solution.whole(n)) << followed.solution.message;
  EXPECT_EQ(followed.solution.message, "follows the operator's rotation curve");
  const auto& f = followed.solution.pieces.front();
  EXPECT_EQ(f.configuration, piece.configuration);
  int apart = 0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // the curve's own column at every point, and within one of the optimiser's
    EXPECT_EQ(f.rotationIndex[k], weld::nearestColumn(followed.map, curve.at(followed.path.points[k].station.arcLength)));
    EXPECT_LE(columnDistance(followed.map, f.rotationIndex[k], piece.rotationIndex[k]), 1) << "point " << i;
    apart += f.rotationIndex[k] != piece.rotationIndex[k];
    EXPECT_FALSE(l.world->firstCollision(f.q[k]).has_value()) << "point " << i;
  }
  // at the curve's control points the columns are the optimiser's
  for (const auto& p : curve.points) {
    const std::size_t k = pointAt(followed.path, p.arcLength);
    EXPECT_EQ(f.rotationIndex[k], piece.rotationIndex[k]) << "s = " << p.arcLength;
    for (Eigen::Index j = 0; j < f.q[k].size(); ++j)  // the same solution, up to whole turns of axes 4 and 6
      EXPECT_LT(std::abs(std::remainder(f.q[k][j] - piece.q[k][j], 2.0 * units::kPi)), 1e-9) << "s = " << p.arcLength << " joint " << j;
  }
  EXPECT_LT(apart, n) << "mostly the optimiser's columns";
}

TEST(OperatorCurveProgram, ACurveThroughAnUnusableColumnIsRefusedWithThePositionAndTheState) {
  auto& l = curveDemo();
  const int index = findSection(l.model, kCurveSection).value();
  WeldProgramOptions full;
  full.fullMaps = true;
  const auto mapped = planSectionWeld(l.model, *l.world, index, 0, full).value();
  // a column that some point cannot use: colliding, else out of limits
  int column = -1, point = -1;
  for (const weld::CellState wanted : {weld::CellState::Colliding, weld::CellState::OutOfLimits}) {
    for (int j = 0; j < mapped.map.rotationCount() && column < 0; ++j) {
      int first = -1;
      for (int i = 0; i < mapped.map.pointCount && first < 0; ++i)
        if (mapped.map.at(i, j).state != weld::CellState::Reachable) first = i;
      if (first >= 0 && mapped.map.at(first, j).state == wanted) {
        column = j;
        point = first;
      }
    }
    if (column >= 0) break;
  }
  ASSERT_GE(column, 0) << "the demo section has a colliding or out-of-limits rotation";
  const weld::MapCell& bad = mapped.map.at(point, column);
  std::string state(weld::toString(bad.state));
  std::replace(state.begin(), state.end(), '_', ' ');
  const double s_mm = units::mToMm(mapped.path.points[static_cast<std::size_t>(point)].station.arcLength);
  const double deg = units::radToDeg(mapped.map.rotations[static_cast<std::size_t>(column)]);
  const std::string expected = "rotation curve: at s = " + curveNumber(s_mm) + " mm the rotation " + curveNumber(deg) + " deg is " + state;

  weld::RotationCurve constant;
  constant.points = {{0.0, mapped.map.rotations[static_cast<std::size_t>(column)]}};
  l.model.cell.workpiece.rotationCurves[kCurveSection] = constant;
  for (const bool fullMaps : {true, false}) {
    WeldProgramOptions o;
    o.fullMaps = fullMaps;
    const auto w = planSectionWeld(l.model, *l.world, index, 0, o).value();
    EXPECT_TRUE(w.operatorCurve);
    EXPECT_TRUE(w.solution.pieces.empty()) << "never optimised instead";
    ASSERT_EQ(w.solution.gaps.size(), 1u);
    EXPECT_EQ(w.solution.gaps[0].first, 0);
    EXPECT_EQ(w.solution.gaps[0].last, mapped.map.pointCount - 1);
    EXPECT_EQ(w.solution.gaps[0].reason.rfind(expected, 0), 0u) << w.solution.gaps[0].reason << "\nexpected " << expected;
    if (bad.state == weld::CellState::Colliding && !bad.contact.empty()) {
      EXPECT_NE(w.solution.gaps[0].reason.find("(" + bad.contact + ")"), std::string::npos) << w.solution.gaps[0].reason;
    }
  }
  // the program names the section and the reason, and plans nothing further
  WeldProgramOptions one;
  one.sections = {kCurveSection};
  const auto plan = planWeldProgram(l.model, *l.world, one).value();
  EXPECT_FALSE(plan.ok);
  EXPECT_TRUE(plan.transitions.empty());
  EXPECT_EQ(plan.message.rfind(std::string(kCurveSection) + ": not welded from 0.0 to ", 0), 0u) << plan.message;
  EXPECT_NE(plan.message.find(expected), std::string::npos) << plan.message;
}

TEST(OperatorCurveProgram, ALazyAndAFullMapFollowTheSameCurveAlike) {
  auto& l = curveDemo();
  const int index = findSection(l.model, "b1_crown_toe").value();
  const auto optimised = planSectionWeld(l.model, *l.world, index, 0).value();
  ASSERT_FALSE(optimised.solution.pieces.empty()) << optimised.solution.message;
  const weld::RotationCurve sampled = weld::curveOf(optimised.path, optimised.map, optimised.solution.pieces.front(), 3);
  weld::RotationCurve bent = sampled;
  // the operator's own bend, far off the optimiser's: through cells no solution can use (a
  // gentle bend is followed: the joint path is solved at the curve's own rotation)
  bent.points[1].rotation += units::degToRad(150.0);
  int followedCount = 0;
  for (const auto& curve : {sampled, bent}) {
    l.model.cell.workpiece.rotationCurves["b1_crown_toe"] = curve;
    WeldProgramOptions full;
    full.fullMaps = true;
    const auto a = planSectionWeld(l.model, *l.world, index, 0).value();
    const auto b = planSectionWeld(l.model, *l.world, index, 0, full).value();
    EXPECT_TRUE(a.operatorCurve && b.operatorCurve);
    EXPECT_EQ(a.solution.message, b.solution.message);
    ASSERT_EQ(a.solution.pieces.size(), b.solution.pieces.size()) << a.solution.message << " | " << b.solution.message;
    ASSERT_EQ(a.solution.gaps.size(), b.solution.gaps.size());
    for (std::size_t k = 0; k < a.solution.gaps.size(); ++k) EXPECT_EQ(a.solution.gaps[k].reason, b.solution.gaps[k].reason);
    if (a.solution.pieces.empty()) continue;
    ++followedCount;
    const auto& pa = a.solution.pieces.front();
    const auto& pb = b.solution.pieces.front();
    EXPECT_EQ(pa.configuration, pb.configuration);
    EXPECT_EQ(pa.rotationIndex, pb.rotationIndex);
    ASSERT_EQ(pa.q.size(), pb.q.size());
    for (std::size_t k = 0; k < pa.q.size(); ++k) EXPECT_TRUE(pa.q[k].isApprox(pb.q[k], 1e-12)) << "point " << k;
    EXPECT_NEAR(pa.cost, pb.cost, 1e-9);
  }
  EXPECT_EQ(followedCount, 1) << "the sampled curve is followed, the bent one refused";
}

TEST(OperatorCurveProgram, ProgramSectionsFollowTheOrderLeaveOutTheSkippedAndIgnoreUnknownIds) {
  auto& l = curveDemo();
  std::vector<std::string> all;
  for (const auto& s : l.model.sections) all.push_back(sectionId(s));
  EXPECT_EQ(programSections(l.model), all) << "no order, nothing skipped: the sections' own order";
  Workpiece& w = l.model.cell.workpiece;
  w.programOrder = {"b1_saddle_-y", "b9_nowhere", "b0_crown_toe", "b1_saddle_-y"};
  w.skippedSections = {"b0_crown_heel", "b1_crown_heel", "b9_nowhere"};
  std::vector<std::string> expected = {"b1_saddle_-y", "b0_crown_toe"};
  for (const auto& id : all)
    if (id != "b1_saddle_-y" && id != "b0_crown_toe" && id != "b0_crown_heel" && id != "b1_crown_heel") expected.push_back(id);
  EXPECT_EQ(programSections(l.model), expected);
  for (const auto& id : all) w.skippedSections.insert(id);
  EXPECT_TRUE(programSections(l.model).empty());
  const auto none = planWeldProgram(l.model, *l.world);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("the weld program has no section to weld: all 8 are skipped"), std::string::npos)
      << none.error().message;
}

TEST(OperatorCurveProgram, TheProgramWeldsInItsOrderWithoutTheSkippedAndFollowsAStoredCurve) {
  auto& l = curveDemo();
  // the curve: the optimiser's choice on b0_saddle_+y, bent by a column in the middle
  const int index = findSection(l.model, kCurveSection).value();
  const auto optimised = planSectionWeld(l.model, *l.world, index, 0).value();
  weld::RotationCurve curve = weld::curveOf(optimised.path, optimised.map, optimised.solution.pieces.front(), 5);
  curve.points[2].rotation += units::degToRad(5.0);
  Workpiece& w = l.model.cell.workpiece;
  w.rotationCurves[kCurveSection] = curve;
  w.programOrder = {"b1_crown_toe", kCurveSection};
  for (const auto& s : l.model.sections)
    if (const std::string id = sectionId(s); id != "b1_crown_toe" && id != kCurveSection) w.skippedSections.insert(id);
  const auto plan = planWeldProgram(l.model, *l.world).value();
  ASSERT_TRUE(plan.ok) << plan.message;
  ASSERT_EQ(plan.program.sections.size(), 2u);
  EXPECT_EQ(plan.program.sections[0].name, "b1_crown_toe");
  EXPECT_EQ(plan.program.sections[1].name, kCurveSection);
  ASSERT_EQ(plan.welds.size(), 2u);
  EXPECT_FALSE(plan.welds[0].operatorCurve);
  const SectionWeld& followed = plan.welds[1];
  EXPECT_TRUE(followed.operatorCurve);
  ASSERT_TRUE(followed.solution.whole(static_cast<int>(followed.path.points.size()))) << followed.solution.message;
  const auto& piece = followed.solution.pieces.front();
  for (std::size_t k = 0; k < followed.path.points.size(); ++k)
    EXPECT_EQ(piece.rotationIndex[k], weld::nearestColumn(followed.map, curve.at(followed.path.points[k].station.arcLength)))
        << "point " << k;
  // the welded targets are the path's points at the rotation the followed joints were solved
  // at (the curve's own, where it lies between columns), and the joints reach exactly them
  const weld::ProgramSegment* weldSegment = nullptr;
  for (const auto& seg : plan.program.segments)
    if (seg.kind == weld::SegmentKind::Weld && seg.section == 1) weldSegment = &seg;
  ASSERT_NE(weldSegment, nullptr);
  ASSERT_EQ(weldSegment->targets.size(), followed.path.points.size());
  const geometry::Pose T_part_base = plan.program.T_base_part.inverse();
  for (std::size_t k = 0; k < weldSegment->targets.size(); ++k) {
    const double phi = weld::pieceRotation(followed.map, piece, k);
    const Eigen::Matrix3d R = followed.path.points[k].T_part_tcp.linear() * Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((weldSegment->targets[k].T_part_tcp.linear() - R).norm(), 1e-9) << "point " << k;
    EXPECT_TRUE(weldSegment->targets[k].q.isApprox(piece.q[k])) << "point " << k;
    const geometry::Pose reached = T_part_base * kinematics::forwardKinematics(l.model.robot, piece.q[k]) * l.model.tool.T_flange_tcp;
    EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * R).angle(), 1e-6) << "point " << k;
  }
}

}  // namespace
}  // namespace weldcell::project

namespace weldcell::project {
namespace {

TEST(OperatorCurveProgram, AGentleBendIsWeldedAtTheCurvesOwnRotationWithinTheStepBound) {
  auto& l = curveDemo();
  const int index = findSection(l.model, "b0_crown_heel").value();
  const auto optimised = planSectionWeld(l.model, *l.world, index, 0).value();
  ASSERT_FALSE(optimised.solution.pieces.empty()) << optimised.solution.message;
  weld::RotationCurve bent = weld::curveOf(optimised.path, optimised.map, optimised.solution.pieces.front(), 5);
  bent.points[2].rotation += units::degToRad(12.0);  // between two columns most of the way
  l.model.cell.workpiece.rotationCurves["b0_crown_heel"] = bent;
  const auto w = planSectionWeld(l.model, *l.world, index, 0).value();
  ASSERT_TRUE(w.operatorCurve);
  ASSERT_EQ(w.solution.pieces.size(), 1u) << w.solution.message;
  const auto& piece = w.solution.pieces.front();
  ASSERT_EQ(piece.q.size(), w.path.points.size());
  // FK of every followed configuration is the path's pose turned by the curve's rotation there
  const geometry::Pose T_base_part = l.model.cell.robot.T_world_base.inverse() * l.model.cell.workpiece.T_world_part;
  const weld::OptimiserSettings bound;
  for (std::size_t i = 0; i < piece.q.size(); ++i) {
    const auto& p = w.path.points[i];
    const geometry::Pose want =
        T_base_part * p.T_part_tcp * Eigen::AngleAxisd(bent.at(p.station.arcLength), Eigen::Vector3d::UnitZ());
    const geometry::Pose got = kinematics::forwardKinematics(l.model.robot, piece.q[i]) * l.model.tool.T_flange_tcp;
    EXPECT_LT((got.translation() - want.translation()).norm(), 1e-6) << "point " << i;
    EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * want.linear()).angle(), 1e-6) << "point " << i;
    if (i == 0) continue;
    const double mm = 1e3 * (p.station.arcLength - w.path.points[i - 1].station.arcLength);
    EXPECT_LE((piece.q[i] - piece.q[i - 1]).cwiseAbs().maxCoeff(), bound.maxJointStepPerMm * mm + 1e-9) << "point " << i;
  }
}

}  // namespace
}  // namespace weldcell::project
