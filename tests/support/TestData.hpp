#pragma once
/// @file
/// @brief Paths for tests: the source tree and ../shared/data (tests skip when absent).

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace weldcell::test {

inline std::filesystem::path sourceDir() { return WELDCELL_SOURCE_DIR; }

/// @brief ../shared/data, or empty when it is not there (then callers GTEST_SKIP()).
inline std::filesystem::path sharedDataDir() {
  if (const char* env = std::getenv("WELDCELL_SHARED_DATA")) return env;
  const std::filesystem::path p = WELDCELL_SHARED_DATA_DIR;
  return std::filesystem::is_directory(p) ? p : std::filesystem::path{};
}

/// @brief The bundled demo cell, projects/tky-demo/tky-demo.wcell.
inline std::filesystem::path demoCellFile() { return sourceDir() / "projects/tky-demo/tky-demo.wcell"; }

/// @brief The bundled ABB IRB 2600 URDF (resources/robots/abb_irb2600).
inline std::string irb2600Urdf() { return (sourceDir() / "resources/robots/abb_irb2600/abb_irb2600.urdf").string(); }

/// @brief The whole file as bytes (empty when it cannot be read: the test's next assertion fails).
inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// @brief Writes `text` as the whole file (binary, no newline translation), making its folder.
inline void writeText(const std::filesystem::path& p, const std::string& text) {
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// @brief How often `what` occurs in `text` (overlapping occurrences counted).
inline int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

/// @brief A fresh temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("weldcell-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::filesystem::path path_;
};

}  // namespace weldcell::test

#define WELDCELL_REQUIRE_SHARED_DATA()                                      \
  do {                                                                      \
    if (::weldcell::test::sharedDataDir().empty())                          \
      GTEST_SKIP() << "../shared/data is absent: skipping real-data test"; \
  } while (0)
