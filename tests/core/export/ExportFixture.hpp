#pragma once
/// @file
/// @brief A small fixed trajectory document for the export tests (no planning: deterministic).

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "TestCell.hpp"
#include "TestData.hpp"
#include "export/TrajectoryDocument.hpp"
#include "planning/TimeParameterization.hpp"

namespace weldcell::test {

inline exporting::TrajectoryDocument sampleDocument() {
  auto robot = makeOpwRobot();
  const std::vector<JointVector> path{home(), goal1(), goal2()};
  auto traj = planning::timeParameterize(path, robot->velocityLimits(), robot->accelerationLimits(), 0.25,
                                         robot->activeJointNames())
                  .value();
  traj.waypoints[0].label = "home";
  traj.waypoints[1].label = "b0_crown_heel";
  traj.waypoints[1].approach = true;
  traj.waypoints[2].label = "b0_saddle_+y";
  traj.waypoints[2].approach = true;
  exporting::ToolInfo tool;
  tool.name = "tWeldTorch";
  tool.T_flange_tcp = torchTcp();
  tool.mass = 1.5;
  tool.cog = Eigen::Vector3d(0, 0, 0.12);
  auto doc = exporting::makeDocument(*robot, tool, traj);
  doc.costs = {"BiTRRT", "c_pos", 0.0123, 0.456, 0.789, 1.2345, 0.9876, traj.duration()};
  doc.check = {true, true, "passed (1234 states checked)"};
  return doc;
}

/// Compares with tests/data/golden/<name>; WELDCELL_UPDATE_GOLDEN=1 rewrites the golden file.
/// On a mismatch the actual text is saved next to the build for inspection.
inline ::testing::AssertionResult matchesGolden(const std::string& actual, const std::string& name) {
  const auto golden = sourceDir() / "tests/data/golden" / name;
  if (const char* u = std::getenv("WELDCELL_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(golden, std::ios::binary) << actual;
    return ::testing::AssertionSuccess() << "updated";
  }
  if (!std::filesystem::exists(golden)) return ::testing::AssertionFailure() << golden << " is missing";
  const std::string expected = readText(golden);
  if (expected == actual) return ::testing::AssertionSuccess();
  const auto saved = std::filesystem::temp_directory_path() / ("actual-" + name);
  std::ofstream(saved, std::ios::binary) << actual;
  return ::testing::AssertionFailure() << name << " differs from the golden file; actual output saved to " << saved;
}

}  // namespace weldcell::test
