// A mesh workpiece with the tubes found in it: weld sections, goals and weld paths as a
// parametric one has; saved and reloaded bit for bit (no refit), the same sections; version 4
// files migrate; bad fields are named.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <tuple>

#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "geometry/JointSeams.hpp"
#include "geometry/MeshIO.hpp"
#include "project/CellEdits.hpp"
#include "project/CellModel.hpp"
#include "project/ProjectFile.hpp"
#include "project/SectionGoals.hpp"
#include "weld/WeldPath.hpp"

namespace weldcell::test {
namespace found_tubes_project_test {

using geometry::FoundTube;

/// The demo cell with its Y joint replaced by the joint's mesh and the tubes found in it.
project::Cell meshCell(const TempDir& dir) {
  auto cell = project::loadProject(demoCellFile());
  EXPECT_TRUE(cell.ok()) << cell.error().message;
  const auto params = *cell->workpiece.joint;
  auto mesh = geometry::makeTubularJointMesh(params);
  EXPECT_TRUE(mesh.ok());
  const auto file = dir / "part.stl";
  EXPECT_TRUE(geometry::saveMesh(file, *mesh).ok());
  auto edited = project::setWorkpieceMesh(*cell, file);
  EXPECT_TRUE(edited.ok());
  auto found = geometry::findJointSeams(file);
  EXPECT_TRUE(found.ok()) << found.error().message;
  auto withTubes = project::setWorkpieceFoundJoint(*edited, found->joint);
  EXPECT_TRUE(withTubes.ok()) << withTubes.error().message;
  return *withTubes;
}

void expectSameTube(const FoundTube& a, const FoundTube& b) {
  EXPECT_EQ(a.axisPoint, b.axisPoint);
  EXPECT_EQ(a.axis, b.axis);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.halfLength, b.halfLength);
  EXPECT_EQ(a.wallThickness, b.wallThickness);
  EXPECT_EQ(a.residual, b.residual);
  EXPECT_EQ(a.support, b.support);
}

TEST(FoundTubesProjectTest, AMeshWorkpieceWithFoundTubesHasSectionsGoalsAndWeldPaths) {
  TempDir dir;
  auto parametric = project::loadProject(demoCellFile());
  ASSERT_TRUE(parametric.ok());
  const project::Cell cell = meshCell(dir);
  EXPECT_FALSE(cell.workpiece.isParametric());
  EXPECT_TRUE(cell.workpiece.hasSeams());
  project::CellModelOptions options;
  options.loadMeshes = false;
  auto model = project::loadCellModel(cell, options);
  ASSERT_TRUE(model.ok()) << model.error().message;
  auto reference = project::loadCellModel(*parametric, options);
  ASSERT_TRUE(reference.ok());
  ASSERT_EQ(model->sections.size(), reference->sections.size());
  for (std::size_t k = 0; k < model->sections.size(); ++k) {
    EXPECT_EQ(model->sections[k].name, reference->sections[k].name);
    EXPECT_LT((model->sections[k].start.position - reference->sections[k].start.position).norm(), 0.0005);
  }
  auto ids = project::weldSectionIds(cell);
  ASSERT_TRUE(ids.ok()) << ids.error().message;
  EXPECT_EQ(ids->size(), model->sections.size());
  const auto goals = project::goalsFromSections(*model, {.spinStep = 0.0, .collisionFree = {}});
  EXPECT_EQ(goals.size(), model->sections.size());
  auto joint = project::workpieceJoint(cell.workpiece);
  ASSERT_TRUE(joint.ok());
  auto path = weld::makeWeldPath(*joint, model->sections[0], (*ids)[0], cell.workpiece.procedureFor((*ids)[0]));
  ASSERT_TRUE(path.ok()) << path.error().message;
  EXPECT_GE(path->points.size(), 2u);

  // Without the tubes a mesh has no seam, and says so.
  auto bare = project::setWorkpieceFoundJoint(cell, std::nullopt);
  ASSERT_TRUE(bare.ok());
  auto none = project::weldSectionIds(*bare);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("tubes found in it"), std::string::npos) << none.error().message;
  // A parametric workpiece takes no found tubes.
  EXPECT_FALSE(project::setWorkpieceFoundJoint(*parametric, cell.workpiece.foundJoint).ok());
}

