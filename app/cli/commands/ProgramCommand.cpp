// weldcell-cli program: the whole checked weld program of a cell — every section's approach,
// weld (the torch on the seam at the procedure's speed) and retract, the transitions between
// them — written as ABB RAPID with ArcWelding instructions, CSV and JSON.
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "ProgramSummary.hpp"
#include "common/Units.hpp"
#include "project/WeldJob.hpp"

namespace weldcell::cli {
namespace program_command {  // file-local (named: the CLI is a unity build)

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct Options {
  std::string project;
  std::string out;
  std::vector<std::string> formats;
  std::vector<std::string> sections;
  bool reorder = false;
  bool noReturn = false;
  bool force = false;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  auto model = project::loadCellModel(o.project);
  if (!model) return ctx.fail(model.error());
  project::WeldJobOptions job;
  job.program.sections = o.sections;
  job.program.reorder = o.reorder;
  job.program.returnHome = !o.noReturn;
  job.outDir = o.out;
  job.stem = fs::path(o.project).stem().string();
  job.force = o.force;
  if (!o.formats.empty()) {
    job.formats.clear();
    for (const auto& f : o.formats) {
      auto pf = project::parseProgramFormat(f);
      if (!pf) return ctx.fail(pf.error().withContext("--format"));
      job.formats.push_back(*pf);
    }
  }
  auto result = project::runWeldJob(*model, job);
  if (!result) return ctx.fail(result.error());
  const auto& plan = result->plan;
  if (o.json) {
    ordered_json j = programSummaryJson(plan);
    ordered_json files = ordered_json::array();
    for (const auto& f : result->written) files.push_back(f.string());
    j["written"] = files;
    j["time_s"] = result->programTime + result->exportTime;
    ctx.out << j.dump(2) << '\n';
  } else {
    ctx.out << "weld program of " << o.project << ":\n";
    printProgramSummary(ctx.out, plan, "  ");
    for (const auto& f : result->written) ctx.out << "  wrote " << f.string() << '\n';
  }
  if (!plan.ok) return ctx.fail("program: " + plan.message + (result->written.empty() ? " (nothing written)" : " (written with --force)"));
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "The project file (.wcell)")->required();
  sub.add_option("--out", opt->out, "Folder for <project stem>.mod, .csv, .json")->required();
  sub.add_option("--format", opt->formats, "rapid, csv or json (repeatable; default: all three)");
  sub.add_option("--section", opt->sections, "Weld only these sections, in this order (repeatable)");
  sub.add_flag("--reorder", opt->reorder, "Reorder the sections to shorten the transitions");
  sub.add_flag("--no-return", opt->noReturn, "End at the last retract instead of home");
  sub.add_flag("--force", opt->force, "Write a program that failed its check or a weld speed (recorded in the files)");
  sub.add_flag("--json", opt->json, "Print the summary as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"program", "Make the whole checked weld program and write it as ArcWelding RAPID, CSV and JSON", setup}};

}  // namespace program_command
}  // namespace weldcell::cli
