// The GUI's shell on a terminal without a display: --help and --version answer, a GUI start
// says in one line what to do and exits 1 (not Qt's abort on the missing platform plugin).
#include <gtest/gtest.h>

#include "RunCli.hpp"
#include "common/Version.hpp"

namespace weldcell::test {
namespace {

/// No X11 or Wayland display and no Qt platform chosen: a bare terminal or ssh session.
CliRun runGuiWithoutDisplay(const std::vector<std::string>& args) {
  return runProgram(WELDCELL_GUI, args, "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM");
}

TEST(GuiShellTest, HelpWorksWithoutADisplay) {
  const auto r = runGuiWithoutDisplay({"--help"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("--screenshot"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--language"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--demo"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("platform plugin"), std::string::npos) << r.err;
}

TEST(GuiShellTest, VersionWorksWithoutADisplay) {
  const auto r = runGuiWithoutDisplay({"--version"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(kVersion), std::string::npos) << r.out;
}

TEST(GuiShellTest, UnknownOptionIsAUsageErrorWithoutADisplay) {
  const auto r = runGuiWithoutDisplay({"--no-such-option"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("no-such-option"), std::string::npos) << r.err;
}

TEST(GuiShellTest, GuiStartWithoutADisplaySaysWhatToDo) {
  const auto r = runGuiWithoutDisplay({std::string(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("weldcell: no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("weldcell-cli"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("platform plugin"), std::string::npos) << r.err;
  // one line
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST(GuiShellTest, DemoWithoutADataFolderSaysWhereToPointIt) {
  TempDir empty;
  const auto r = runProgram(WELDCELL_GUI, {"--demo"},
                            "env QT_QPA_PLATFORM=offscreen WELDCELL_DATA_DIR=" + shellQuote(empty.path().string()));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("weldcell: --demo: WELDCELL_DATA_DIR=" + empty.path().string()), std::string::npos) << r.err;
}

}  // namespace
}  // namespace weldcell::test
