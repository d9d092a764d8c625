#pragma once
/// @file
/// @brief Where the programs' run-time data is: the folder holding `resources/` (robots, torch)
/// and `projects/` (the demo cell), found relative to the running binary, never compiled in.
///
/// Installed (`cmake --install`, the .deb): `<prefix>/bin/weldcell-cli` finds
/// `<prefix>/share/weldcell`. The build tree has the same layout: configuring makes
/// `<build>/share/weldcell/{resources,projects}` links to the source tree's folders, so
/// `<build>/bin/weldcell-cli` finds them the same way. `WELDCELL_DATA_DIR` overrides both.

#include <filesystem>
#include <string>

#include "common/Result.hpp"

namespace weldcell {

/// @brief The environment variable that names the data folder, overriding the lookup.
inline constexpr const char* kDataDirEnv = "WELDCELL_DATA_DIR";

/// @brief The data folder relative to a binary's folder: `../share/weldcell` (FHS, GNUInstallDirs).
inline constexpr const char* kDataDirFromBinDir = "../share/weldcell";

/// @brief What the lookup looks at, passed in so tests can give their own.
struct DataDirSearch {
  std::string envValue;              ///< the value of WELDCELL_DATA_DIR; empty when unset
  std::filesystem::path executable;  ///< the running program's file; empty when unknown
};

/// @brief The data folder: `envValue` when set (an error when it holds no `resources/`: a
/// folder the user named is not silently replaced), else `<folder of executable>/../share/weldcell`
/// when it holds `resources/`. The path is absolute and lexically normal (`/usr/share/weldcell`).
/// The error says where it looked and names WELDCELL_DATA_DIR.
Result<std::filesystem::path> findDataDir(const DataDirSearch& search);

/// @brief The running program's file (/proc/self/exe on Linux); empty when it cannot be read.
std::filesystem::path currentExecutable();

/// @brief findDataDir for this process: WELDCELL_DATA_DIR and currentExecutable().
Result<std::filesystem::path> dataDir();

/// @brief The bundled TKY demo cell in dataDir(): `projects/tky-demo/tky-demo.wcell`.
Result<std::filesystem::path> demoProjectFile();

}  // namespace weldcell
