#include <gtest/gtest.h>

#include <regex>

#include "ExportFixture.hpp"
#include "export/CsvWriter.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"

namespace weldcell::exporting {
namespace {

TEST(ExportGolden, RapidModule) {
  const auto mod = writeRapid(test::sampleDocument());
  ASSERT_TRUE(mod.ok()) << mod.error().message;
  EXPECT_TRUE(test::matchesGolden(*mod, "trajectory.mod"));
}

TEST(ExportGolden, Csv) {
  const auto csv = writeCsv(test::sampleDocument());
  ASSERT_TRUE(csv.ok()) << csv.error().message;
  EXPECT_TRUE(test::matchesGolden(*csv, "trajectory.csv"));
}

TEST(ExportGolden, Json) {
  const auto json = writeJsonTrajectory(test::sampleDocument());
  ASSERT_TRUE(json.ok()) << json.error().message;
  EXPECT_TRUE(test::matchesGolden(*json, "trajectory.json"));
}

TEST(Rapid, HasTheStructureOfDesignMd) {
  const auto doc = test::sampleDocument();
  const std::string mod = writeRapid(doc).value();
  EXPECT_EQ(mod.rfind("MODULE WeldCellPath\n", 0), 0u);
  EXPECT_NE(mod.find("ENDMODULE\n"), std::string::npos);
  EXPECT_NE(mod.find("PROC main()"), std::string::npos);
  EXPECT_NE(mod.find("PERS tooldata tWeldTorch := [TRUE,[[0.000,0.000,320.000],[1.000000,0.000000,0.000000,0.000000]],[1.500,"),
            std::string::npos);
  EXPECT_EQ(test::countOf(mod, "CONST jointtarget"), static_cast<int>(doc.trajectory.waypoints.size()));
  EXPECT_EQ(test::countOf(mod, "MoveAbsJ"), static_cast<int>(doc.trajectory.waypoints.size()));
  EXPECT_EQ(test::countOf(mod, "[9E9,9E9,9E9,9E9,9E9,9E9]"), static_cast<int>(doc.trajectory.waypoints.size()));
  EXPECT_NE(mod.find("MoveAbsJ jt1, v500, fine, tWeldTorch \\WObj:=wobj0;"), std::string::npos);  // approach point
  // joint values in degrees: home is [0,-30,10,0,60,0]
  EXPECT_NE(mod.find("jt0 := [[0.0000,-30.0000,10.0000,0.0000,60.0000,0.0000],"), std::string::npos) << mod;
}

TEST(Rapid, ZonesBetweenApproachPoints) {
  auto doc = test::sampleDocument();
  doc.trajectory.waypoints[1].approach = false;
  RapidOptions o;
  o.zone = 50;
  const std::string mod = writeRapid(doc, o).value();
  EXPECT_NE(mod.find("MoveAbsJ jt1, v500, z50, tWeldTorch"), std::string::npos);
  EXPECT_NE(mod.find("MoveAbsJ jt2, v500, fine, tWeldTorch"), std::string::npos);
  o.moduleName = "1bad name";
  EXPECT_FALSE(writeRapid(doc, o).ok());
}

TEST(Export, RefusesAFailedCheckUnlessForcedAndRecordsTheOverride) {
  auto doc = test::sampleDocument();
  doc.check = {true, false, "t = 1.2 s: collision link_4-post"};
  const auto refused = writeRapid(doc);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("--force"), std::string::npos);
  EXPECT_FALSE(writeCsv(doc).ok());
  EXPECT_FALSE(writeJsonTrajectory(doc).ok());
  RapidOptions o;
  o.force = true;
  const auto forced = writeRapid(doc, o);
  ASSERT_TRUE(forced.ok());
  EXPECT_NE(forced->find("! WARNING: exported with --force although the dense check failed: t = 1.2 s"), std::string::npos);
  const auto csv = writeCsv(doc, true).value();
  EXPECT_NE(csv.find("# WARNING: exported with --force"), std::string::npos);
  const auto json = writeJsonTrajectory(doc, true).value();
  EXPECT_NE(json.find("\"override\": \"WARNING"), std::string::npos);
  doc.check = {};
  EXPECT_FALSE(writeCsv(doc).ok()) << "an unchecked trajectory needs the override too";
}

}  // namespace
}  // namespace weldcell::exporting
