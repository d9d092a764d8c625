// The weld program's RAPID (ArcWare), CSV and JSON: goldens, the module through our RAPID
// checker, the controller's view of every robtarget (uframe * robtarget + confdata picks the
// planned joint solution back), the weld data from the procedure, the refusal and its override.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>
#include <sstream>

#include "ExportFixture.hpp"
#include "RapidSyntax.hpp"
#include "WeldProgramFixture.hpp"
#include "export/WeldProgramRapid.hpp"
#include "export/WeldProgramTable.hpp"
#include "kinematics/ArmConfiguration.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::exporting {
namespace {

WeldProgramDocument sampleDoc() { return makeWeldProgramDocument(test::weldRobot(), test::sampleWeldProgram()); }

geometry::Pose rapidPose(const test::rapid::Value& trans, const test::rapid::Value& rot) {
  const auto t = trans.numbers(), q = rot.numbers();
  return geometry::poseFromPositionQuaternion(Eigen::Vector3d(t[0], t[1], t[2]) * 1e-3,
                                              Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
}

WeldRapidOptions forced() {
  WeldRapidOptions o;
  o.force = true;
  return o;
}

TEST(WeldProgram, SegmentsTimeAndLength) {
  const auto p = test::sampleWeldProgram();
  ASSERT_EQ(p.segments.size(), 5u);
  EXPECT_EQ(weld::toString(weld::SegmentKind::Approach), "approach");
  EXPECT_EQ(p.segmentAt(-1.0), -1);
  EXPECT_EQ(p.segmentAt(0.0), 0);
  EXPECT_EQ(p.segmentAt(p.segments[1].tStart), 1) << "the later segment at a boundary";
  EXPECT_EQ(p.segmentAt(0.5 * (p.segments[2].tStart + p.segments[2].tEnd)), 2);
  EXPECT_EQ(p.segmentAt(p.trajectory.duration()), 4);
  EXPECT_EQ(p.segmentAt(p.trajectory.duration() + 1.0), -1);
  EXPECT_NEAR(p.weldTime(), p.segments[2].tEnd - p.segments[2].tStart, 1e-12);
  EXPECT_NEAR(p.weldLength(), 0.08, 1e-12);
}

TEST(WeldProgramGolden, Rapid) {
  const auto mod = writeWeldRapid(sampleDoc());
  ASSERT_TRUE(mod.ok()) << mod.error().message;
  EXPECT_TRUE(test::matchesGolden(*mod, "weld_program.mod"));
}

TEST(WeldProgramGolden, Csv) {
  const auto csv = writeWeldCsv(sampleDoc());
  ASSERT_TRUE(csv.ok()) << csv.error().message;
  EXPECT_TRUE(test::matchesGolden(*csv, "weld_program.csv"));
}

TEST(WeldProgramGolden, Json) {
  const auto json = writeWeldJson(sampleDoc());
  ASSERT_TRUE(json.ok()) << json.error().message;
  EXPECT_TRUE(test::matchesGolden(*json, "weld_program.json"));
}

TEST(WeldRapid, PassesTheRapidChecker) {
  const std::string mod = writeWeldRapid(sampleDoc()).value();
  const auto m = test::rapid::parse(mod);
  ASSERT_TRUE(m.ok()) << m.report() << mod;
  EXPECT_EQ(m.name, "WeldCellProgram");
  ASSERT_EQ(m.procedures.size(), 1u);
  std::vector<std::string> names;
  for (const auto& in : m.procedures[0].body) names.push_back(in.name);
  // transition 1 (3 waypoints from home), MoveL approach, ArcLStart, 3 ArcL, ArcLEnd, MoveL
  // retract, transition 2 (2 more waypoints)
  const std::vector<std::string> expected{"MoveAbsJ", "MoveAbsJ", "MoveAbsJ", "MoveL", "ArcLStart", "ArcL", "ArcL",
                                          "ArcL",     "ArcLEnd",  "MoveL",    "MoveAbsJ", "MoveAbsJ"};
  EXPECT_EQ(names, expected);
  for (const auto& d : m.data) EXPECT_LE(d.name.size(), 32u);
  EXPECT_NE(m.find("pS0_6"), nullptr);
  EXPECT_EQ(m.find("pS0_7"), nullptr);
  EXPECT_NE(m.find("jT4_2"), nullptr);
  EXPECT_EQ(test::countOf(mod, "[9E9,9E9,9E9,9E9,9E9,9E9]"), 7 + 5);
  EXPECT_NE(mod.find("placeholders"), std::string::npos);
}

/// The controller's view: the TCP pose is uframe * robtarget (oframe identity), the flange
/// that pose * tool^-1, and of the IK solutions the one whose confdata matches is taken.
TEST(WeldRapid, EveryRobtargetGivesItsJointSolutionBack) {
  const auto& robot = test::weldRobot();
  const auto program = test::sampleWeldProgram();
  const auto m = test::rapid::parse(writeWeldRapid(makeWeldProgramDocument(robot, program)).value());
  ASSERT_TRUE(m.ok()) << m.report();
  const auto* wobj = m.find("wobjPart");
  const auto* tool = m.find("tWeldTorch");
  ASSERT_TRUE(wobj && tool);
  EXPECT_FALSE(wobj->value.items[0].boolean) << "robhold";
  EXPECT_TRUE(wobj->value.items[1].boolean) << "ufprog";
  EXPECT_EQ(wobj->value.items[4].numbers(), (std::vector<double>{0, 0, 0, 1, 0, 0, 0})) << "oframe identity";
  const auto uframe = rapidPose(wobj->value.items[3].items[0], wobj->value.items[3].items[1]);
  const auto tframe = rapidPose(tool->value.items[1].items[0], tool->value.items[1].items[1]);
  const auto expected = test::sampleTargetJoints(program);
  ASSERT_EQ(expected.size(), 7u);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto* d = m.find("pS0_" + std::to_string(k));
    ASSERT_NE(d, nullptr) << k;
    const auto T_wobj_tcp = rapidPose(d->value.items[0], d->value.items[1]);
    const auto cd = d->value.items[2].numbers();
    const std::array<int, 4> conf{static_cast<int>(cd[0]), static_cast<int>(cd[1]), static_cast<int>(cd[2]),
                                  static_cast<int>(cd[3])};
    const auto r = kinematics::solveIk(robot, uframe * T_wobj_tcp * tframe.inverse());
    ASSERT_TRUE(r.ok()) << d->name << ": " << r.message;
    int matches = 0;
    for (const auto& s : r.solutions) {
      if (kinematics::abbConfData(robot, s).value() != conf) continue;
      ++matches;
      EXPECT_LT((s - expected[k]).cwiseAbs().maxCoeff(), 1e-6) << d->name << ": " << s.transpose() << " vs "
                                                               << expected[k].transpose();
    }
    EXPECT_EQ(matches, 1) << d->name;
  }
}

TEST(WeldRapid, WeldSeamAndWeaveDataFromTheProcedure) {
  const auto program = test::sampleWeldProgram();
  const auto& proc = program.sections[0].procedure;
  const auto m = test::rapid::parse(writeWeldRapid(sampleDoc()).value());
  ASSERT_TRUE(m.ok()) << m.report();
  const auto* wd = m.find("wdS0");
  const auto* wv = m.find("wvS0");
  const auto* sm = m.find("smS0");
  ASSERT_TRUE(wd && wv && sm);
  EXPECT_DOUBLE_EQ(wd->value.items[0].number, proc.travelSpeed * 1e3) << "weld_speed [mm/s]";
  EXPECT_EQ(wd->value.items[2].numbers(), std::vector<double>(9, 0.0)) << "main_arc: a placeholder";
  const auto w = wv->value.numbers();
  EXPECT_EQ(w[0], 1) << "zigzag";
  EXPECT_EQ(w[1], 0) << "geometric";
  EXPECT_NEAR(w[2], 6.0 / 1.5, 1e-9) << "weave_length = travel speed / frequency [mm]";
  EXPECT_NEAR(w[3], 3.0, 1e-9) << "weave_width [mm]";
  EXPECT_NEAR(w[5], 0.6, 1e-9) << "dwell_left = 6 mm/s * 0.1 s";
  EXPECT_NEAR(w[7], 0.6, 1e-9) << "dwell_right";
  EXPECT_EQ(sm->value.items.size(), 16u);
  const auto* v = m.find("vAppS0");
  ASSERT_NE(v, nullptr);
  EXPECT_DOUBLE_EQ(v->value.items[0].number, 50.0);
}

TEST(WeldRapid, NoWeaveIsAZeroWeavedata) {
  auto program = test::sampleWeldProgram();
  program.sections[0].procedure.weave = {};
  const auto m = test::rapid::parse(writeWeldRapid(makeWeldProgramDocument(test::weldRobot(), program)).value());
  ASSERT_TRUE(m.ok()) << m.report();
  EXPECT_EQ(m.find("wvS0")->value.numbers(), std::vector<double>(15, 0.0));
}

TEST(WeldExport, RefusesAFailedCheckOrASpeedIssueUnlessForced) {
  auto failed = test::sampleWeldProgram();
  failed.check.passed = false;
  failed.check.issues.push_back({planning::CheckIssue::Kind::Collision, 2.5, "collision link_6-chord"});
  auto slow = test::sampleWeldProgram();
  slow.speedIssues.push_back("b0_crown_heel: 6 mm/s not held at s = 40 mm (joint_4 velocity)");
  for (const auto& p : {failed, slow}) {
    const auto doc = makeWeldProgramDocument(test::weldRobot(), p);
    const auto r = writeWeldRapid(doc);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("--force"), std::string::npos) << r.error().message;
    EXPECT_FALSE(writeWeldCsv(doc).ok());
    EXPECT_FALSE(writeWeldJson(doc).ok());
    WeldRapidOptions o;
    o.force = true;
    const auto forced = writeWeldRapid(doc, o);
    ASSERT_TRUE(forced.ok()) << forced.error().message;
    EXPECT_NE(forced->find("! WARNING: exported with --force although"), std::string::npos);
    EXPECT_TRUE(test::rapid::parse(*forced).ok());
    EXPECT_NE(writeWeldCsv(doc, true).value().find("# WARNING: exported with --force although"), std::string::npos);
    const auto j = nlohmann::json::parse(writeWeldJson(doc, true).value());
    ASSERT_TRUE(j["override"].is_string());
    EXPECT_NE(j["override"].get<std::string>().find("WARNING"), std::string::npos);
  }
  const auto forcedFail = writeWeldRapid(makeWeldProgramDocument(test::weldRobot(), failed), forced()).value();
  EXPECT_NE(forcedFail.find("collision link_6-chord"), std::string::npos);
  const auto forcedSlow = writeWeldRapid(makeWeldProgramDocument(test::weldRobot(), slow), forced()).value();
  EXPECT_NE(forcedSlow.find("not held"), std::string::npos);
}

