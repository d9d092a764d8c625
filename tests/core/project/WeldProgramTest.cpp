// The weld program on real cells (the bundled demo cell's robot, torch, bench and fixtures with
// the workpiece set per test): every weld point's TCP on the analytic seam moved back by the
// stand-off, the torch axis on its rule, one arm configuration and bounded joint steps inside a
// weld, the weld speed held by the timed trajectory, the whole program densely checked; a Y
// joint's acute heel reported with its span and reason; bad input named and nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "RapidSyntax.hpp"
#include "TestData.hpp"
#include "common/Units.hpp"
#include "export/WeldProgramRapid.hpp"
#include "geometry/SeamGeometry.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/ForwardKinematics.hpp"
#include "project/CellCollision.hpp"
#include "project/ProjectFile.hpp"
#include "project/WeldJob.hpp"

namespace weldcell::project {
namespace {

using units::degToRad;

Cell demoCellFile() {
  return loadProject(test::sourceDir() / "projects/tky-demo/tky-demo.wcell").value();
}

/// The demo cell with its workpiece replaced by `joint`, rolled `rollDeg` about the chord on the saddles.
Cell cellWith(const geometry::TubularJointParameters& joint, double rollDeg) {
  Cell cell = demoCellFile();
  cell.workpiece.joint = joint;
  cell.goals.clear();
  const Eigen::Vector3d rpy = geometry::rpyFromRotation(cell.workpiece.T_world_part.linear());
  cell.workpiece.T_world_part.linear() = geometry::rotationFromRpy(degToRad(rollDeg), rpy.y(), rpy.z());
  return cell;
}

geometry::TubularJointParameters tJoint() {
  auto p = geometry::TubularJointParameters::defaults(geometry::TubularJointType::T);
  p.chordLength = 1.6;
  p.braces[0].length = 0.5;
  return p;
}

geometry::TubularJointParameters y30() {
  auto p = geometry::TubularJointParameters::defaults(geometry::TubularJointType::Y);
  p.chordLength = 1.6;
  p.braces[0].angle = degToRad(30.0);
  p.braces[0].length = 0.9;  // a 30 deg brace needs 0.74 m to clear its heel
  return p;
}

struct Loaded {
  CellModel model;
  std::optional<collision::CollisionWorld> world;
};

Loaded load(const Cell& cell) {
  Loaded l;
  l.model = loadCellModel(cell).value();
  l.world = makeCollisionWorld(l.model).value();
  return l;
}

/// The checks every welded piece must pass, against the analytic seam and forward kinematics.
void expectWeldedAsTheProcedureSays(const CellModel& m, const SectionWeld& w) {
  const auto& proc = m.cell.workpiece.procedureFor(w.id);
  const auto axes = geometry::resolveBraces(*m.cell.workpiece.joint).value();
  const auto& axis = axes[static_cast<std::size_t>(m.sections[static_cast<std::size_t>(w.section)].brace)];
  const double R = 0.5 * m.cell.workpiece.joint->chordOuterDiameter;
  const geometry::Pose T_part_base = (m.cell.robot.T_world_base.inverse() * m.cell.workpiece.T_world_part).inverse();
  for (const auto& piece : w.solution.pieces) {
    const auto conf = kinematics::armConfiguration(m.robot, piece.q.front()).value();
    for (int i = piece.first; i <= piece.last; ++i) {
      const auto& q = piece.q[static_cast<std::size_t>(i - piece.first)];
      const auto& st = w.path.points[static_cast<std::size_t>(i)].station;
      const geometry::Pose T_part_tcp = T_part_base * kinematics::forwardKinematics(m.robot, q) * m.tool.T_flange_tcp;
      const geometry::SeamPoint sp = geometry::seamPoint(axis, axis.outerRadius, R, st.point.t);  // the analytic seam
      const Eigen::Vector3d z = T_part_tcp.linear().col(2);
      // the TCP on the seam moved back by the stand-off along the torch axis
      EXPECT_LT((T_part_tcp.translation() - (sp.position - proc.standoff * z)).norm(), 1e-4) << w.id << " point " << i;
      // the torch axis: pushed by the travel angle, its projection across the seam bisecting Psi
      EXPECT_NEAR(std::asin(std::clamp(z.dot(sp.tangent), -1.0, 1.0)), proc.travelAngle, degToRad(0.2));
      const Eigen::Vector3d across = (z - z.dot(sp.tangent) * sp.tangent).normalized();
      EXPECT_NEAR(std::acos(-across.dot(sp.chordNormal)), std::acos(-across.dot(sp.braceNormal)), degToRad(0.2));
      // one arm configuration, joint steps within the bound per mm
      EXPECT_EQ(kinematics::armConfiguration(m.robot, q).value(), conf) << w.id << " point " << i;
      if (i > piece.first) {
        const double ds_mm = 1e3 * (st.arcLength - w.path.points[static_cast<std::size_t>(i - 1)].station.arcLength);
        const auto& prev = piece.q[static_cast<std::size_t>(i - 1 - piece.first)];
        EXPECT_LE((q - prev).cwiseAbs().maxCoeff(), WeldProgramOptions{}.optimiser.maxJointStepPerMm * ds_mm + 1e-12);
      }
    }
  }
}

/// The TCP speed of the timed program inside every weld segment (ramps excluded): the procedure's.
void expectWeldSpeedHeld(const CellModel& m, const weld::WeldProgram& prog) {
  int samples = 0;
  for (const auto& seg : prog.segments) {
    if (seg.kind != weld::SegmentKind::Weld) continue;
    const double ramp = seg.speed / WeldProgramOptions{}.tcpAcceleration;
    const auto& pts = prog.trajectory.points;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      if (pts[k - 1].t < seg.tStart + ramp + 1e-9 || pts[k].t > seg.tEnd - ramp - 1e-9) continue;
      const double d = (m.tcpInWorld(pts[k].q).translation() - m.tcpInWorld(pts[k - 1].q).translation()).norm();
      EXPECT_NEAR(d / (pts[k].t - pts[k - 1].t), seg.speed, 0.02 * seg.speed) << seg.name << " t " << pts[k].t;
      ++samples;
    }
  }
  EXPECT_GT(samples, 100);
}

TEST(WeldProgram, TJointWeldedAsTheProcedureSays) {
  auto l = load(cellWith(tJoint(), -25.0));
  WeldProgramOptions o;
  auto plan = planWeldProgram(l.model, *l.world, o);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_FALSE(plan->welds.empty());
  for (const auto& w : plan->welds) {
    EXPECT_TRUE(w.solution.gaps.empty()) << w.id << ": " << w.solution.message;
    expectWeldedAsTheProcedureSays(l.model, w);
  }
  ASSERT_TRUE(plan->ok) << plan->message;
  EXPECT_TRUE(plan->program.check.passed) << plan->program.check.summary();
  EXPECT_TRUE(plan->program.speedIssues.empty());
  expectWeldSpeedHeld(l.model, plan->program);
  // approach -> weld -> retract per piece, transitions between, from and back to home
  const auto& segs = plan->program.segments;
  EXPECT_EQ(segs.front().kind, weld::SegmentKind::Transition);
  EXPECT_EQ(segs.back().kind, weld::SegmentKind::Transition);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    if (segs[k].kind != weld::SegmentKind::Weld) continue;
    EXPECT_EQ(segs[k - 1].kind, weld::SegmentKind::Approach);
    EXPECT_EQ(segs[k + 1].kind, weld::SegmentKind::Retract);
    EXPECT_NEAR(segs[k].speed, l.model.cell.workpiece.procedure.travelSpeed, 1e-12);
  }
  EXPECT_TRUE(plan->program.trajectory.points.front().q.isApprox(l.model.home));
  EXPECT_TRUE(plan->program.trajectory.points.back().q.isApprox(l.model.home));
}

