// weldcell-cli goals: every goal of a cell with all its IK solutions and their flags.
#include <iomanip>
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "common/Units.hpp"
#include "geometry/Pose.hpp"
#include "project/CellModel.hpp"
#include "project/CellCollision.hpp"
#include "project/GoalReach.hpp"
#include "project/ProjectFile.hpp"
#include "project/SectionGoals.hpp"

namespace weldcell::cli {
namespace goals_command {  // file-local (named: the CLI is a unity build)

using nlohmann::ordered_json;

ordered_json degrees(const kinematics::JointVector& q) {
  ordered_json a = ordered_json::array();
  for (Eigen::Index i = 0; i < q.size(); ++i) a.push_back(units::radToDeg(q[i]));
  return a;
}

struct Options {
  std::string project;
  bool json = false;
  bool fromSections = false;
  bool noCollisions = false;
  std::string save;
};

int run(const Options& o, const Context& ctx) {
  project::CellModelOptions options;
  options.loadMeshes = !o.noCollisions;  // meshes only matter to the collision check
  auto model = project::loadCellModel(o.project, options);
  if (!model) return ctx.fail(model.error());
  project::CollisionCheck collisionFree;
  std::optional<collision::CollisionWorld> world;
  if (!o.noCollisions) {
    auto w = project::makeCollisionWorld(*model);
    if (!w) return ctx.fail(w.error());
    world = std::move(*w);
    collisionFree = project::collisionCheckOf(*world);
  }
  if (o.fromSections) {
    if (!model->cell.workpiece.hasSeams())
      return ctx.fail(o.project + ": --from-sections needs a tubular-joint workpiece or a mesh with the tubes found in it "
                                  "(this one is a mesh without)");
    project::SectionGoalOptions so;
    so.collisionFree = collisionFree;
    model->cell.goals = project::goalsFromSections(*model, so);
  }
  const auto reaches = project::solveGoals(*model, collisionFree);
  if (!o.save.empty()) {
    if (!o.fromSections) return ctx.fail("goals: --save takes the goals --from-sections; without it there is nothing new to save");
    if (auto st = project::saveProject(model->cell, o.save); !st) return ctx.fail(st.error());
  }

  if (o.json) {
    ordered_json goals = ordered_json::array();
    for (std::size_t g = 0; g < reaches.size(); ++g) {
      const auto& r = reaches[g];
      const auto& goal = model->cell.goals[g];
      const auto xq = geometry::toXyzQuat(goal.T_world_tcp);
      ordered_json sols = ordered_json::array();
      for (const auto& s : r.solutions)
        sols.push_back({{"joints_deg", degrees(s.q)},
                        {"within_limits", s.withinLimits},
                        {"collision_free", s.collisionFree ? ordered_json(*s.collisionFree) : ordered_json()}});
      ordered_json jg = {{"name", r.goal},
                         {"position", {xq[0], xq[1], xq[2]}},
                         {"quaternion", {xq[3], xq[4], xq[5], xq[6]}},
                         {"reachable", r.reachable()},
                         {"status", std::string(kinematics::toString(r.status))},
                         {"chosen", r.chosen},
                         {"solutions", sols}};
      if (!r.message.empty()) jg["message"] = r.message;
      if (goal.source) jg["source"] = {{"brace", goal.source->brace}, {"section", goal.source->section}};
      goals.push_back(jg);
    }
    ctx.out << ordered_json{{"project", o.project}, {"robot", model->robot.name}, {"collisions_checked", !o.noCollisions},
                            {"goals", goals}}
                   .dump(2)
            << '\n';
    return kExitOk;
  }
  std::size_t reachable = 0;
  ctx.out << std::fixed << std::setprecision(1);
  for (const auto& r : reaches) {
    reachable += r.reachable() ? 1 : 0;
    ctx.out << r.goal << ": " << (r.reachable() ? "reachable" : "NOT reachable") << ", " << r.solutions.size()
            << " IK solution(s) [" << kinematics::toString(r.status) << "]" << (r.message.empty() ? "" : ": " + r.message)
            << '\n';
    for (std::size_t i = 0; i < r.solutions.size(); ++i) {
      const auto& s = r.solutions[i];
      ctx.out << (static_cast<int>(i) == r.chosen ? "  * " : "    ");
      for (Eigen::Index k = 0; k < s.q.size(); ++k) ctx.out << std::setw(7) << units::radToDeg(s.q[k]);
      ctx.out << "  " << (s.withinLimits ? "within limits" : "OUT OF LIMITS")
              << (s.collisionFree ? (*s.collisionFree ? ", collision-free" : ", COLLIDES") : ", collisions not checked")
              << '\n';
    }
  }
  ctx.out << reachable << " of " << reaches.size() << " goals reachable (joints in degrees; * = chosen)\n";
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "The project file (.wcell)")->required();
  sub.add_flag("--json", opt->json, "Print JSON (joints in degrees, positions in metres)");
  sub.add_flag("--from-sections", opt->fromSections,
               "Use the approach poses of the workpiece's weld sections instead of the cell's goals");
  sub.add_flag("--no-collisions", opt->noCollisions, "Check IK and joint limits only, not collisions (faster)");
  sub.add_option("--save", opt->save, "With --from-sections: save the project with these goals (atomically) to this file");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"goals", "List every goal of a cell with all its IK solutions (degrees), within limits and collision-free or not", setup}};

}  // namespace goals_command
}  // namespace weldcell::cli