TEST(FoundTubesProjectTest, SaveAndReloadKeepTheTubesBitForBitAndTheSections) {
  TempDir dir;
  const project::Cell cell = meshCell(dir);
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  const auto j = nlohmann::json::parse(readFile(file).value());
  EXPECT_EQ(j["version"], project::currentProjectVersion());
  ASSERT_TRUE(j["workpiece"].contains("found_tubes"));
  EXPECT_EQ(j["workpiece"]["found_tubes"]["source"], "mesh");
  // The part file can go: a reload reads the tubes, it does not refit.
  auto again = project::loadProject(file);
  ASSERT_TRUE(again.ok()) << again.error().message;
  ASSERT_TRUE(again->workpiece.foundJoint.has_value());
  const auto& a = *cell.workpiece.foundJoint;
  const auto& b = *again->workpiece.foundJoint;
  expectSameTube(a.chord, b.chord);
  ASSERT_EQ(a.braces.size(), b.braces.size());
  for (std::size_t i = 0; i < a.braces.size(); ++i) expectSameTube(a.braces[i], b.braces[i]);
  EXPECT_EQ(a.source, b.source);
  auto s1 = project::workpieceSections(cell.workpiece);
  auto s2 = project::workpieceSections(again->workpiece);
  ASSERT_TRUE(s1.ok() && s2.ok());
  ASSERT_EQ(s1->size(), s2->size());
  for (std::size_t k = 0; k < s1->size(); ++k) {
    EXPECT_EQ((*s1)[k].name, (*s2)[k].name);
    EXPECT_EQ((*s1)[k].T_part_approach.matrix(), (*s2)[k].T_part_approach.matrix());
  }
}

TEST(FoundTubesProjectTest, VersionFourMigratesAndBadFieldsAreNamed) {
  TempDir dir;
  const project::Cell cell = meshCell(dir);
  const auto file = dir / "cell.wcell";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  auto j = nlohmann::json::parse(readFile(file).value());

  // Version 4 had no found tubes: the same file without them, as version 4, loads as before.
  auto v4 = j;
  v4["version"] = 4;
  v4["workpiece"].erase("found_tubes");
  writeText(dir / "v4.wcell", v4.dump(2));
  auto migrated = project::loadProject(dir / "v4.wcell");
  ASSERT_TRUE(migrated.ok()) << migrated.error().message;
  EXPECT_FALSE(migrated->workpiece.foundJoint.has_value());
  EXPECT_EQ(migrated->workpiece.mesh, cell.workpiece.mesh);
  ASSERT_TRUE(project::saveProject(*migrated, dir / "v5.wcell").ok());
  EXPECT_EQ(nlohmann::json::parse(readFile(dir / "v5.wcell").value())["version"], project::currentProjectVersion());

  // Unknown members of the tubes survive a save, and go with the tubes when they are forgotten.
  auto extra = j;
  extra["workpiece"]["found_tubes"]["fitted_by"] = "someone";
  writeText(dir / "extra.wcell", extra.dump(2));
  auto withExtra = project::loadProject(dir / "extra.wcell");
  ASSERT_TRUE(withExtra.ok()) << withExtra.error().message;
  ASSERT_TRUE(project::saveProject(*withExtra, dir / "extra2.wcell").ok());
  EXPECT_EQ(nlohmann::json::parse(readFile(dir / "extra2.wcell").value())["workpiece"]["found_tubes"]["fitted_by"], "someone");
  auto forgotten = project::setWorkpieceFoundJoint(*withExtra, std::nullopt);
  ASSERT_TRUE(forgotten.ok());
  ASSERT_TRUE(project::saveProject(*forgotten, dir / "extra3.wcell").ok());
  EXPECT_FALSE(nlohmann::json::parse(readFile(dir / "extra3.wcell").value())["workpiece"].contains("found_tubes"));

  struct Bad {
    std::string pointer;
    nlohmann::json value;
    std::string message;
  };
  for (const Bad& bad : std::vector<Bad>{
           {"/workpiece/found_tubes/braces/0/radius", -0.1, "workpiece.found_tubes.braces[0].radius: must be a positive"},
           {"/workpiece/found_tubes/chord/axis", nlohmann::json::array({0, 0, 0}), "workpiece.found_tubes.chord.axis"},
           {"/workpiece/found_tubes/chord/half_length", "long", "workpiece.found_tubes.chord.half_length"},
           {"/workpiece/found_tubes/source", "laser", "workpiece.found_tubes.source: expected \"mesh\" or \"step\""},
           {"/workpiece/found_tubes/braces", nlohmann::json::array(), "workpiece.found_tubes.braces: must hold"},
           {"/workpiece/found_tubes/braces/0/radius", 0.3, "workpiece.found_tubes: braces[0].radius"}}) {
    auto doc = j;
    doc[nlohmann::json::json_pointer(bad.pointer)] = bad.value;
    writeText(dir / "bad.wcell", doc.dump());
    auto r = project::loadProject(dir / "bad.wcell");
    ASSERT_FALSE(r.ok()) << bad.pointer;
    EXPECT_NE(r.error().message.find(bad.message), std::string::npos) << r.error().message;
  }
}