TEST(WeldProgram, AcuteHeelOfAThirtyDegreeYIsReportedWithItsSpanAndReason) {
  auto l = load(cellWith(y30(), 0.0));
  const int heel = findSection(l.model, "b0_crown_heel").value();
  WeldProgramOptions o;
  o.fullMaps = true;
  auto w = planSectionWeld(l.model, *l.world, heel, 0, o);
  ASSERT_TRUE(w.ok()) << w.error().message;
  double psiMin = 1e9;
  for (const auto& p : w->path.points) psiMin = std::min(psiMin, p.station.psi);
  EXPECT_LT(psiMin, degToRad(40.0));
  EXPECT_NEAR(psiMin, degToRad(30.0), degToRad(0.5));  // at the crown heel Psi is the brace angle
  EXPECT_EQ(w->path.points[w->path.points.size() / 2].station.zone, geometry::AwsZone::Heel);
  ASSERT_FALSE(w->solution.gaps.empty()) << w->solution.message;
  const auto& gap = w->solution.gaps.front();
  // the gap covers the crown heel, the middle of the section
  EXPECT_LT(gap.sFrom, 0.5 * w->path.length());
  EXPECT_GT(gap.sTo, 0.5 * w->path.length());
  EXPECT_NE(gap.reason.find("tool - workpiece"), std::string::npos) << gap.reason;
  // the whole program is refused naming the section and the span; nothing is written
  test::TempDir dir;
  WeldJobOptions job;
  job.program.sections = {"b0_crown_heel"};
  job.outDir = dir.path();
  auto r = runWeldJob(l.model, job);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->plan.ok);
  EXPECT_NE(r->plan.message.find("b0_crown_heel: not welded from "), std::string::npos) << r->plan.message;
  EXPECT_TRUE(r->written.empty());
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(WeldProgram, TheLazyCollisionCheckFindsWhatTheFullMapFinds) {
  // The program checks collisions only where the optimal path goes; weld-path checks every cell.
  // On every section of the demo cell both give pieces of the same extent and cost, collision-free.
  auto l = load(demoCellFile());
  for (int i = 0; i < static_cast<int>(l.model.sections.size()); ++i) {
    WeldProgramOptions lazy, full;
    full.fullMaps = true;
    const auto a = planSectionWeld(l.model, *l.world, i, 0, lazy).value();
    const auto b = planSectionWeld(l.model, *l.world, i, 0, full).value();
    ASSERT_EQ(a.solution.pieces.size(), b.solution.pieces.size()) << a.id;
    EXPECT_EQ(a.solution.gaps.size(), b.solution.gaps.size()) << a.id;
    for (std::size_t k = 0; k < a.solution.pieces.size(); ++k) {
      const auto& pa = a.solution.pieces[k];
      const auto& pb = b.solution.pieces[k];
      EXPECT_EQ(pa.first, pb.first) << a.id;
      EXPECT_EQ(pa.last, pb.last) << a.id;
      EXPECT_NEAR(pa.cost, pb.cost, 1e-9 * (1.0 + pb.cost)) << a.id;
      for (const auto& q : pa.q) EXPECT_FALSE(l.world->firstCollision(q).has_value()) << a.id;
    }
  }
}

