#include "geometry/JointSeams.hpp"

#include <string>

#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/SeamGeometry.hpp"
#include "geometry/StepReader.hpp"

namespace weldcell::geometry {

Result<JointSeams> jointSeams(const FoundJoint& joint, const JointSeamSettings& settings) {
  if (settings.seamPoints < 3) return Error::invalid("seamPoints: " + std::to_string(settings.seamPoints) + " is below 3");
  auto geometry = jointGeometry(joint);
  if (!geometry) return geometry.error();
  JointSeams out;
  out.joint = joint;
  out.geometry = std::move(*geometry);
  for (int b = 0; b < static_cast<int>(out.geometry.braces.size()); ++b) {
    auto seam = sampleSeam(out.geometry, b, settings.seamPoints);
    if (!seam) return seam.error();
    out.seams.push_back(std::move(*seam));
    auto stations = sampleSeamByArcLength(out.geometry, b, 0.0, 2.0 * units::kPi, 0.01);
    if (!stations) return stations.error();
    out.seamLengths.push_back(stations->back().arcLength);
  }
  return out;
}

Result<JointSeams> findJointSeams(const TriangleMesh& mesh, const JointSeamSettings& settings, const Progress& progress) {
  auto tubes = fitTubes(mesh, settings.fit, subRange(progress, 0.0, 0.9));
  if (!tubes) return tubes.error();
  if (progress.cancelled()) return Error::cancelled();
  progress.report(0.9, "finding the joint");
  auto joint = jointFromTubes(*tubes, TubeSource::Mesh, settings.joint);
  if (!joint) return joint.error();
  auto seams = jointSeams(*joint, settings);
  if (!seams) return seams.error();
  seams->tubes = std::move(*tubes);
  progress.report(1.0, "seams found");
  return seams;
}

Result<JointSeams> findJointSeams(const std::filesystem::path& part, const JointSeamSettings& settings,
                                  const Progress& progress) {
  if (isStepPath(part)) {
    // the B-rep's own cylinders: exact tubes, no fit
    progress.report(0.0, "reading the STEP part");
    auto step = readStep(part);
    if (!step) return step.error();
    if (progress.cancelled()) return Error::cancelled();
    if (!step->joint) return step->joint.error().withContext(part.string());
    auto seams = jointSeams(*step->joint, settings);
    if (!seams) return seams.error().withContext(part.string());
    seams->tubes = std::move(step->tubes);
    progress.report(1.0, "seams found");
    return seams;
  }
  progress.report(0.0, "loading the part");
  auto mesh = loadMesh(part);
  if (!mesh) return mesh.error();
  if (progress.cancelled()) return Error::cancelled();
  auto seams = findJointSeams(*mesh, settings, subRange(progress, 0.1, 1.0));
  if (!seams) return seams.error().code == Error::Code::Cancelled ? seams.error() : seams.error().withContext(part.string());
  return seams;
}

}  // namespace weldcell::geometry
