#pragma once
/// @file
/// @brief From an imported part to its seams in one call, for the GUI's import and
/// `weldcell-cli seams`: load the part, find its tubes, the joint they make and every brace's
/// seam. A mesh (STL, PLY, OBJ, DAE: loadMesh) is fitted with cylinders (TubeFit.hpp) and, when
/// its round tubes make no joint, searched for rectangular hollow sections too
/// (RectangularTubeFit.hpp); a STEP part's tubes are its B-rep's cylindrical faces and its joint
/// readStep's (StepReader.hpp, StepTubes' findJoint), or, when they make none, the rectangular
/// sections of its tessellation (flat faces tessellate exactly); a joint found elsewhere enters
/// at jointSeams.

#include <filesystem>
#include <vector>

#include "common/Progress.hpp"
#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/JointFromTubes.hpp"
#include "geometry/JointGeometry.hpp"
#include "geometry/RectangularTubeFit.hpp"
#include "geometry/Seam.hpp"
#include "geometry/TriangleMesh.hpp"
#include "geometry/TubeFit.hpp"

namespace weldcell::geometry {

struct JointSeamSettings {
  TubeFitSettings fit;
  RectangularTubeFitSettings rectangular;
  JointFromTubesSettings joint;
  int seamPoints = 360;  ///< points per brace seam, >= 3
};

/// @brief A part's tubes, joint and seams, everything in the part's own frame [m].
struct JointSeams {
  std::vector<FoundTube> tubes;  ///< every tube found (chord, braces and any left out)
  FoundJoint joint;
  JointGeometry geometry;
  std::vector<std::vector<SeamPoint>> seams;  ///< per brace of `joint`, seamPoints each
  std::vector<double> seamLengths;            ///< [m] per brace, the closed seam's arc length
};

/// @brief Seams and their lengths of a found joint (however it was found).
[[nodiscard]] Result<JointSeams> jointSeams(const FoundJoint& joint, const JointSeamSettings& settings = {});

/// @brief A mesh's tubes → joint → seams: its cylinders' joint, or when they make none (no
/// cylinder, or no joint of them) the joint of its rectangular sections and any cylinders.
/// Errors: the cylinder fit's or the joint's when no rectangular section is found either (the
/// message says so), the joint's of the rectangular sections; cancelled.
[[nodiscard]] Result<JointSeams> findJointSeams(const TriangleMesh& mesh, const JointSeamSettings& settings = {},
                                                const Progress& progress = Progress::none());

/// @brief The same from a part file; errors name the file (loading, fitting, the joint). A STEP
/// part (.step, .stp: readStep) gives its B-rep's cylinders, exact (residual 0), no fit; a STEP
/// part of rectangular tubes the sections of its tessellation (TubeSource::Step).
[[nodiscard]] Result<JointSeams> findJointSeams(const std::filesystem::path& part, const JointSeamSettings& settings = {},
                                                const Progress& progress = Progress::none());

}  // namespace weldcell::geometry
