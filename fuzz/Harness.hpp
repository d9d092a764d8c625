#pragma once
/// @file
/// @brief One function per loader entry point: feeds bytes through the normal loader and checks
/// what it promises. Shared by the libFuzzer targets (fuzz/Fuzz*.cpp) and the regression test
/// that replays tests/data/fuzz/<target>/ (tests/fuzz/FuzzRegressionTest.cpp).
/// Returns false when a promise is broken; a crash or sanitizer report is the other failure.

#include <cstdint>
#include <string>

#include "FuzzInput.hpp"
#include "export/CsvWriter.hpp"
#include "export/JsonTrajectory.hpp"
#include "export/RapidWriter.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/StepReader.hpp"
#include "geometry/StepSeam.hpp"
#include "kinematics/UrdfLoader.hpp"
#include "perception/CloudIO.hpp"
#include "project/ProjectFile.hpp"

namespace weldcell::fuzz {

/// First byte: 0 STL, 1 OBJ, 2 PLY, 3 DAE (mod 4); the rest is the file.
inline bool meshInput(const std::uint8_t* data, std::size_t size) {
  static FuzzFile files[] = {FuzzFile(".stl"), FuzzFile(".obj"), FuzzFile(".ply"), FuzzFile(".dae")};
  if (size < 1) return true;
  geometry::MeshLoadOptions options;
  options.maxFileBytes = 1u << 20;
  options.maxTriangles = 200'000;
  const auto mesh = geometry::loadMesh(files[data[0] % 4].write(data + 1, size - 1), options);
  return !mesh.ok() || (mesh->isValid() && !mesh->triangles.empty());
}

/// A STEP file (IGES is off in readStep: OCCT 7.6's IGES parser is not safe). What loads is a
/// valid mesh with finite tubes; a joint found gets its exact seams computed (they may fail).
inline bool stepInput(const std::uint8_t* data, std::size_t size) {
  static FuzzFile file(".step");
  geometry::StepReadOptions options;
  options.maxFileBytes = 1u << 20;
  options.maxTriangles = 200'000;
  options.chordTolerance = 1e-3;
  // In this process: libFuzzer measures the coverage of, and catches the crashes and hangs in, its
  // own process only; in readStep's child process (the default) OCCT's parser would go unseen.
  options.isolate = false;
  const auto part = geometry::readStep(file.write(data, size), options);
  if (!part.ok()) return true;
  if (part->mesh.empty() || !part->mesh.isValid()) return false;
  for (const auto& t : part->tubes)
    if (!t.axisPoint.allFinite() || !t.axis.allFinite() || !(t.radius > 0.0) || !(t.halfLength >= 0.0)) return false;
  if (!part->joint.ok()) return true;
  for (std::size_t b = 0; b < part->joint->braces.size() && b < 4; ++b) {
    const auto seam = geometry::stepSeam(*part->joint, b, 16);
    if (!seam.ok()) continue;
    for (const auto& p : *seam)
      if (!p.position.allFinite() || !p.tangent.allFinite()) return false;
  }
  return true;
}

/// First byte: 0 PCD, 1 PLY (mod 2); the rest is the file.
inline bool cloudInput(const std::uint8_t* data, std::size_t size) {
  static FuzzFile files[] = {FuzzFile(".pcd"), FuzzFile(".ply")};
  if (size < 1) return true;
  perception::CloudLoadLimits limits;
  limits.maxFileBytes = 1u << 20;
  limits.maxPoints = 1'000'000;
  const auto cloud = perception::loadCloud(files[data[0] % 2].write(data + 1, size - 1), "world", limits);
  if (!cloud.ok()) return true;
  if (cloud->points.empty()) return false;
  for (const auto& p : cloud->points)
    if (!p.allFinite()) return false;
  return cloud->normals.empty() || cloud->normals.size() == cloud->points.size();
}

/// A URDF file; meshes are not opened (their URIs are still resolved).
inline bool urdfInput(const std::uint8_t* data, std::size_t size) {
  static FuzzFile file(".urdf");
  kinematics::UrdfLoadOptions options;
  options.loadMeshes = false;
  options.readDescription = false;
  const auto robot = kinematics::loadUrdf(file.write(data, size), options);
  return !robot.ok() || robot->dof() >= 0;
}

/// A project file; what loads is serialised again (the save path).
inline bool projectInput(const std::uint8_t* data, std::size_t size) {
  static FuzzFile file(".wcell");
  const auto& path = file.write(data, size);
  const auto cell = project::loadProject(path);
  if (cell.ok()) (void)project::serializeProject(*cell, path);
  return true;
}

/// A trajectory file; what loads goes through every writer (forced: a file's verdict is never trusted).
inline bool trajectoryInput(const std::uint8_t* data, std::size_t size) {
  static FuzzFile file(".json");
  const auto doc = exporting::loadJsonTrajectory(file.write(data, size));
  if (!doc.ok()) return true;
  if (exporting::writeJsonTrajectory(*doc).ok()) return false;  // unforced export of a file's verdict
  exporting::RapidOptions o;
  o.force = true;
  (void)exporting::writeRapid(*doc, o);
  (void)exporting::writeCsv(*doc, true);
  (void)exporting::writeJsonTrajectory(*doc, true);
  return true;
}

}  // namespace weldcell::fuzz