/// A square chord (200 x 150 mm, along x) with a 100 x 80 mm brace at 60 deg on its top face, as
/// the rectangular-section fit reports them.
geometry::FoundJoint rectangularJoint() {
  auto tube = [](const Eigen::Vector3d& point, const Eigen::Vector3d& axis, const Eigen::Vector3d& width, double hw,
                 double hh, double halfLength) {
    FoundTube t;
    t.section = geometry::TubeSection::Rectangular;
    t.axisPoint = point;
    t.axis = axis.normalized();
    t.widthDirection = width.normalized();
    t.halfWidth = hw;
    t.halfHeight = hh;
    t.radius = std::hypot(hw, hh);
    t.halfLength = halfLength;
    t.wallThickness = 0.008;
    t.support = 160;
    return t;
  };
  const double c = 0.5, s = std::sqrt(3.0) / 2.0;  // 60 deg
  geometry::FoundJoint j;
  j.chord = tube({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.1, 0.075, 1.0);
  j.braces.push_back(tube(Eigen::Vector3d(0.1, 0, 0.075) + 0.2 * Eigen::Vector3d(c, 0, s), {c, 0, s}, {s, 0, -c}, 0.05,
                          0.04, 0.2));
  return j;
}

void expectSameSection(const FoundTube& a, const FoundTube& b) {
  expectSameTube(a, b);
  EXPECT_EQ(a.section, b.section);
  EXPECT_EQ(a.halfWidth, b.halfWidth);
  EXPECT_EQ(a.halfHeight, b.halfHeight);
  EXPECT_EQ(a.widthDirection, b.widthDirection);
}

TEST(FoundTubesProjectTest, RectangularTubesGiveSectionsAndWeldPathsAndReloadBitForBit) {
  TempDir dir;
  const project::Cell mesh = meshCell(dir);
  auto edited = project::setWorkpieceFoundJoint(mesh, rectangularJoint());
  ASSERT_TRUE(edited.ok()) << edited.error().message;
  auto sections = project::workpieceSections(edited->workpiece);
  ASSERT_TRUE(sections.ok()) << sections.error().message;
  ASSERT_FALSE(sections->empty());
  auto ids = project::weldSectionIds(*edited);
  ASSERT_TRUE(ids.ok()) << ids.error().message;
  auto joint = project::workpieceJoint(edited->workpiece);
  ASSERT_TRUE(joint.ok()) << joint.error().message;
  EXPECT_TRUE(joint->chordRectangular());
  auto path = weld::makeWeldPath(*joint, (*sections)[0], (*ids)[0], edited->workpiece.procedureFor((*ids)[0]));
  ASSERT_TRUE(path.ok()) << path.error().message;
  ASSERT_GE(path->points.size(), 2u);
  for (const auto& p : path->points) EXPECT_NEAR(p.station.point.position.z(), 0.075, 1e-9);  // on the chord's top face

  const auto file = dir / "rhs.wcell";
  ASSERT_TRUE(project::saveProject(*edited, file).ok());
  const auto j = nlohmann::json::parse(readFile(file).value());
  EXPECT_EQ(j["workpiece"]["found_tubes"]["chord"]["section"], "rectangular");
  auto again = project::loadProject(file);
  ASSERT_TRUE(again.ok()) << again.error().message;
  expectSameSection(edited->workpiece.foundJoint->chord, again->workpiece.foundJoint->chord);
  expectSameSection(edited->workpiece.foundJoint->braces[0], again->workpiece.foundJoint->braces[0]);
  auto reloaded = project::workpieceSections(again->workpiece);
  ASSERT_TRUE(reloaded.ok());
  ASSERT_EQ(reloaded->size(), sections->size());
  for (std::size_t k = 0; k < sections->size(); ++k)
    EXPECT_EQ((*sections)[k].T_part_approach.matrix(), (*reloaded)[k].T_part_approach.matrix());

  for (const auto& [pointer, value, message] : std::vector<std::tuple<std::string, nlohmann::json, std::string>>{
           {"/workpiece/found_tubes/chord/section", "oval", "workpiece.found_tubes.chord.section: expected \"round\" or \"rectangular\""},
           {"/workpiece/found_tubes/braces/0/half_width", -0.05, "workpiece.found_tubes.braces[0].half_width: must be a positive"},
           {"/workpiece/found_tubes/braces/0/width_direction", nlohmann::json::array({0, 0, 0}),
            "workpiece.found_tubes.braces[0].width_direction: must be a unit vector"},
           {"/workpiece/found_tubes/chord/radius", 0.2, "workpiece.found_tubes.chord.radius: must be hypot(half_width, half_height)"}}) {
    auto doc = j;
    doc[nlohmann::json::json_pointer(pointer)] = value;
    writeText(dir / "bad.wcell", doc.dump());
    auto r = project::loadProject(dir / "bad.wcell");
    ASSERT_FALSE(r.ok()) << pointer;
    EXPECT_NE(r.error().message.find(message), std::string::npos) << r.error().message;
  }
  // a brace hanging over the chord's face (400 mm across a 200 mm face) is refused on load too
  auto over = j;
  over["workpiece"]["found_tubes"]["braces"][0]["half_height"] = 0.2;
  over["workpiece"]["found_tubes"]["braces"][0]["radius"] = std::hypot(0.05, 0.2);
  writeText(dir / "over.wcell", over.dump());
  auto overhanging = project::loadProject(dir / "over.wcell");
  ASSERT_FALSE(overhanging.ok());
  EXPECT_NE(overhanging.error().message.find("braces[0] overhangs the chord by 100"), std::string::npos)
      << overhanging.error().message;

  auto missing = j;
  missing["workpiece"]["found_tubes"]["chord"].erase("half_height");
  writeText(dir / "missing.wcell", missing.dump());
  auto r = project::loadProject(dir / "missing.wcell");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("workpiece.found_tubes.chord.half_height"), std::string::npos) << r.error().message;
}

}  // namespace found_tubes_project_test
}  // namespace weldcell::test
