#include "common/DataPaths.hpp"

#include <cstdlib>
#include <system_error>

namespace weldcell {
namespace {

bool holdsResources(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "resources", ec);
}

std::filesystem::path absoluteNormal(const std::filesystem::path& p) {
  std::error_code ec;
  auto a = std::filesystem::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

/// "/usr/share/weldcell/" -> "/usr/share/weldcell"
std::filesystem::path withoutTrailingSlash(std::filesystem::path p) {
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

}  // namespace

Result<std::filesystem::path> findDataDir(const DataDirSearch& search) {
  if (!search.envValue.empty()) {
    const auto dir = withoutTrailingSlash(absoluteNormal(search.envValue));
    if (holdsResources(dir)) return dir;
    return Error::notFound(std::string(kDataDirEnv) + "=" + search.envValue +
                           ": no resources/ folder there (it names the folder holding resources/ and projects/)");
  }
  if (search.executable.empty())
    return Error::notFound(std::string("no WeldCell data folder: the running program's path is unknown; set ") +
                           kDataDirEnv + " to the folder holding resources/ and projects/");
  const auto dir = withoutTrailingSlash(absoluteNormal(search.executable.parent_path() / kDataDirFromBinDir));
  if (holdsResources(dir)) return dir;
  return Error::notFound("no WeldCell data folder: " + (dir / "resources").string() + " does not exist; set " +
                         kDataDirEnv + " to the folder holding resources/ and projects/");
}

std::filesystem::path currentExecutable() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : p;
}

Result<std::filesystem::path> dataDir() {
  DataDirSearch s;
  if (const char* env = std::getenv(kDataDirEnv)) s.envValue = env;
  s.executable = currentExecutable();
  return findDataDir(s);
}

Result<std::filesystem::path> demoProjectFile() {
  auto dir = dataDir();
  if (!dir) return dir.error();
  return *dir / "projects/tky-demo/tky-demo.wcell";
}

}  // namespace weldcell
