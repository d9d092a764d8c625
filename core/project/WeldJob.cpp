#include "project/WeldJob.hpp"

#include <chrono>

#include "common/AtomicFile.hpp"
#include "export/WeldProgramRapid.hpp"
#include "export/WeldProgramTable.hpp"
#include "perception/ModelCloud.hpp"
#include "project/CellCollision.hpp"
#include "project/CellPerception.hpp"
#include "project/WorkpiecePose.hpp"

namespace weldcell::project {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Every file's text first (a refusal writes nothing), then each written atomically.
Result<std::vector<std::filesystem::path>> writeProgram(const CellModel& model, const WeldProgramPlan& plan,
                                                        const WeldJobOptions& o) {
  const auto doc = exporting::makeWeldProgramDocument(model.robot, plan.program);
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (ProgramFormat f : o.formats) {
    Result<std::string> text = f == ProgramFormat::Rapid ? [&] {
      exporting::WeldRapidOptions ro;
      ro.force = o.force;
      return exporting::writeWeldRapid(doc, ro);
    }()
                              : f == ProgramFormat::Csv ? exporting::writeWeldCsv(doc, o.force)
                                                        : exporting::writeWeldJson(doc, o.force);
    const std::filesystem::path path = o.outDir / (o.stem + extension(f));
    if (!text) return text.error().withContext(path.string());
    files.emplace_back(path, std::move(*text));
  }
  std::error_code ec;
  std::filesystem::create_directories(o.outDir, ec);
  if (ec) return Error::io(o.outDir.string() + ": cannot create folder: " + ec.message());
  std::vector<std::filesystem::path> written;
  for (const auto& [path, text] : files) {
    if (auto st = writeFileAtomically(path, text); !st) return st.error();
    written.push_back(path);
  }
  return written;
}

}  // namespace

const char* extension(ProgramFormat f) {
  switch (f) {
    case ProgramFormat::Rapid: return ".mod";
    case ProgramFormat::Csv: return ".csv";
    case ProgramFormat::Json: return ".json";
  }
  return ".mod";
}

Result<ProgramFormat> parseProgramFormat(const std::string& text) {
  if (text == "rapid") return ProgramFormat::Rapid;
  if (text == "csv") return ProgramFormat::Csv;
  if (text == "json") return ProgramFormat::Json;
  return Error::invalid("format: expected rapid, csv or json, found \"" + text + "\"");
}

Result<WeldJobResult> runWeldJob(const CellModel& model, const WeldJobOptions& options, const Progress& progress) {
  WeldJobResult out;
  out.model = model;
  const bool registering = !options.clouds.empty();
  const double regShare = registering ? 0.3 : 0.0;

  // 1. Registration: the virtual workpiece and its goals move to the real one's pose.
  if (registering) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto cloud = perception::makeModelCloud(model.workpiece, {}, subRange(progress, 0.0, 0.1));
    if (!cloud) return cloud.error().withContext(model.cell.sourcePath.string());
    const auto settings = options.registration ? *options.registration : cellRegistrationSettings(model);
    auto reg = perception::registerModel(*cloud, options.clouds, settings, subRange(progress, 0.1, regShare));
    if (!reg) return reg.error();
    out.registration = *reg;
    out.registrationTime = secondsSince(t0);
    if (!reg->converged) return Error::failed("registration did not converge: " + reg->message);
    Cell moved = model.cell;
    setWorkpiecePose(moved, reg->T_scene_model);
    auto rebuilt = rebuildCellModel(model, moved);
    if (!rebuilt) return rebuilt.error();
    out.model = std::move(*rebuilt);
  }
  if (progress.cancelled()) return Error::cancelled();

  // 2. The weld program against the collision world of the cell as it is now.
  const auto t1 = std::chrono::steady_clock::now();
  auto world = makeCollisionWorld(out.model);
  if (!world) return world.error();
  auto plan = planWeldProgram(out.model, *world, options.program, subRange(progress, regShare, 0.95));
  if (!plan) return plan.error();
  out.plan = std::move(*plan);
  out.programTime = secondsSince(t1);

  // 3. Export: only a whole, checked program. `force` overrides the dense check and a weld speed
  // not held (recorded in the files), never a missing section or transition.
  const auto t2 = std::chrono::steady_clock::now();
  if (!options.outDir.empty() && (out.plan.ok || (out.plan.complete && options.force))) {
    auto written = writeProgram(out.model, out.plan, options);
    if (!written) return written.error();
    out.written = std::move(*written);
  }
  out.exportTime = secondsSince(t2);
  progress.report(1.0, "done");
  return out;
}

}  // namespace weldcell::project
