// The project file: lossless round trips, relative paths, unknown fields, corrupt input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

using nlohmann::json;
using project::Cell;

TEST(ProjectFileTest, RoundTripIsLossless) {
  TempDir dir;
  const Cell original = makeFullCell(dir.path());
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(original, file).ok());
  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  expectCellsEqual(original, *loaded);

  // load -> save -> load gives the same cell and the same text, byte for byte.
  const auto file2 = dir / "again.wcell";
  ASSERT_TRUE(project::saveProject(*loaded, file2).ok());
  auto reloaded = project::loadProject(file2);
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
  expectCellsEqual(*loaded, *reloaded);
  EXPECT_EQ(readText(file), readText(file2));
}

TEST(ProjectFileTest, FileHasFormatVersionAndReadableUnits) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(makeFullCell(dir.path()), file).ok());
  const json j = json::parse(readText(file));
  EXPECT_EQ(j["format"], "weldcell-project");
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  EXPECT_EQ(j["robot"]["pose"]["xyz"], json::array({0.1, -0.2, 0.3}));
  EXPECT_EQ(j["robot"]["pose"]["rpy_deg"], json::array({0.0, 0.0, 90.0}));
  EXPECT_DOUBLE_EQ(j["home_deg"][4].get<double>(), -40.107045659);  // -0.7 rad, 1e-9 deg
  EXPECT_EQ(j["workpiece"]["tubular_joint"]["braces"][0]["angle_deg"], 50.0);
}

TEST(ProjectFileTest, PathsAreRelativeOnDiskAndAbsoluteInMemory) {
  TempDir dir;
  Cell cell = makeFullCell(dir.path());
  const auto file = dir / "projects/demo/cell.wcell";
  std::filesystem::create_directories(file.parent_path());
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  const json j = json::parse(readText(file));
  EXPECT_EQ(j["robot"]["urdf"], "../../robots/arm/arm.urdf");
  EXPECT_EQ(j["robot"]["package_paths"][0], "../../robots");
  EXPECT_EQ(j["tool"]["mesh"], "../../tools/torch.stl");
  EXPECT_EQ(j["fixtures"][1]["mesh"], "../../fixtures/clamp.stl");

  // Moving the project folder with its resources keeps it valid: paths follow the file.
  const auto moved = dir / "elsewhere";
  std::filesystem::create_directories(moved / "projects");
  std::filesystem::rename(dir / "projects/demo", moved / "projects/demo");
  auto loaded = project::loadProject(moved / "projects/demo/cell.wcell");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_TRUE(loaded->robot.urdf.is_absolute());
  EXPECT_EQ(loaded->robot.urdf, moved / "robots/arm/arm.urdf");
  EXPECT_EQ(loaded->fixtures[1].mesh, moved / "fixtures/clamp.stl");
}

TEST(ProjectFileTest, RelativeProjectPathResolvesAgainstTheCurrentFolder) {
  TempDir dir;
  writeText(dir / "p/cell.wcell", R"({"format": "weldcell-project", "version": 2,
    "robot": {"urdf": "r/arm.urdf"}, "workpiece": {"mesh": "/abs/part.stl"}})");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  auto loaded = project::loadProject("p/cell.wcell");
  std::filesystem::current_path(cwd);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->robot.urdf, dir / "p/r/arm.urdf");
  EXPECT_EQ(loaded->workpiece.mesh, std::filesystem::path("/abs/part.stl"));
  // Defaults of a minimal file: two sensors, BiTRRT.
  EXPECT_EQ(loaded->sensors.size(), 2u);
  EXPECT_EQ(loaded->planner.planner, "BiTRRT");
}