TEST(WeldProgram, TheThirtyDegreeYsToeIsWeldedAsTheProcedureSays) {
  auto l = load(cellWith(y30(), 0.0));
  const int toe = findSection(l.model, "b0_crown_toe").value();
  auto w = planSectionWeld(l.model, *l.world, toe, 0);
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_TRUE(w->solution.whole(static_cast<int>(w->path.points.size()))) << w->solution.message;
  double psiMax = 0;
  for (const auto& p : w->path.points) psiMax = std::max(psiMax, p.station.psi);
  EXPECT_NEAR(psiMax, degToRad(150.0), degToRad(0.5));  // at the crown toe Psi is 180 deg - the brace angle
  EXPECT_EQ(w->path.points[w->path.points.size() / 2].station.zone, geometry::AwsZone::Toe);
  expectWeldedAsTheProcedureSays(l.model, *w);
}

TEST(WeldProgram, TheDemoProgramsRapidPassesTheSyntaxCheck) {
  // the whole demo program, not only the export tests' fixture: declarations before use, argument
  // types, aggregate sizes, ArcLStart ... ArcLEnd order, fine zones at arc start and end
  auto l = load(demoCellFile());
  auto plan = planWeldProgram(l.model, *l.world);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_TRUE(plan->ok) << plan->message;
  const auto mod = exporting::writeWeldRapid(exporting::makeWeldProgramDocument(l.model.robot, plan->program));
  ASSERT_TRUE(mod.ok()) << mod.error().message;
  const auto parsed = test::rapid::parse(*mod);
  EXPECT_TRUE(parsed.ok()) << parsed.report();
  std::size_t arcStarts = 0;
  for (const auto& proc : parsed.procedures)
    for (const auto& ins : proc.body) arcStarts += ins.name == "ArcLStart";
  EXPECT_EQ(arcStarts, 8u);
}

