#include "project/Recovery.hpp"

#include "common/AtomicFile.hpp"
#include "common/InputFile.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::project {

std::filesystem::path recoveryPathFor(const std::filesystem::path& project) {
  return std::filesystem::path(project.string() + ".recovery");
}

Status writeRecovery(const Cell& cell, const std::filesystem::path& project) {
  auto text = serializeProject(cell, project);
  if (!text) return text.error();
  return writeFileAtomically(recoveryPathFor(project), *text);
}

std::optional<std::filesystem::path> findNewerRecovery(const std::filesystem::path& project) {
  namespace fs = std::filesystem;
  const fs::path r = recoveryPathFor(project);
  std::error_code ec;
  if (!fs::is_regular_file(r, ec)) return std::nullopt;
  const auto recoveryTime = fs::last_write_time(r, ec);
  if (ec) return std::nullopt;
  if (!fs::exists(project, ec)) return r;
  const auto projectTime = fs::last_write_time(project, ec);
  if (ec || recoveryTime > projectTime) return r;
  return std::nullopt;
}

Result<Cell> loadRecovery(const std::filesystem::path& project) {
  const auto r = recoveryPathFor(project);
  auto text = readInputFile(r, "recovery", 64u << 20);
  if (!text) return text.error();
  auto cell = parseProject(*text, project);
  if (!cell) {
    std::string why = cell.error().message;
    const std::string prefix = project.string() + ": ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    return Error{cell.error().code, r.string() + ": " + why};
  }
  return cell;
}

void discardRecovery(const std::filesystem::path& project) {
  std::error_code ec;
  std::filesystem::remove(recoveryPathFor(project), ec);
}

}  // namespace weldcell::project