TEST(ProjectFileTest, UnknownFieldsSurviveARoundTrip) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(makeFullCell(dir.path()), file).ok());
  json j = json::parse(readText(file));
  j["x_future_top"] = {{"a", 1}, {"b", json::array({1, 2})}};
  j["robot"]["x_comment"] = "calibrated 2026-11";
  j["robot"]["pose"]["x_uncertainty_mm"] = 0.2;
  j["workpiece"]["tubular_joint"]["x_weld_prep"] = "K-bevel";
  j["workpiece"]["tubular_joint"]["braces"][0]["x_grade"] = "S355";
  j["fixtures"][0]["x_vendor"] = "Acme";
  j["sensors"][1]["intrinsics"]["k1"] = 0.09;
  j["sensors"][1]["x_serial"] = "0042";
  j["goals"][0]["x_weld_speed"] = 0.006;
  j["planner"]["x_goal_bias"] = 0.05;
  writeText(file, j.dump(2));

  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_FALSE(loaded->extra.empty());
  EXPECT_FALSE(loaded->sensors[1].extra.empty());
  EXPECT_TRUE(loaded->sensors[0].extra.empty());
  const auto file2 = dir / "saved.wcell";
  ASSERT_TRUE(project::saveProject(*loaded, file2).ok());
  const json k = json::parse(readText(file2));
  EXPECT_EQ(k["x_future_top"], j["x_future_top"]);
  EXPECT_EQ(k["robot"]["x_comment"], "calibrated 2026-11");
  EXPECT_EQ(k["robot"]["pose"]["x_uncertainty_mm"], 0.2);
  EXPECT_EQ(k["workpiece"]["tubular_joint"]["x_weld_prep"], "K-bevel");
  EXPECT_EQ(k["workpiece"]["tubular_joint"]["braces"][0]["x_grade"], "S355");
  EXPECT_EQ(k["fixtures"][0]["x_vendor"], "Acme");
  EXPECT_FALSE(k["fixtures"][1].contains("x_vendor"));
  EXPECT_EQ(k["sensors"][1]["intrinsics"]["k1"], 0.09);
  EXPECT_EQ(k["sensors"][1]["x_serial"], "0042");
  EXPECT_EQ(k["goals"][0]["x_weld_speed"], 0.006);
  EXPECT_EQ(k["planner"]["x_goal_bias"], 0.05);
  // Known members win over nothing: the known values are the cell's.
  EXPECT_EQ(k["sensors"][1]["intrinsics"]["fx"], 600.5);
  // The unknown members move with their object when the document is edited.
  Cell edited = *loaded;
  std::swap(edited.goals[0], edited.goals[1]);
  ASSERT_TRUE(project::saveProject(edited, file2).ok());
  const json e = json::parse(readText(file2));
  EXPECT_EQ(e["goals"][1]["name"], "crown_heel");
  EXPECT_EQ(e["goals"][1]["x_weld_speed"], 0.006);
  EXPECT_FALSE(e["goals"][0].contains("x_weld_speed"));
}

TEST(ProjectFileTest, QuaternionPosesAreAccepted) {
  TempDir dir;
  const auto file = dir / "q.wcell";
  writeText(file, R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": "a.urdf"},
    "workpiece": {"mesh": "p.stl", "pose": {"xyz": [1, 2, 3], "quaternion": [0, 0, 0, 2]}}})");
  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  expectPoseNear(loaded->workpiece.T_world_part, pose(1, 2, 3, 0, 0, 180), "quaternion pose");
}

TEST(ProjectFileTest, MissingFileNamesTheFile) {
  auto r = project::loadProject("/no/such/dir/cell.wcell");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, Error::Code::NotFound);
  EXPECT_NE(r.error().message.find("/no/such/dir/cell.wcell"), std::string::npos) << r.error().message;
}

struct BadFile {
  const char* label;
  std::string text;
  std::string expected;  ///< substring of the message, after "<file>: "
};

class BadProjectText : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadProjectText, GivesOneErrorNamingFileAndProblem) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  writeText(file, GetParam().text);
  auto r = project::loadProject(file);
  ASSERT_FALSE(r.ok());
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind(file.string() + ": ", 0), 0u) << m;
  EXPECT_NE(m.find(GetParam().expected), std::string::npos) << "message: " << m;
}

const std::string kGood = R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": "a.urdf"},
  "workpiece": {"mesh": "p.stl"}})";

