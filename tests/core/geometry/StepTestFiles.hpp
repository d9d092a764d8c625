#pragma once
/// @file
/// @brief STEP and IGES files of tubular joints written by OpenCASCADE itself, for the STEP reader's
/// tests (StepTestFiles.cpp is the test binary's only OCCT file: its headers compile slowly).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/TubularJoint.hpp"

namespace weldcell::test::step_files {

/// @brief A tube: a cylinder from `base` along `axis` (unit) of `length`, with a bore if
/// boreRadius > 0. Tube 0 of a joint is the chord.
struct Tube {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 0.1;
  double length = 1.0;
  double boreRadius = 0.0;
};

enum class Layout {
  Fused,     ///< one solid: braces cut by the chord's outer cylinder (standing on it), fused
  Compound,  ///< one product of separate solids (braces reach into the chord from its axis)
  Assembly,  ///< a STEP assembly: every tube built along z at the origin, placed by its instance's location
};

struct JointFile {
  std::vector<Tube> tubes;
  Layout layout = Layout::Fused;
  bool box = false;              ///< add a box part (not a tube) beside the joint
  std::string unit = "M";        ///< the file's length unit: "M" or "MM"
  std::string schema = "AP214IS";  ///< write.step.schema: AP203, AP214IS, AP242DIS
  bool iges = false;             ///< write IGES (BRep solids) instead of STEP
};

/// @brief The tubes of a parametric joint: the chord from x = -L/2, each brace from its origin on
/// the chord axis (walls as given when `bores`, solid cylinders otherwise).
[[nodiscard]] std::vector<Tube> jointTubes(const geometry::TubularJointParameters& params, bool bores);

/// @brief Writes the file; returns an empty string on success, else what failed.
[[nodiscard]] std::string write(const std::filesystem::path& path, const JointFile& file);

}  // namespace weldcell::test::step_files
