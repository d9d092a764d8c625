// weldcell-cli acm: compute a robot's allowed-collision matrix by sampling and store it beside
// the URDF, where loading a cell finds it (project::acmPathFor).
#include <map>

#include "Command.hpp"
#include "common/AtomicFile.hpp"
#include "kinematics/UrdfLoader.hpp"
#include "project/CellCollision.hpp"

namespace weldcell::cli {
namespace acm_command {  // file-local (named: the CLI is a unity build)

struct Options {
  std::string urdf, out;
  std::vector<std::string> packagePaths;
  int samples = 10000;
  long long seed = 1;
};

int run(const Options& o, const Context& ctx) {
  if (o.samples < 1) return ctx.fail(Error::invalid("--samples must be at least 1"));
  if (o.seed < 0) return ctx.fail(Error::invalid("--seed must not be negative"));
  kinematics::UrdfLoadOptions lo;
  for (const auto& p : o.packagePaths) lo.packagePaths.emplace_back(p);
  lo.useRosPackagePathEnv = true;
  auto robot = kinematics::loadUrdf(o.urdf, lo);
  if (!robot) return ctx.fail(robot.error());
  auto acm = project::computeRobotAllowedCollisions(*robot, o.samples, static_cast<std::uint64_t>(o.seed));
  if (!acm) return ctx.fail(acm.error().withContext(o.urdf));
  const std::filesystem::path out = o.out.empty() ? project::acmPathFor(o.urdf) : std::filesystem::path(o.out);
  if (auto st = writeFileAtomically(out, acm->toJson() + "\n"); !st) return ctx.fail(st.error());
  std::map<std::string, int> byReason;
  for (const auto& [a, b] : acm->pairs()) ++byReason[collision::toString(*acm->reason(a, b))];
  ctx.out << out.string() << ": robot '" << acm->robot << "' (fingerprint " << acm->robotFingerprint << "), "
          << acm->size() << " allowed pairs (";
  bool first = true;
  for (const auto& [r, n] : byReason) {
    ctx.out << (first ? "" : ", ") << n << ' ' << r;
    first = false;
  }
  ctx.out << ") from " << o.samples << " samples, seed " << o.seed << '\n';
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_option("ROBOT", o->urdf, "The robot's URDF file")->required();
  sub.add_option("--out", o->out, "Where to write it (default: <urdf stem>.acm.json beside the URDF, where cells look)");
  sub.add_option("--samples", o->samples, "Random configurations sampled")->capture_default_str();
  sub.add_option("--seed", o->seed, "RNG seed")->capture_default_str();
  sub.add_option("--package-path", o->packagePaths, "Folder holding packages for package:// URIs (repeatable)");
  return [o](const Context& ctx) { return run(*o, ctx); };
}

const Registrar registrar{{"acm", "Compute a robot's allowed-collision matrix and store it beside its URDF", setup}};

}  // namespace acm_command
}  // namespace weldcell::cli