INSTANTIATE_TEST_SUITE_P(
    ProjectFileTest, BadProjectText,
    ::testing::Values(
        BadFile{"Empty", "", "empty file"},
        BadFile{"Whitespace", "  \n ", "empty file"},
        BadFile{"Truncated", kGood.substr(0, kGood.size() / 2), "not valid JSON (truncated or corrupt?)"},
        BadFile{"Corrupt", "{\"format\": \"weldcell-project\",, }", "line 1, column"},
        BadFile{"Binary", std::string("\x89PNG\r\n\x1a\n", 8), "not valid JSON"},
        BadFile{"TopLevelArray", "[1, 2]", "expected a JSON object at the top level"},
        BadFile{"NumberOverflow", R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": "a.urdf",
          "pose": {"xyz": [1e400, 0, 0]}}, "workpiece": {"mesh": "p.stl"}})", "not valid JSON (truncated or corrupt?): number overflow"},
        BadFile{"AbsurdNumber", R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": "a.urdf",
          "pose": {"xyz": [1e12, 0, 0]}}, "workpiece": {"mesh": "p.stl"}})", "robot.pose.xyz[0]: 1000000000000.0 is absurd"},
        BadFile{"NoFormat", R"({"version": 2})", "format: expected \"weldcell-project\" (member missing)"},
        BadFile{"WrongFormat", R"({"format": "tiled-map", "version": 2})", "format: expected \"weldcell-project\", found \"tiled-map\""},
        BadFile{"NoVersion", R"({"format": "weldcell-project"})", "version: missing"},
        BadFile{"VersionNotInteger", R"({"format": "weldcell-project", "version": "2"})", "version: expected an integer"},
        BadFile{"FutureVersion", R"({"format": "weldcell-project", "version": 8})",
                "written by a newer WeldCell (version 8); this build reads up to 6"},
        BadFile{"VersionZero", R"({"format": "weldcell-project", "version": 0})", "version: 0 is not"},
        BadFile{"NoRobot", R"({"format": "weldcell-project", "version": 2, "workpiece": {"mesh": "p.stl"}})", "robot: missing (required)"},
        BadFile{"NoWorkpiece", R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": "a.urdf"}})", "workpiece: missing (required)"},
        BadFile{"V1BadPose", R"({"format": "weldcell-project", "version": 1, "robot": "a.urdf", "robot_base": [1, 2, 3]})",
                "robot_base: version 1 expects a pose"}),
    [](const auto& p) { return std::string(p.param.label); });

/// A mutation of a valid document and the field the error must name.
struct BadField {
  const char* label;
  const char* pointer;  ///< JSON pointer of the member to set
  const char* value;    ///< JSON text of its new value
  std::string expected;
};

class BadProjectField : public ::testing::TestWithParam<BadField> {};

