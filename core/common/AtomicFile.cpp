#include "common/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>

namespace weldcell {
namespace {

std::string osError(const std::filesystem::path& p, const char* what) {
  return p.string() + ": " + what + ": " + std::strerror(errno);
}

std::mutex& hookMutex() {
  static std::mutex m;
  return m;
}

std::function<bool(std::size_t)>& writeHook() {
  static std::function<bool(std::size_t)> hook;
  return hook;
}

bool hookAllows(std::size_t written) {
  std::lock_guard lock(hookMutex());
  return !writeHook() || writeHook()(written);
}

bool writeAll(int fd, std::string_view content) {
  constexpr std::size_t kChunk = 64u << 10;
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    if (!hookAllows(content.size() - left)) {
      errno = ENOSPC;
      return false;
    }
    const ssize_t n = ::write(fd, data, std::min(left, kChunk));
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Renames the flushed temporary over `path` and fsyncs the folder; on failure removes `tmp`.
Status renameIntoPlace(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    Error e = Error::io(osError(path, "cannot replace file"));
    ::unlink(tmp.c_str());
    return e;
  }
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return Status::success();
}

}  // namespace

void setAtomicWriteHookForTesting(std::function<bool(std::size_t written)> hook) {
  std::lock_guard lock(hookMutex());
  writeHook() = std::move(hook);
}

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  return dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
}

Status commitTemporaryFile(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    Error e = Error::io(osError(path, "cannot flush the written file"));
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    return e;
  }
  ::close(fd);
  return renameIntoPlace(tmp, path);
}

Status writeFileAtomically(const std::filesystem::path& path, std::string_view content,
                           bool keepBackup) {
  namespace fs = std::filesystem;
  const fs::path tmp = temporaryPathFor(path);

  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    return Error::io(path.string() + ": cannot create the temporary file " + tmp.string() + ": " +
                     std::strerror(errno));
  if (!writeAll(fd, content) || ::fsync(fd) != 0) {
    Error e = Error::io(osError(path, "write failed"));
    ::close(fd);
    ::unlink(tmp.c_str());
    return e;
  }
  if (::close(fd) != 0) {
    Error e = Error::io(osError(path, "close failed"));
    ::unlink(tmp.c_str());
    return e;
  }
  if (keepBackup && fs::exists(path)) {
    std::error_code ec;
    fs::copy_file(path, fs::path(path.string() + ".bak"), fs::copy_options::overwrite_existing, ec);
    if (ec) {
      ::unlink(tmp.c_str());
      return Error::io(path.string() + ": cannot keep the previous version as .bak: " + ec.message());
    }
  }
  return renameIntoPlace(tmp, path);
}

Result<std::string> readFile(const std::filesystem::path& path, std::size_t maxBytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error::notFound(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) return Error::invalid(path.string() + ": is a directory, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error::io(path.string() + ": cannot read size: " + ec.message());
  if (size > maxBytes)
    return Error::invalid(path.string() + ": file is " + std::to_string(size) + " bytes, more than the limit of " +
                          std::to_string(maxBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(osError(path, "cannot open"));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Error::io(osError(path, "read failed"));
  return ss.str();
}

}  // namespace weldcell
