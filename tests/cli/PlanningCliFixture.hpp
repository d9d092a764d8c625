#pragma once
/// @file
/// @brief A small cell for the plan/check/compare/export CLI tests, written as a project file:
/// the bundled IRB 2600, a bare inline tool (TCP = flange), a workbench and a T joint out of the
/// way, and two goals whose poses come from `weldcell-cli fk` at known configurations.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {

struct PlanningCliCell {
  TempDir dir;
  std::filesystem::path project;
  bool ok = false;
  std::string problem;
};

inline std::string fkPose(const std::string& urdf, const std::string& joints) {
  const auto r = runCli({"fk", "--robot", urdf, "--joints", joints, "--json"});
  if (r.exitCode != 0) return {};
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  if (j.is_discarded()) return {};
  nlohmann::json pose{{"xyz", j["position"]}, {"quaternion", j["quaternion"]}};
  return pose.dump();
}

inline void makePlanningCliCell(PlanningCliCell& c) {
  const std::string urdf = (sourceDir() / "resources/robots/abb_irb2600/abb_irb2600.urdf").string();
  if (!std::filesystem::exists(urdf)) {
    c.problem = "the bundled robot is missing";
    return;
  }
  const std::string g1 = fkPose(urdf, "40,20,10,0,40,0"), g2 = fkPose(urdf, "-40,25,5,0,45,0");
  if (g1.empty() || g2.empty()) {
    c.problem = "weldcell-cli fk failed";
    return;
  }
  c.project = c.dir / "cell.wcell";
  std::ofstream(c.project) << R"({"format": "weldcell-project", "version": 2, "name": "cli planning cell",
  "robot": {"urdf": ")" << urdf << R"("},
  "tool": {"name": "bare", "tcp": {"xyz": [0, 0, 0]}},
  "workbench": {"size": [0.6, 0.6, 0.6], "pose": {"xyz": [-2.0, 0, 0.3]}},
  "workpiece": {"tubular_joint": {"type": "T"}, "pose": {"xyz": [-2.0, 0, 0.8]}},
  "sensors": [],
  "home_deg": [0, 0, 0, 0, 30, 0],
  "goals": [{"name": "g1", "pose": )" << g1 << R"(, "preferred_solution_deg": [40, 20, 10, 0, 40, 0]},
            {"name": "g2", "pose": )" << g2 << R"(, "preferred_solution_deg": [-40, 25, 5, 0, 45, 0]},
            {"name": "far", "pose": {"xyz": [4.0, 0, 1.0], "quaternion": [1, 0, 0, 0]}}],
  "planner": {"planner": "BiTRRT", "time_limit_s": 5, "seed": 3}})";
  c.ok = true;
}

}  // namespace weldcell::test
