#include "common/InputFile.hpp"

#include <fstream>
#include <sstream>

namespace weldcell {

Result<std::uintmax_t> checkInputFile(const std::filesystem::path& path, std::string_view kind,
                                      std::uintmax_t maxBytes) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  const std::string k(kind);
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Error::notFound(name + ": no such file (" + k + " file not found)");
  if (fs::is_directory(st)) return Error::invalid(name + ": is a directory, not a " + k + " file");
  if (!fs::is_regular_file(st)) return Error::invalid(name + ": not a regular file (device, pipe or socket), not a " + k);
  const auto bytes = fs::file_size(path, ec);
  if (ec) return Error::io(name + ": cannot read its size: " + ec.message());
  if (bytes == 0) return Error::parse(name + ": empty file (0 bytes), not a " + k);
  if (bytes > maxBytes)
    return Error::invalid(name + ": " + std::to_string(bytes) + " bytes, more than the limit of " +
                          std::to_string(maxBytes) + " bytes for a " + k);
  return bytes;
}

Result<std::string> readInputFile(const std::filesystem::path& path, std::string_view kind,
                                  std::uintmax_t maxBytes) {
  auto bytes = checkInputFile(path, kind, maxBytes);
  if (!bytes) return bytes.error();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(path.string() + ": cannot open the " + std::string(kind) + " file for reading");
  std::string text(static_cast<std::size_t>(*bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return Error::io(path.string() + ": read failed");
  return text;
}

Result<std::string> readFileHead(const std::filesystem::path& path, std::size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(path.string() + ": cannot open for reading");
  std::string head(maxBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

Result<std::string> readFileFrom(const std::filesystem::path& path, std::uint64_t from) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Error::io(path.string() + ": cannot open for reading");
  const auto end = static_cast<std::uint64_t>(in.tellg());
  std::string text(static_cast<std::size_t>(end > from ? end - from : 0), '\0');
  in.seekg(static_cast<std::streamoff>(from));
  if (!in || !in.read(text.data(), static_cast<std::streamsize>(text.size())))
    return Error::io(path.string() + ": cannot read the file");
  return text;
}

}  // namespace weldcell
