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

/// @brief A tube's cross-section: a circular hollow section (CHS) or a rectangular one (RHS,
/// square included; sharp corners: a mesh's or a B-rep's flat faces meeting).
enum class TubeSection { Round, Rectangular };

[[nodiscard]] inline std::string_view toString(TubeSection s) { return s == TubeSection::Round ? "round" : "rectangular"; }

/// @brief One tube's outer surface (a cylinder or a rectangular prism), in the part frame.
struct FoundTube {
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();  ///< [m] on the axis, the middle of the tube's extent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();      ///< unit; a brace's points away from the chord
  /// [m] outer radius; for a rectangular section the radius of the circle around it
  /// (hypot(halfWidth, halfHeight)), so that "wider" compares every section.
  double radius = 0.0;
  double halfLength = 0.0;                              ///< [m] extent along the axis on each side of axisPoint
  double residual = 0.0;  ///< [m] RMS distance of its surface samples to the cylinder (0 for an exact B-rep face)
  std::size_t support = 0;  ///< surface samples (mesh) or B-rep faces (STEP) it was found from
  /// [m] outer radius minus the radius of its concentric bore; 0 when no bore was found.
  double wallThickness = 0.0;
  TubeSection section = TubeSection::Round;
  /// Rectangular sections: half the outer side along `widthDirection` (unit, across the axis, a
  /// face normal) and half the side along axis x widthDirection [m]; unused for round ones.
  double halfWidth = 0.0;
  double halfHeight = 0.0;
  Eigen::Vector3d widthDirection = Eigen::Vector3d::UnitY();

  [[nodiscard]] bool rectangular() const { return section == TubeSection::Rectangular; }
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
