#pragma once
/// @file
/// @brief Cells built in code for the project tests, and a field-by-field comparison.

#include <gtest/gtest.h>

#include <filesystem>

#include "common/Units.hpp"
#include "geometry/Pose.hpp"
#include "project/Cell.hpp"

namespace weldcell::test {

inline geometry::Pose pose(double x, double y, double z, double rollDeg, double pitchDeg, double yawDeg) {
  return geometry::poseFromXyzRpy({x, y, z},
                                  {units::degToRad(rollDeg), units::degToRad(pitchDeg), units::degToRad(yawDeg)});
}

/// @brief A cell using every feature of the format; paths absolute under `dir`.
inline project::Cell makeFullCell(const std::filesystem::path& dir) {
  project::Cell c;
  c.name = "test cell";
  c.description = "every member set";
  c.robot.urdf = dir / "robots/arm/arm.urdf";
  c.robot.packagePaths = {dir / "robots", dir / "more"};
  c.robot.tipLink = "tool0";
  c.robot.T_world_base = pose(0.1, -0.2, 0.3, 0, 0, 90);
  c.tool.name = "torch";
  c.tool.mesh = dir / "tools/torch.stl";
  c.tool.T_flange_tcp = pose(0, 0.05, 0.4, 0, 30, 0);
  c.workbench.size = {1.5, 0.9, 0.75};
  c.workbench.T_world_bench = pose(1.0, 0, 0.375, 0, 0, 10);
  c.T_world_work = pose(1.0, 0, 0.75, 0, 0, 10);
  c.workpiece.name = "Y joint";
  c.workpiece.joint = geometry::TubularJointParameters::defaults(geometry::TubularJointType::Y);
  c.workpiece.joint->braces[0].angle = units::degToRad(50.0);
  c.workpiece.T_world_part = pose(1.0, 0.05, 1.0, 0, 0, -20);
  c.workpiece.sections.sectionsPerBrace = 6;
  c.workpiece.sections.standoff = 0.02;
  c.workpiece.sections.workAngle = units::degToRad(10.0);
  project::Fixture box;
  box.name = "saddle_a";
  box.boxSize = {0.1, 0.4, 0.2};
  box.T_world_fixture = pose(0.6, 0, 0.85, 0, 0, 0);
  project::Fixture mesh;
  mesh.name = "clamp";
  mesh.shape = project::Fixture::Shape::Mesh;
  mesh.mesh = dir / "fixtures/clamp.stl";
  mesh.T_world_fixture = pose(1.4, 0, 0.85, 0, 0, 45);
  c.fixtures = {box, mesh};
  c.sensors[1].intrinsics.fx = 600.5;
  c.sensors[1].noise.type = perception::NoiseModel::Type::None;
  c.home = Eigen::VectorXd::Zero(6);
  c.home[1] = 0.3;
  c.home[4] = -0.7;
  project::Goal g;
  g.name = "crown_heel";
  g.T_world_tcp = pose(1.1, 0.0, 1.3, 180, 10, 0);
  g.source = project::SectionRef{0, 2};
  g.preferredConfiguration = Eigen::VectorXd::Constant(6, 0.25);
  project::Goal edited;
  edited.name = "edited";
  edited.T_world_tcp = pose(0.9, 0.3, 1.2, 170, -5, 33);
  c.goals = {g, edited};
  c.planner.planner = "RRTConnect";
  c.planner.timeLimit = 2.5;
  c.planner.seed = 42;
  c.planner.weightOrientation = 0.5;
  return c;
}

inline void expectPoseNear(const geometry::Pose& a, const geometry::Pose& b, const std::string& what) {
  // Matrix difference rather than poseError's acos, which cannot resolve angles below ~1e-8.
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << what;
  EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9) << what;
}

inline void expectVectorNear(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  if (a.size()) {
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-10) << what;  // the file keeps 1e-9 deg
  }
}

