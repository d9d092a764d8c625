#pragma once
/// @file
/// @brief Shared by the fuzz targets: the input written to a file (the loaders take paths).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace weldcell::fuzz {

/// @brief A file of this process in the temp folder (tmpfs when /dev/shm exists), removed at exit.
class FuzzFile {
 public:
  explicit FuzzFile(const std::string& extension) {
    const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    path_ = dir / ("weldcell-fuzz-" + std::to_string(::getpid()) + extension);
  }
  ~FuzzFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  FuzzFile(const FuzzFile&) = delete;
  FuzzFile& operator=(const FuzzFile&) = delete;

  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (f != nullptr) {
      if (size > 0) std::fwrite(data, 1, size, f);
      std::fclose(f);
    }
    return path_;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace weldcell::fuzz
