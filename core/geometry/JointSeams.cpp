#include "geometry/JointSeams.hpp"

#include <optional>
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

namespace {

struct MeshJoint {
  std::vector<FoundTube> tubes;
  FoundJoint joint;
};

/// The joint of a mesh's rectangular sections (with `round`, the cylinders found, if any).
Result<MeshJoint> rectangularJoint(const TriangleMesh& mesh, const std::vector<FoundTube>& round,
                                   const JointSeamSettings& settings, TubeSource source, const Progress& progress) {
  auto rectangular = fitRectangularTubes(mesh, settings.rectangular, progress);
  if (!rectangular) return rectangular.error();
  std::vector<FoundTube> tubes = std::move(*rectangular);
  tubes.insert(tubes.end(), round.begin(), round.end());
  auto joint = jointFromTubes(tubes, source, settings.joint);
  if (!joint) return joint.error();
  return MeshJoint{std::move(tubes), std::move(*joint)};
}

/// A mesh's joint: its cylinders', or that of its rectangular sections (with any cylinders). A
/// part of flat faces (flatFaceShare above 0.8) is searched for rectangular sections first: a
/// cylinder fit that cannot succeed on it costs seconds.
Result<MeshJoint> meshJoint(const TriangleMesh& mesh, const JointSeamSettings& settings, TubeSource source,
                            const Progress& progress) {
  std::optional<Error> flatError;
  if (flatFaceShare(mesh, settings.rectangular.directionTolerance) > 0.8) {
    auto flat = rectangularJoint(mesh, {}, settings, source, subRange(progress, 0.0, 0.2));
    if (flat || flat.error().code == Error::Code::Cancelled) return flat;
    flatError = flat.error();
  }
  auto round = fitTubes(mesh, settings.fit, subRange(progress, 0.2, 0.8));
  if (!round && round.error().code != Error::Code::Failed) return round.error();  // settings, empty mesh, cancelled
  Error roundError = round ? Error{} : round.error();
  if (round) {
    progress.report(0.8, "finding the joint");
    auto joint = jointFromTubes(*round, source, settings.joint);
    if (joint) return MeshJoint{std::move(*round), std::move(*joint)};
    roundError = joint.error();
  }
  // No joint of round tubes: the rectangular hollow sections, with the cylinders found.
  auto mixed = rectangularJoint(mesh, round ? *round : std::vector<FoundTube>{}, settings, source, subRange(progress, 0.8, 0.95));
  if (mixed || mixed.error().code == Error::Code::Cancelled) return mixed;
  // Neither: both reasons, the rectangular sections' first when the part is of flat faces.
  const Error& first = flatError ? *flatError : roundError;
  const Error& second = flatError ? roundError : mixed.error();
  return Error{first.code, first.message + "; " + second.message};
}

}  // namespace

Result<JointSeams> findJointSeams(const TriangleMesh& mesh, const JointSeamSettings& settings, const Progress& progress) {
  auto found = meshJoint(mesh, settings, TubeSource::Mesh, progress);
  if (!found) return found.error();
  if (progress.cancelled()) return Error::cancelled();
  auto seams = jointSeams(found->joint, settings);
  if (!seams) return seams.error();
  seams->tubes = std::move(found->tubes);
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
    std::vector<FoundTube> tubes = std::move(step->tubes);
    FoundJoint joint;
    if (step->joint) {
      joint = std::move(*step->joint);
    } else {
      // No joint of cylindrical faces: the rectangular sections of the tessellation (flat faces
      // tessellate exactly), when there are any.
      auto rectangular = fitRectangularTubes(step->mesh, settings.rectangular, subRange(progress, 0.5, 0.9));
      if (!rectangular) {
        if (rectangular.error().code == Error::Code::Cancelled) return rectangular.error();
        return step->joint.error().withContext(part.string());
      }
      tubes.insert(tubes.end(), rectangular->begin(), rectangular->end());
      auto found = jointFromTubes(tubes, TubeSource::Step, settings.joint);
      if (!found) return found.error().withContext(part.string());
      joint = std::move(*found);
    }
    auto seams = jointSeams(joint, settings);
    if (!seams) return seams.error().withContext(part.string());
    seams->tubes = std::move(tubes);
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
