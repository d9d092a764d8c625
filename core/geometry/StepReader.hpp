#pragma once
/// @file
/// @brief Reading a STEP (AP203, AP214, AP242) or IGES part through OpenCASCADE: its triangle
/// mesh in metres and the tubes of its cylindrical faces (StepTubes.hpp), with the joint they make.
///
/// OpenCASCADE is used inside the .cpp files only. Reads are serialised (OCCT's data exchange
/// keeps its settings, such as the session length unit, in process-wide statics; an isolated
/// read's translation runs in its own process, outside that lock), and OCCT's own messages go to
/// the diagnostics sink (source "occt"), never to stdout.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "common/Result.hpp"
#include "geometry/FoundTubes.hpp"
#include "geometry/StepTubes.hpp"
#include "geometry/TriangleMesh.hpp"

namespace weldcell::geometry {

struct StepReadOptions {
  /// Refuse files larger than this [bytes].
  std::size_t maxFileBytes = 256u << 20;
  /// Tessellation: the largest distance between a triangle and the surface it stands for [m]
  /// (BRepMesh_IncrementalMesh's linear deflection). Refused unless in [1e-6, 1] m.
  double chordTolerance = 0.25e-3;
  /// Tessellation: the largest angle between the normals of neighbouring triangles [rad]
  /// (BRepMesh's angular deflection). Refused unless in [0.01, 1].
  double angularTolerance = 0.35;
  /// Refuse parts whose tessellation has more triangles than this.
  std::size_t maxTriangles = 20'000'000;
  /// Read IGES files (.igs, .iges) too. Off by default: OpenCASCADE 7.6's IGES parser crashes
  /// (segmentation fault in IGESGeom_BSplineCurve::Init) on damaged files and leaks on every
  /// B-rep it reads (found by fuzzing); its STEP reader is guarded, its IGES one cannot be (an
  /// isolated read turns the crash into an error and the leaks end with the child).
  bool readIges = false;
  /// Translate in a child process (common/IsolatedCall.hpp): OpenCASCADE's parse and transfer run
  /// in a fork of this process, killed at timeLimitSeconds; the shape comes back serialised and is
  /// tessellated here. A hang or a crash of OCCT's parser on a damaged file becomes an error, and
  /// what a read leaves in OCCT's heap stays in its child (after 77 damaged files, the 78th spun
  /// forever in one process: fuzz_step). Costs a fork, about 15 ms a read. Off: all in this
  /// process, as a fuzz target needs it (libFuzzer sees only this process's coverage and crashes;
  /// the child's would be lost).
  bool isolate = true;
  /// The isolated translation's time limit [s], from the fork to the child's answer; refused
  /// unless in (0, 3600].
  double timeLimitSeconds = 120.0;
  /// How cylindrical faces are grouped into tubes and tubes into a joint.
  TubeFindOptions tubes{};
};

/// @brief What readStep found in a file, everything in the file's frame and in metres.
struct StepPart {
  /// Every face of every solid, shell and free face (assembly instances at their locations),
  /// CCW seen from outside the solids. Vertices shared by faces are merged where identical.
  TriangleMesh mesh;
  /// Solids, plus shells and faces outside any solid (each counted as one part).
  std::size_t partCount = 0;
  /// Every tube of the part: its coaxial cylindrical faces of equal radius, bores left out.
  std::vector<FoundTube> tubes;
  /// The joint the tubes make (TubeSource::Step), or why there is none: no tube, braces that
  /// overlap on the chord (named), ... A part without a joint still has its mesh.
  Result<FoundJoint> joint = Error::notFound("no joint searched");
  /// What was left out and why: parts without a tube, bores, tubes that do not end on the chord,
  /// faces that could not be tessellated.
  std::vector<std::string> notes;
};

/// @brief Extensions readStep accepts (lower case, with the dot): .step .stp .igs .iges.
[[nodiscard]] const std::vector<std::string>& supportedStepExtensions();

/// @brief True when the extension of `path` is one of supportedStepExtensions() (any case).
[[nodiscard]] bool isStepPath(const std::filesystem::path& path);

/// @brief Reads a STEP file (or, with options.readIges, an IGES file, by its extension .igs/.iges)
/// in metres, whatever length unit the file declares; tessellates every face and finds the tubes
/// and the joint.
///
/// Errors name the file: IGES while readIges is off, missing, empty or too large
/// (checkInputFile), not a STEP file (no
/// ISO-10303-21 header) or not an IGES file (no start section), truncated (no
/// END-ISO-10303-21), damaged (an entity OCCT's parser failed on, e.g. a reference to an entity
/// of the wrong type), OpenCASCADE could not read it or transfer anything, no shape or face,
/// absurd size (beyond kAbsurdMagnitude, or too fine a tolerance for its size), nothing
/// tessellated, too many triangles, invalid options. Isolated (options.isolate), also: "X.step:
/// OpenCASCADE did not finish reading it within 120 s (a damaged file?); the read was stopped"
/// (Code::Failed), "X.step: OpenCASCADE crashed reading it (Segmentation fault); the read was
/// stopped" (Code::ParseError), the read's process ended without an answer or could not start.
Result<StepPart> readStep(const std::filesystem::path& path, const StepReadOptions& options = {});

}  // namespace weldcell::geometry