TEST(WeldRapid, RefusesBadNamesAndRobotsWithoutConfData) {
  WeldRapidOptions o;
  o.workObject = "wobj part";
  EXPECT_FALSE(writeWeldRapid(sampleDoc(), o).ok());
  o = {};
  o.moduleName = std::string(33, 'M');
  EXPECT_FALSE(writeWeldRapid(sampleDoc(), o).ok());
  auto doc = sampleDoc();
  doc.confData.clear();
  const auto r = writeWeldRapid(doc);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("confdata"), std::string::npos);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string x;
  while (std::getline(s, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

TEST(WeldCsv, ColumnsAndSegmentsOfEverySample) {
  const auto doc = sampleDoc();
  const auto& p = doc.program;
  std::stringstream s(writeWeldCsv(doc).value());
  std::string line;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header;
  while (std::getline(s, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty())
      header = splitCsv(line);
    else
      rows.push_back(splitCsv(line));
  }
  const std::vector<std::string> cols{"t_s",    "segment", "section", "pass",   "q1_deg", "q2_deg", "q3_deg", "q4_deg",
                                      "q5_deg", "q6_deg",  "x_mm",    "y_mm",   "z_mm",   "qw",     "qx",     "qy",
                                      "qz"};
  EXPECT_EQ(header, cols);
  ASSERT_EQ(rows.size(), p.trajectory.points.size());
  std::set<std::string> kinds;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), cols.size()) << k;
    const auto& sg = p.segments[static_cast<std::size_t>(p.segmentAt(p.trajectory.points[k].t))];
    EXPECT_EQ(rows[k][1], weld::toString(sg.kind));
    kinds.insert(rows[k][1]);
    if (sg.kind == weld::SegmentKind::Transition) {
      EXPECT_EQ(rows[k][2], "");
      EXPECT_EQ(rows[k][3], "");
    } else {
      EXPECT_EQ(rows[k][2], "b0_crown_heel");
      EXPECT_EQ(rows[k][3], "1");  // passes count from 1
    }
    // TCP = FK * tool, in mm
    const auto T = kinematics::forwardKinematics(test::weldRobot(), p.trajectory.points[k].q) * p.T_flange_tcp;
    EXPECT_NEAR(std::stod(rows[k][10]), T.translation().x() * 1e3, 1e-3);
    EXPECT_NEAR(std::stod(rows[k][4]), units::radToDeg(p.trajectory.points[k].q[0]), 1e-4);
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"transition", "approach", "weld", "retract"}));
}

