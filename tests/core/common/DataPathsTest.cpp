// The data folder's lookup: WELDCELL_DATA_DIR, else ../share/weldcell next to the binary (the
// installed layout, which the build tree copies with links). Folders are made in a temp dir.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "common/DataPaths.hpp"

namespace weldcell {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

/// <root>/bin/weldcell-cli and <root>/share/weldcell/resources, as `cmake --install` makes them.
fs::path makeInstalledLayout(const fs::path& root) {
  fs::create_directories(root / "bin");
  test::writeText(root / "bin/weldcell-cli", "");
  fs::create_directories(root / "share/weldcell/resources/robots");
  fs::create_directories(root / "share/weldcell/projects/tky-demo");
  return root / "bin/weldcell-cli";
}

TEST(DataPathsTest, FindsShareWeldcellNextToTheBinary) {
  TempDir dir;
  const auto exe = makeInstalledLayout(dir / "usr");
  const auto found = findDataDir({"", exe});
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(found->string(), (dir / "usr/share/weldcell").lexically_normal().string());
  EXPECT_TRUE(found->is_absolute());
}

TEST(DataPathsTest, TheEnvironmentOverridesTheBinarysFolder) {
  TempDir dir;
  const auto exe = makeInstalledLayout(dir / "usr");
  fs::create_directories(dir / "elsewhere/resources");
  const auto found = findDataDir({(dir / "elsewhere/").string(), exe});
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(found->string(), (dir / "elsewhere").lexically_normal().string());  // no trailing slash
}

TEST(DataPathsTest, AnEnvironmentFolderWithoutResourcesIsAnErrorNotIgnored) {
  TempDir dir;
  const auto exe = makeInstalledLayout(dir / "usr");
  const auto found = findDataDir({(dir / "nothing-here").string(), exe});
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error().code, Error::Code::NotFound);
  EXPECT_NE(found.error().message.find("WELDCELL_DATA_DIR="), std::string::npos) << found.error().message;
  EXPECT_NE(found.error().message.find("nothing-here"), std::string::npos) << found.error().message;
}

TEST(DataPathsTest, NoDataFolderSaysWhereItLookedAndWhatToSet) {
  TempDir dir;
  fs::create_directories(dir / "opt/bin");
  const auto found = findDataDir({"", dir / "opt/bin/weldcell-cli"});
  ASSERT_FALSE(found.ok());
  const auto& m = found.error().message;
  EXPECT_NE(m.find((dir / "opt/share/weldcell/resources").lexically_normal().string()), std::string::npos) << m;
  EXPECT_NE(m.find("WELDCELL_DATA_DIR"), std::string::npos) << m;
}

TEST(DataPathsTest, AnUnknownExecutableWithoutTheEnvironmentIsAnError) {
  const auto found = findDataDir({"", {}});
  ASSERT_FALSE(found.ok());
  EXPECT_NE(found.error().message.find("WELDCELL_DATA_DIR"), std::string::npos) << found.error().message;
}

TEST(DataPathsTest, ARelativeEnvironmentFolderIsMadeAbsolute) {
  TempDir dir;
  fs::create_directories(dir / "data/resources");
  const auto cwd = fs::current_path();
  fs::current_path(dir.path());
  const auto found = findDataDir({"./data", {}});
  fs::current_path(cwd);
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(found->string(), fs::absolute(dir / "data").lexically_normal().string());
}

TEST(DataPathsTest, ThisProcessHasAnExecutablePath) {
  const auto exe = currentExecutable();
  ASSERT_FALSE(exe.empty());
  EXPECT_EQ(exe.filename().string(), "weldcell_common_tests");
}

}  // namespace
}  // namespace weldcell
