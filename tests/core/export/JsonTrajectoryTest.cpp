#include "export/JsonTrajectory.hpp"

#include <gtest/gtest.h>

#include "ExportFixture.hpp"
#include "kinematics/ForwardKinematics.hpp"

namespace weldcell::exporting {
namespace {

TEST(JsonTrajectory, RoundTrips) {
  const auto doc = test::sampleDocument();
  const auto text = writeJsonTrajectory(doc).value();
  const auto back = readJsonTrajectory(text, "t.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->robotName, doc.robotName);
  EXPECT_EQ(back->trajectory.jointNames, doc.trajectory.jointNames);
  ASSERT_EQ(back->trajectory.points.size(), doc.trajectory.points.size());
  for (std::size_t k = 0; k < doc.trajectory.points.size(); ++k) {
    EXPECT_NEAR(back->trajectory.points[k].t, doc.trajectory.points[k].t, 1e-9);
    EXPECT_TRUE(back->trajectory.points[k].q.isApprox(doc.trajectory.points[k].q, 1e-8));
    EXPECT_LT((back->trajectory.points[k].qd - doc.trajectory.points[k].qd).cwiseAbs().maxCoeff(), 1e-8);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(back->tcp[k][static_cast<std::size_t>(i)], doc.tcp[k][static_cast<std::size_t>(i)], 1e-9);
  }
  ASSERT_EQ(back->trajectory.waypoints.size(), 3u);
  EXPECT_EQ(back->trajectory.waypoints[1].label, "b0_crown_heel");
  EXPECT_TRUE(back->trajectory.waypoints[1].approach);
  EXPECT_TRUE(back->tool.T_flange_tcp.isApprox(doc.tool.T_flange_tcp, 1e-9));
  EXPECT_EQ(back->tool.name, "tWeldTorch");
  EXPECT_NEAR(back->costs.icPos, 0.456, 1e-12);
  EXPECT_TRUE(back->check.passed);
  EXPECT_TRUE(back->check.fromFile);
  EXPECT_FALSE(back->checkOverridden);
  auto trusted = *back;
  trusted.check.fromFile = false;  // as if re-checked
  EXPECT_EQ(writeJsonTrajectory(trusted).value(), text);  // a second round is byte-identical
}

TEST(JsonTrajectory, AVerdictReadFromAFileIsNotTrusted) {
  const auto back = readJsonTrajectory(writeJsonTrajectory(test::sampleDocument()).value(), "t.json").value();
  const auto refused = writeJsonTrajectory(back);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("not trusted"), std::string::npos) << refused.error().message;
  const auto forced = writeJsonTrajectory(back, true).value();
  EXPECT_NE(forced.find("without re-running the dense check"), std::string::npos);
}

TEST(JsonTrajectory, TcpIsInTheRobotBaseFrame) {
  const auto doc = test::sampleDocument();
  // home: flange at FK(home), torch 0.32 m along the flange z
  const auto T = kinematics::forwardKinematics(*test::makeOpwRobot(), test::home()) * test::torchTcp();
  EXPECT_NEAR(doc.tcp.front()[0], T.translation().x(), 1e-12);
  EXPECT_NEAR(doc.tcp.front()[2], T.translation().z(), 1e-12);
  EXPECT_GE(doc.tcp.front()[3], 0.0);  // qw >= 0
}

TEST(JsonTrajectory, ErrorsNameTheFileAndTheField) {
  auto bad = [](const std::string& text) { return readJsonTrajectory(text, "traj.json").error().message; };
  EXPECT_NE(bad("[1,2]").find("traj.json"), std::string::npos);
  EXPECT_NE(bad(R"({"format":"other"})").find("format"), std::string::npos);
  EXPECT_NE(bad(R"({"format":"weldcell-trajectory","version":99})").find("version"), std::string::npos);
  const std::string head = R"({"format":"weldcell-trajectory","version":1,"joint_names":["a","b"],)";
  EXPECT_NE(bad(head + R"("points":[]})").find("points"), std::string::npos);
  const auto m = bad(head + R"("points":[{"t":0,"q":[1,2]},{"t":1,"q":[1]}]})");
  EXPECT_NE(m.find("points[1].q"), std::string::npos) << m;
  EXPECT_NE(bad(head + R"("points":[{"t":0,"q":[1,"x"]}]})").find("not a number"), std::string::npos);
  EXPECT_FALSE(loadJsonTrajectory("/nonexistent/traj.json").ok());
}

TEST(JsonTrajectory, HostileValuesAreErrorsNotCrashes) {
  auto bad = [](const std::string& text) {
    auto r = readJsonTrajectory(text, "traj.json");
    return r.ok() ? std::string("accepted") : r.error().message;
  };
  const std::string head = R"({"format":"weldcell-trajectory","version":1,"joint_names":["a","b"],)";
  auto m = bad(head + R"("points":[{"t":0,"q":[1e400,2]}]})");  // out of the range of a double
  EXPECT_NE(m.find("number overflow"), std::string::npos) << m;
  m = bad(head + R"("points":[{"t":0,"q":[1e9,2]}]})");
  EXPECT_NE(m.find("points[0].q"), std::string::npos) << m;
  EXPECT_NE(m.find("not finite or absurd"), std::string::npos) << m;
  m = bad(head + R"("points":[{"t":1e300,"q":[1,2]}]})");
  EXPECT_NE(m.find("points[0].t"), std::string::npos) << m;
  m = bad(R"({"format":"weldcell-trajectory","version":1,"robot":42,"joint_names":["a"],"points":[{"t":0,"q":[1]}]})");
  EXPECT_NE(m.find("traj.json"), std::string::npos) << m;  // wrong type: an error, not an exception
  m = bad(head + R"("waypoints":[{"t":"x","q":[1,2]}],"points":[{"t":0,"q":[1,2]}]})");
  EXPECT_NE(m.find("traj.json"), std::string::npos) << m;
  m = bad(head + R"("points":[{"t":0,"q":[1,2]})");  // truncated
  EXPECT_NE(m.find("traj.json: file: not valid JSON (truncated or corrupt?)"), std::string::npos) << m;
  EXPECT_NE(bad("").find("traj.json: file: not valid JSON"), std::string::npos);
  std::string many = R"({"format":"weldcell-trajectory","version":1,"joint_names":[)";
  for (int i = 0; i < 65; ++i) many += std::string(i ? "," : "") + "\"j" + std::to_string(i) + "\"";
  m = bad(many + R"(],"points":[]})");
  EXPECT_NE(m.find("more than the limit of 64"), std::string::npos) << m;
}

TEST(JsonTrajectory, EmptyAndTruncatedFilesNameTheFile) {
  test::TempDir dir;
  std::ofstream(dir / "empty.json").close();
  auto r = loadJsonTrajectory(dir / "empty.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("empty.json: empty file (0 bytes)"), std::string::npos) << r.error().message;
  const std::string text = writeJsonTrajectory(test::sampleDocument()).value();
  std::ofstream(dir / "cut.json") << text.substr(0, text.size() / 2);
  r = loadJsonTrajectory(dir / "cut.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("cut.json"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace weldcell::exporting