TEST(WeldJson, ParsesAndCarriesTheSegments) {
  const auto doc = sampleDoc();
  const auto j = nlohmann::json::parse(writeWeldJson(doc).value());
  EXPECT_EQ(j["format"], "weldcell-weld-program");
  EXPECT_EQ(j["version"], 1);
  EXPECT_TRUE(j["override"].is_null());
  ASSERT_EQ(j["segments"].size(), 5u);
  const char* kinds[] = {"transition", "approach", "weld", "retract", "transition"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(j["segments"][i]["kind"], kinds[i]);
    EXPECT_NEAR(j["segments"][i]["t_end"].get<double>(), doc.program.segments[i].tEnd, 1e-9);
  }
  EXPECT_EQ(j["segments"][2]["targets"].size(), 5u);
  EXPECT_EQ(j["segments"][0]["waypoints"].size(), 3u);
  EXPECT_EQ(j["sections"][0]["name"], "b0_crown_heel");
  EXPECT_NEAR(j["sections"][0]["procedure"]["travel_speed_m_s"].get<double>(), 0.006, 1e-12);
  EXPECT_NEAR(j["weld_length_m"].get<double>(), 0.08, 1e-9);
  ASSERT_EQ(j["points"].size(), doc.program.trajectory.points.size());
  for (std::size_t k = 0; k < j["points"].size(); ++k) {
    const auto& pt = j["points"][k];
    const int seg = doc.program.segmentAt(doc.program.trajectory.points[k].t);
    EXPECT_EQ(pt["segment_index"], seg);
    EXPECT_EQ(pt["segment"], std::string(weld::toString(doc.program.segments[static_cast<std::size_t>(seg)].kind)));
    EXPECT_EQ(pt.contains("section"), doc.program.segments[static_cast<std::size_t>(seg)].kind != weld::SegmentKind::Transition);
  }
}

TEST(WeldExport, ASampleInNoSegmentIsAnError) {
  auto p = test::sampleWeldProgram();
  p.segments.back().tEnd -= 1.0;
  const auto r = writeWeldCsv(makeWeldProgramDocument(test::weldRobot(), p));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no segment"), std::string::npos);
}

}  // namespace
}  // namespace weldcell::exporting