TEST(WeldProgram, ASectionOutOfReachIsNamed) {
  Cell cell = cellWith(tJoint(), -25.0);
  cell.workpiece.T_world_part.translation().x() += 4.0;  // far beyond the arm's reach
  cell.fixtures.clear();
  auto l = load(cell);
  WeldProgramOptions o;
  o.sections = {"b0_crown_toe"};
  auto plan = planWeldProgram(l.model, *l.world, o);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_FALSE(plan->ok);
  EXPECT_NE(plan->message.find("b0_crown_toe: not welded from 0.0 to "), std::string::npos) << plan->message;
  EXPECT_NE(plan->message.find("unreachable at every rotation"), std::string::npos) << plan->message;
}

TEST(WeldProgram, BadProceduresAreNamedAndNothingIsWritten) {
  struct Case {
    const char* what;
    void (*edit)(Workpiece&);
    const char* expect;
  } cases[] = {
      {"zero speed", [](Workpiece& w) { w.sectionProcedures["b0_crown_toe"] = w.procedure; w.sectionProcedures["b0_crown_toe"].travelSpeed = 0; },
       "b0_crown_toe: travel_speed"},
      {"negative speed", [](Workpiece& w) { w.procedure.travelSpeed = -0.004; }, "travel_speed"},
      {"pass outside the groove", [](Workpiece& w) { w.procedure.passes.push_back({0.03, 0.0, 0.0}); }, "passes[1].lateral_offset"},
      {"torch inside the part", [](Workpiece& w) { w.procedure.standoff = 0.002; w.procedure.workAngleOffset = degToRad(40); },
       "standoff"},
  };
  for (const auto& c : cases) {
    Cell cell = cellWith(tJoint(), -25.0);
    c.edit(cell.workpiece);
    auto l = load(cell);
    test::TempDir dir;
    WeldJobOptions job;
    job.outDir = dir.path();
    auto r = runWeldJob(l.model, job);
    ASSERT_FALSE(r.ok()) << c.what;
    EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << c.what << ": " << r.error().message;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << c.what;
  }
}

TEST(WeldProgram, AMeshWorkpieceHasNoSectionsToWeld) {
  Cell cell = demoCellFile();
  cell.workpiece.joint.reset();
  cell.workpiece.mesh = test::sourceDir() / "resources/tools/swan_neck_torch/meshes/swan_neck_torch.stl";
  auto l = load(cell);
  auto plan = planWeldProgram(l.model, *l.world);
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.error().message.find("has no weld sections"), std::string::npos) << plan.error().message;
}

}  // namespace
}  // namespace weldcell::project
