#pragma once
/// @file
/// @brief The tubes found in an imported part — cylindrical faces of a STEP B-rep, or cylinders
/// fitted to a mesh — and the tubular joint they make: one chord, braces ending on its surface.
///
/// Everything is in the part's own frame (the imported file's, in metres). The found joint is
/// what the seam code, the weld sections and the project file take from an imported part; the
/// project stores it, so that a reload does not refit.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace weldcell::geometry {

/// @brief One tube's outer cylinder, in the part frame.
struct FoundTube {
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();  ///< [m] on the axis, the middle of the tube's extent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();      ///< unit; a brace's points away from the chord
  double radius = 0.0;                                  ///< [m] outer radius
  double halfLength = 0.0;                              ///< [m] extent along the axis on each side of axisPoint
  double residual = 0.0;  ///< [m] RMS distance of its surface samples to the cylinder (0 for an exact B-rep face)
  std::size_t support = 0;  ///< surface samples (mesh) or B-rep faces (STEP) it was found from
  /// [m] outer radius minus the radius of its concentric bore; 0 when no bore was found.
  double wallThickness = 0.0;
};

/// @brief Where the tubes came from.
enum class TubeSource { Step, Mesh };

[[nodiscard]] inline std::string_view toString(TubeSource s) { return s == TubeSource::Step ? "step" : "mesh"; }

/// @brief A found tubular joint (T, Y, K, KT, X: any number of braces on one chord).
struct FoundJoint {
  FoundTube chord;               ///< the widest tube
  std::vector<FoundTube> braces;  ///< every tube ending on the chord, in a stable order
  TubeSource source = TubeSource::Mesh;
};

}  // namespace weldcell::geometry
