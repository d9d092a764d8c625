// Autosave: the recovery file is written atomically, found when newer than the project,
// loaded as the project, and removed by the next successful save.
#include "project/Recovery.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

void makeOlder(const std::filesystem::path& p) {
  std::filesystem::last_write_time(p, std::filesystem::last_write_time(p) - std::chrono::minutes(5));
}

TEST(RecoveryTest, ARecoveryFileNewerThanItsProjectIsFoundAndLoaded) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  project::Cell cell = makeFullCell(dir.path());
  cell.name = "saved";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  makeOlder(file);
  EXPECT_FALSE(project::findNewerRecovery(file).has_value());

  cell.name = "edited, not saved";
  cell.goals.pop_back();
  ASSERT_TRUE(project::writeRecovery(cell, file).ok());
  EXPECT_EQ(project::recoveryPathFor(file), dir / "cell.wcell.recovery");
  const auto found = project::findNewerRecovery(file);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, dir / "cell.wcell.recovery");

  auto recovered = project::loadRecovery(file);
  ASSERT_TRUE(recovered.ok()) << recovered.error().message;
  EXPECT_EQ(recovered->name, "edited, not saved");
  EXPECT_EQ(recovered->goals.size(), cell.goals.size());
  EXPECT_EQ(recovered->sourcePath, file);
  EXPECT_EQ(recovered->robot.urdf, cell.robot.urdf) << "relative paths resolve as for the project";
  auto project = project::loadProject(file);
  ASSERT_TRUE(project.ok());
  EXPECT_EQ(project->name, "saved") << "autosave does not touch the project";

  ASSERT_TRUE(project::saveProject(*recovered, file).ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "cell.wcell.recovery")) << "a save removes the recovery file";
  EXPECT_FALSE(project::findNewerRecovery(file).has_value());
}

TEST(RecoveryTest, AnOlderRecoveryFileIsNotOffered) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  project::Cell cell = makeFullCell(dir.path());
  ASSERT_TRUE(project::writeRecovery(cell, file).ok());
  makeOlder(project::recoveryPathFor(file));
  EXPECT_TRUE(project::findNewerRecovery(file).has_value()) << "no project at all: the recovery is all there is";
  ASSERT_TRUE(writeFileAtomically(file, project::serializeProject(cell, file).value()).ok());
  EXPECT_FALSE(project::findNewerRecovery(file).has_value());
  project::discardRecovery(file);
  EXPECT_FALSE(std::filesystem::exists(project::recoveryPathFor(file)));
}

TEST(RecoveryTest, ACorruptRecoveryFileIsAnErrorNamingIt) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  std::ofstream(project::recoveryPathFor(file)) << R"({"format": "weldcell-project", "version": 2, "robot": )";
  auto r = project::loadRecovery(file);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind((dir / "cell.wcell.recovery").string() + ": not valid JSON", 0), 0u)
      << r.error().message;
  std::ofstream(project::recoveryPathFor(file), std::ios::trunc).close();
  r = project::loadRecovery(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("empty file"), std::string::npos) << r.error().message;
}

TEST(RecoveryTest, AFailedAutosaveLeavesThePreviousRecoveryFile) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  project::Cell cell = makeFullCell(dir.path());
  cell.name = "first autosave";
  ASSERT_TRUE(project::writeRecovery(cell, file).ok());
  cell.name = "second autosave";
  setAtomicWriteHookForTesting([](std::size_t) { return false; });
  const Status s = project::writeRecovery(cell, file);
  setAtomicWriteHookForTesting({});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cell.wcell.recovery"), std::string::npos) << s.error().message;
  EXPECT_EQ(project::loadRecovery(file).value().name, "first autosave");
}

}  // namespace
}  // namespace weldcell::test