TEST_P(BadProjectField, ErrorNamesTheField) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(makeFullCell(dir.path()), file).ok());
  json j = json::parse(readText(file));
  j[json::json_pointer(GetParam().pointer)] = json::parse(GetParam().value);
  writeText(file, j.dump());
  auto r = project::loadProject(file);
  ASSERT_FALSE(r.ok()) << GetParam().pointer;
  EXPECT_EQ(r.error().message, file.string() + ": " + GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    ProjectFileTest, BadProjectField,
    ::testing::Values(
        BadField{"Fx", "/sensors/1/intrinsics/fx", "-3", "sensors[1].intrinsics.fx: must be positive"},
        BadField{"FxType", "/sensors/1/intrinsics/fx", "\"365\"", "sensors[1].intrinsics.fx: expected a number, found a string"},
        BadField{"Width", "/sensors/0/intrinsics/width", "511.5", "sensors[0].intrinsics.width: expected an integer, found 511.5"},
        BadField{"Cx", "/sensors/0/intrinsics/cx", "900", "sensors[0].intrinsics.cx: must be in [0.0, 512.0]"},
        BadField{"Range", "/sensors/0/intrinsics/max_range", "0.1", "sensors[0].intrinsics.max_range: must be greater than min_range"},
        BadField{"NoiseType", "/sensors/0/noise/type", "\"gauss\"", "sensors[0].noise.type: expected \"kinect\" or \"none\", found \"gauss\""},
        BadField{"Flying", "/sensors/0/noise/flying_pixel_probability", "1.5", "sensors[0].noise.flying_pixel_probability: must be in [0.0, 1.0]"},
        BadField{"SensorName", "/sensors/1/name", "\"sensor_front\"", "sensors[1].name: another sensor is already called \"sensor_front\""},
        BadField{"SensorsType", "/sensors", "{}", "sensors: expected an array, found an object"},
        BadField{"SensorType", "/sensors/0", "3", "sensors[0]: expected an object, found a number"},
        BadField{"Urdf", "/robot/urdf", "\"\"", "robot.urdf: must not be empty"},
        BadField{"UrdfType", "/robot/urdf", "7", "robot.urdf: expected a string, found a number"},
        BadField{"Packages", "/robot/package_paths/1", "false", "robot.package_paths[1]: expected a string, found a boolean"},
        BadField{"Xyz", "/robot/pose/xyz", "[1, 2]", "robot.pose.xyz: expected an array of 3 numbers, found 2 values"},
        BadField{"XyzElement", "/robot/pose/xyz/2", "null", "robot.pose.xyz[2]: expected a number, found null"},
        BadField{"Quaternion", "/robot/pose/quaternion", "[1, 0, 0, 0]", "robot.pose: give either rpy_deg or quaternion, not both"},
        BadField{"ToolBoth", "/tool/file", "\"t.json\"", "tool.mesh: give either a tool \"file\" or an inline \"mesh\"/\"tcp\", not both"},
        BadField{"BenchSize", "/workbench/size/2", "0", "workbench.size[2]: must be positive"},
        BadField{"WorkpieceBoth", "/workpiece/mesh", "\"p.stl\"", "workpiece: give either \"mesh\" or \"tubular_joint\", not both"},
        BadField{"JointType", "/workpiece/tubular_joint/type", "\"X\"", "workpiece.tubular_joint.type: expected \"T\", \"Y\" or \"K\", found \"X\""},
        BadField{"JointLean", "/workpiece/tubular_joint/braces/0/lean", "\"up\"",
                 "workpiece.tubular_joint.braces[0].lean: expected \"+x\" or \"-x\", found \"up\""},
        BadField{"Sections", "/workpiece/weld_sections/per_brace", "0", "workpiece.weld_sections.per_brace: must be in [1, 360]"},
        BadField{"WorkAngle", "/workpiece/weld_sections/work_angle_deg", "95", "workpiece.weld_sections.work_angle_deg: must be in (-90, 90)"},
        BadField{"FixtureBox", "/fixtures/0/box/1", "-0.1", "fixtures[0].box[1]: must be positive"},
        BadField{"FixtureNone", "/fixtures/0/box", "null", "fixtures[0].box: expected an array of 3 numbers, found null"},
        BadField{"FixtureName", "/fixtures/1/name", "\"\"", "fixtures[1].name: must not be empty"},
        BadField{"Home", "/home_deg/3", "\"x\"", "home_deg[3]: expected a number, found a string"},
        BadField{"GoalPose", "/goals/1/pose", "[0, 0, 0]", "goals[1].pose: expected an object, found an array"},
        BadField{"GoalName", "/goals/1/name", "\"crown_heel\"", "goals[1].name: another goal is already called \"crown_heel\""},
        BadField{"GoalSection", "/goals/0/source/section", "-1", "goals[0].source.section: must be a section index (0, 1, ...)"},
        BadField{"Planner", "/planner/planner", "\"RRT\"",
                 "planner.planner: unknown value \"RRT\" (one of BiTRRT, PRMstar, LBTRRT, RRTConnect, RRTstar)"},
        BadField{"Time", "/planner/time_limit_s", "0", "planner.time_limit_s: must be positive"},
        BadField{"Seed", "/planner/seed", "-4", "planner.seed: must not be negative"},
        BadField{"Simplify", "/planner/simplify", "1", "planner.simplify: expected true or false, found a number"},
        BadField{"Velocity", "/planner/velocity_scale", "1.5", "planner.velocity_scale: must be in (0, 1]"}),
    [](const auto& p) { return std::string(p.param.label); });

TEST(ProjectFileTest, InvalidTubularJointNamesTheParameter) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(makeFullCell(dir.path()), file).ok());
  json j = json::parse(readText(file));
  j["workpiece"]["tubular_joint"]["braces"][0]["outer_diameter"] = 0.8;  // wider than the chord
  writeText(file, j.dump());
  auto r = project::loadProject(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(file.string() + ": workpiece.tubular_joint: "), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("braces[0]"), std::string::npos) << r.error().message;
}

TEST(ProjectFileTest, InvalidCellIsNotSavedAndTheOldFileStays) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  const Cell good = makeFullCell(dir.path());
  ASSERT_TRUE(project::saveProject(good, file).ok());
  const std::string before = readText(file);
  Cell bad = good;
  bad.sensors[1].intrinsics.fx = 0.0;
  const Status s = project::saveProject(bad, file);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, file.string() + ": not saved: sensors[1].intrinsics.fx: must be positive");
  EXPECT_EQ(readText(file), before);
}

}  // namespace
}  // namespace weldcell::test