/// @brief Every member equal (poses to 1e-9 m / rad, the precision the file keeps).
inline void expectCellsEqual(const project::Cell& a, const project::Cell& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.robot.urdf, b.robot.urdf);
  EXPECT_EQ(a.robot.packagePaths, b.robot.packagePaths);
  EXPECT_EQ(a.robot.baseLink, b.robot.baseLink);
  EXPECT_EQ(a.robot.tipLink, b.robot.tipLink);
  expectPoseNear(a.robot.T_world_base, b.robot.T_world_base, "robot.pose");
  EXPECT_EQ(a.tool.name, b.tool.name);
  EXPECT_EQ(a.tool.file, b.tool.file);
  EXPECT_EQ(a.tool.mesh, b.tool.mesh);
  expectPoseNear(a.tool.T_flange_tcp, b.tool.T_flange_tcp, "tool.tcp");
  EXPECT_TRUE(a.workbench.size.isApprox(b.workbench.size));
  expectPoseNear(a.workbench.T_world_bench, b.workbench.T_world_bench, "workbench.pose");
  expectPoseNear(a.T_world_work, b.T_world_work, "work_frame");
  EXPECT_EQ(a.workpiece.name, b.workpiece.name);
  EXPECT_EQ(a.workpiece.mesh, b.workpiece.mesh);
  ASSERT_EQ(a.workpiece.joint.has_value(), b.workpiece.joint.has_value());
  if (a.workpiece.joint) {
    const auto& ja = *a.workpiece.joint;
    const auto& jb = *b.workpiece.joint;
    EXPECT_EQ(ja.type, jb.type);
    EXPECT_DOUBLE_EQ(ja.chordOuterDiameter, jb.chordOuterDiameter);
    EXPECT_DOUBLE_EQ(ja.chordWallThickness, jb.chordWallThickness);
    EXPECT_DOUBLE_EQ(ja.chordLength, jb.chordLength);
    ASSERT_EQ(ja.braces.size(), jb.braces.size());
    for (std::size_t i = 0; i < ja.braces.size(); ++i) {
      EXPECT_DOUBLE_EQ(ja.braces[i].outerDiameter, jb.braces[i].outerDiameter);
      EXPECT_DOUBLE_EQ(ja.braces[i].wallThickness, jb.braces[i].wallThickness);
      EXPECT_DOUBLE_EQ(ja.braces[i].length, jb.braces[i].length);
      EXPECT_NEAR(ja.braces[i].angle, jb.braces[i].angle, 1e-10);
      if (ja.type != geometry::TubularJointType::K) {
        EXPECT_DOUBLE_EQ(ja.braces[i].position, jb.braces[i].position);
        EXPECT_EQ(ja.braces[i].lean, jb.braces[i].lean);
      }
    }
    if (ja.type == geometry::TubularJointType::K) {
      EXPECT_DOUBLE_EQ(ja.gap, jb.gap);
    }
  }
  expectPoseNear(a.workpiece.T_world_part, b.workpiece.T_world_part, "workpiece.pose");
  ASSERT_EQ(a.workpiece.rotationCurves.size(), b.workpiece.rotationCurves.size());
  for (const auto& [id, curve] : a.workpiece.rotationCurves) {
    ASSERT_EQ(b.workpiece.rotationCurves.count(id), 1u) << id;
    const auto& other = b.workpiece.rotationCurves.at(id).points;
    ASSERT_EQ(curve.points.size(), other.size()) << id;
    for (std::size_t i = 0; i < other.size(); ++i) {
      EXPECT_EQ(curve.points[i].arcLength, other[i].arcLength) << id << " point " << i;
      EXPECT_NEAR(curve.points[i].rotation, other[i].rotation, 1e-10) << id << " point " << i;  // through degrees
    }
  }
  EXPECT_EQ(a.workpiece.programOrder, b.workpiece.programOrder);
  EXPECT_EQ(a.workpiece.skippedSections, b.workpiece.skippedSections);
  EXPECT_EQ(a.workpiece.sections.sectionsPerBrace, b.workpiece.sections.sectionsPerBrace);
  EXPECT_EQ(a.workpiece.sections.standoff, b.workpiece.sections.standoff);
  EXPECT_NEAR(a.workpiece.sections.workAngle, b.workpiece.sections.workAngle, 1e-10);
  EXPECT_NEAR(a.workpiece.sections.travelAngle, b.workpiece.sections.travelAngle, 1e-10);
  ASSERT_EQ(a.fixtures.size(), b.fixtures.size());
  for (std::size_t i = 0; i < a.fixtures.size(); ++i) {
    EXPECT_EQ(a.fixtures[i].name, b.fixtures[i].name);
    EXPECT_EQ(a.fixtures[i].shape, b.fixtures[i].shape);
    if (a.fixtures[i].shape == project::Fixture::Shape::Box) {
      EXPECT_TRUE(a.fixtures[i].boxSize.isApprox(b.fixtures[i].boxSize));
    }
    EXPECT_EQ(a.fixtures[i].mesh, b.fixtures[i].mesh);
    expectPoseNear(a.fixtures[i].T_world_fixture, b.fixtures[i].T_world_fixture, "fixture pose");
    EXPECT_EQ(a.fixtures[i].extra, b.fixtures[i].extra);
  }
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    const auto& sa = a.sensors[i];
    const auto& sb = b.sensors[i];
    EXPECT_EQ(sa.name, sb.name);
    expectPoseNear(sa.T_world_sensor, sb.T_world_sensor, "sensor pose");
    EXPECT_EQ(sa.intrinsics.width, sb.intrinsics.width);
    EXPECT_EQ(sa.intrinsics.height, sb.intrinsics.height);
    EXPECT_EQ(sa.intrinsics.fx, sb.intrinsics.fx);
    EXPECT_EQ(sa.intrinsics.fy, sb.intrinsics.fy);
    EXPECT_EQ(sa.intrinsics.cx, sb.intrinsics.cx);
    EXPECT_EQ(sa.intrinsics.cy, sb.intrinsics.cy);
    EXPECT_EQ(sa.intrinsics.minRange, sb.intrinsics.minRange);
    EXPECT_EQ(sa.intrinsics.maxRange, sb.intrinsics.maxRange);
    EXPECT_EQ(sa.noise.type, sb.noise.type);
    EXPECT_EQ(sa.noise.sigmaA, sb.noise.sigmaA);
    EXPECT_EQ(sa.noise.sigmaB, sb.noise.sigmaB);
    EXPECT_EQ(sa.noise.sigmaZ0, sb.noise.sigmaZ0);
    EXPECT_EQ(sa.noise.flyingPixelProbability, sb.noise.flyingPixelProbability);
    EXPECT_EQ(sa.noise.edgeJump, sb.noise.edgeJump);
    EXPECT_EQ(sa.extra, sb.extra);
  }
  expectVectorNear(a.home, b.home, "home");
  ASSERT_EQ(a.goals.size(), b.goals.size());
  for (std::size_t i = 0; i < a.goals.size(); ++i) {
    EXPECT_EQ(a.goals[i].name, b.goals[i].name);
    expectPoseNear(a.goals[i].T_world_tcp, b.goals[i].T_world_tcp, "goal " + a.goals[i].name);
    EXPECT_EQ(a.goals[i].source, b.goals[i].source);
    ASSERT_EQ(a.goals[i].preferredConfiguration.has_value(), b.goals[i].preferredConfiguration.has_value());
    if (a.goals[i].preferredConfiguration) {
      expectVectorNear(*a.goals[i].preferredConfiguration, *b.goals[i].preferredConfiguration, "preferred");
    }
    EXPECT_EQ(a.goals[i].extra, b.goals[i].extra);
  }
  EXPECT_EQ(a.planner.planner, b.planner.planner);
  EXPECT_EQ(a.planner.objective, b.planner.objective);
  EXPECT_EQ(a.planner.timeLimit, b.planner.timeLimit);
  EXPECT_EQ(a.planner.seed, b.planner.seed);
  EXPECT_EQ(a.planner.weightPosition, b.planner.weightPosition);
  EXPECT_EQ(a.planner.weightOrientation, b.planner.weightOrientation);
  EXPECT_EQ(a.planner.range, b.planner.range);
  EXPECT_EQ(a.planner.collisionResolution, b.planner.collisionResolution);
  EXPECT_EQ(a.planner.simplify, b.planner.simplify);
  EXPECT_EQ(a.planner.velocityScale, b.planner.velocityScale);
  EXPECT_EQ(a.planner.accelerationScale, b.planner.accelerationScale);
  EXPECT_EQ(a.extra, b.extra);
}

}  // namespace weldcell::test
