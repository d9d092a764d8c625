// Saving a project is atomic: a failed save leaves the previous file as it was.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>

#include "CellTestSupport.hpp"
#include "TestData.hpp"
#include "common/AtomicFile.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::test {
namespace {

std::size_t filesIn(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicSaveTest, MissingFolderFailsNamingTheFileAndCreatesNothing) {
  TempDir dir;
  const auto file = dir / "no-such-folder/cell.wcell";
  const Status s = project::saveProject(makeFullCell(dir.path()), file);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, Error::Code::IoError);
  EXPECT_NE(s.error().message.find("cell.wcell"), std::string::npos) << s.error().message;
  EXPECT_EQ(filesIn(dir.path()), 0u);
}

/// Runs as root too: a file-size limit makes write() fail half-way (EFBIG), as a full disk would.
TEST(AtomicSaveTest, WriteFailingHalfWayLeavesTheOldFile) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  project::Cell small = makeFullCell(dir.path());
  small.goals.clear();
  small.fixtures.clear();
  ASSERT_TRUE(project::saveProject(small, file).ok());
  const std::string before = readText(file);

  project::Cell big = makeFullCell(dir.path());
  for (int i = 0; i < 200; ++i) {
    project::Goal g = big.goals[1];
    g.name = "goal_" + std::to_string(i);
    big.goals.push_back(g);
  }
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = before.size() + 100;  // enough for the old file, not for the new one
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  const Status s = project::saveProject(big, file);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);

  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, Error::Code::IoError);
  EXPECT_NE(s.error().message.find("cell.wcell"), std::string::npos) << s.error().message;
  EXPECT_EQ(readText(file), before);
  // No temporary file is left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  auto still = project::loadProject(file);
  ASSERT_TRUE(still.ok()) << still.error().message;
  EXPECT_TRUE(still->goals.empty());
}

/// The write seam of AtomicFile fails the save after the first chunk: a crash or a full disk
/// in the middle of the write. The project and its backup are as before; no temporary is left.
TEST(AtomicSaveTest, ASaveKilledMidwayLeavesTheProjectAndItsBackupIntact) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  project::Cell cell = makeFullCell(dir.path());
  cell.name = "first";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  cell.name = "second";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  const std::string before = readText(file), backup = readText(dir / "cell.wcell.bak");

  for (int i = 0; i < 1000; ++i) {  // more than one 64 KiB chunk
    project::Goal g = cell.goals[1];
    g.name = "goal_" + std::to_string(i);
    cell.goals.push_back(g);
  }
  cell.name = "third";
  std::size_t calls = 0;
  setAtomicWriteHookForTesting([&calls](std::size_t written) {
    ++calls;
    return written == 0;  // the first chunk goes through, the second fails
  });
  const Status s = project::saveProject(cell, file);
  setAtomicWriteHookForTesting({});
  ASSERT_FALSE(s.ok());
  EXPECT_GE(calls, 2u) << "the failure must come after part of the file was written";
  EXPECT_EQ(s.error().code, Error::Code::IoError);
  EXPECT_NE(s.error().message.find("cell.wcell: write failed"), std::string::npos) << s.error().message;
  EXPECT_EQ(readText(file), before);
  EXPECT_EQ(readText(dir / "cell.wcell.bak"), backup);
  EXPECT_EQ(filesIn(dir.path()), 2u) << "no temporary file is left";
  auto still = project::loadProject(file);
  ASSERT_TRUE(still.ok()) << still.error().message;
  EXPECT_EQ(still->name, "second");
}

TEST(AtomicSaveTest, AProjectThatFailsToLoadIsLeftUntouched) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  const std::string broken = R"({"format": "weldcell-project", "version": 2, "robot": {"urdf": 3}})";
  std::ofstream(file) << broken;
  const auto t = std::filesystem::last_write_time(file);
  auto r = project::loadProject(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("robot.urdf"), std::string::npos) << r.error().message;
  EXPECT_EQ(readText(file), broken);
  EXPECT_EQ(std::filesystem::last_write_time(file), t);
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicSaveTest, SavingOverAFileKeepsTheOldOneAsBackup) {
  TempDir dir;
  const auto file = dir / "cell.wcell";
  project::Cell cell = makeFullCell(dir.path());
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  const std::string first = readText(file);
  cell.name = "renamed";
  ASSERT_TRUE(project::saveProject(cell, file).ok());
  EXPECT_EQ(readText(dir / "cell.wcell.bak"), first);
  auto loaded = project::loadProject(file);
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(loaded->name, "renamed");
}

}  // namespace
}  // namespace weldcell::test
