#include "project/ProjectFile.hpp"

#include "common/AtomicFile.hpp"
#include "common/InputFile.hpp"
#include "project/Recovery.hpp"
#include "project/detail/ProjectJson.hpp"

namespace weldcell::project {
namespace {

using detail::Json;

std::filesystem::path baseDirOf(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec);
  return (ec ? path : abs).lexically_normal().parent_path();
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string plainJsonMessage(const std::string& what) {
  const auto close = what.find("] ");
  return (what.rfind("[json.exception", 0) == 0 && close != std::string::npos) ? what.substr(close + 2) : what;
}

}  // namespace

int currentProjectVersion() { return detail::kCurrentVersion; }

Result<Cell> parseProject(const std::string& text, const std::filesystem::path& path) {
  const std::string file = path.string();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    return Error::parse(file + ": empty file (expected a WeldCell project, JSON)");
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for numbers like 1e400
    return Error::parse(file + ": not valid JSON (truncated or corrupt?): " + plainJsonMessage(e.what()));
  }
  if (!doc.is_object()) return Error::parse(file + ": expected a JSON object at the top level, found " + detail::typeName(doc));

  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || format->get<std::string>() != detail::kFormatName)
    return Error::parse(file + ": format: expected \"" + detail::kFormatName + "\"" +
                        (format == doc.end() ? std::string(" (member missing): not a WeldCell project")
                                             : ", found " + format->dump()));
  const auto version = doc.find("version");
  if (version == doc.end()) return Error::parse(file + ": version: missing (required)");
  if (!version->is_number_integer()) return Error::parse(file + ": version: expected an integer, found " + version->dump());
  const long long v = version->get<long long>();
  if (v > detail::kCurrentVersion)
    return Error::unsupported(file + ": written by a newer WeldCell (version " + std::to_string(v) +
                              "); this build reads up to " + std::to_string(detail::kCurrentVersion));
  if (v < 1) return Error::parse(file + ": version: " + std::to_string(v) + " is not a WeldCell project version");

  try {
    if (v == 1) {
      try {
        detail::migrateV1ToV2(doc);
      } catch (const detail::FieldError& e) {
        return Error::parse(file + ": " + e.field + ": " + e.message + " (while migrating version 1)");
      }
    }
    if (v <= 2) detail::migrateV2ToV3(doc);
    if (v <= 3) detail::migrateV3ToV4(doc);
    if (v <= 4) detail::migrateV4ToV5(doc);
    if (v <= 5) detail::migrateV5ToV6(doc);
    Cell cell = detail::cellFromJson(doc, baseDirOf(path));
    cell.sourcePath = path;
    return cell;
  } catch (const detail::FieldError& e) {
    return Error::parse(file + ": " + e.field + ": " + e.message);
  } catch (const Json::exception& e) {  // a bug in the mapping, reported rather than crashing
    return Error::parse(file + ": " + plainJsonMessage(e.what()));
  }
}

Result<Cell> loadProject(const std::filesystem::path& path) {
  auto text = readInputFile(path, "project", 64u << 20);
  if (!text) return text.error();
  return parseProject(*text, path);
}

Result<std::string> serializeProject(const Cell& cell, const std::filesystem::path& path) {
  const std::string file = path.string();
  std::string text;
  try {
    text = detail::cellToJson(cell, baseDirOf(path)).dump(2) + "\n";
  } catch (const Json::exception& e) {  // e.g. invalid UTF-8 in a name
    return Error::invalid(file + ": not saved: " + plainJsonMessage(e.what()));
  }
  auto check = parseProject(text, path);
  if (!check) {
    std::string why = check.error().message;
    if (why.rfind(file + ": ", 0) == 0) why = why.substr(file.size() + 2);
    return Error{check.error().code, file + ": not saved: " + why};
  }
  return text;
}

Status saveProject(const Cell& cell, const std::filesystem::path& path) {
  auto text = serializeProject(cell, path);
  if (!text) return text.error();
  if (auto st = writeFileAtomically(path, *text, /*keepBackup=*/true); !st) return st;
  discardRecovery(path);  // the saved file now holds what the recovery file held
  return Status::success();
}

}  // namespace weldcell::project
