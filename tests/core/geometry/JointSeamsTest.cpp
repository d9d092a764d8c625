// Seams found on imported meshes: the parametric T, Y and K joints saved as STL and read back,
// in their own frame and moved, X and KT joints merged from several, noise, holes, a part with
// too much missing (the real third-party tee of square tubes: RectangularSectionsTest).
#include "geometry/JointSeams.hpp"

#include <gtest/gtest.h>

#include "FoundJointFixtures.hpp"
#include "TestData.hpp"
#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "geometry/WeldSection.hpp"

namespace weldcell::geometry {
namespace joint_seams_test {

using P = TubularJointParameters;
namespace fj = test::found_joint;

constexpr double kSeamTolerance = 0.0005;  // [m] the brief: within 0.5 mm of the analytic seam
constexpr int kFoundPoints = 2000;         // fine enough that the polyline is the curve (< 1 um)

/// Saves the mesh as STL, finds the seams in the file.
Result<JointSeams> throughStl(const TriangleMesh& mesh) {
  test::TempDir dir;
  const auto file = dir / "part.stl";
  if (auto s = saveMesh(file, mesh); !s) return s.error();
  JointSeamSettings settings;
  settings.seamPoints = kFoundPoints;
  return findJointSeams(file, settings);
}

std::vector<std::vector<SeamPoint>> analyticSeams(const P& p, const Pose& T = Pose::Identity()) {
  std::vector<std::vector<SeamPoint>> out;
  for (int b = 0; b < static_cast<int>(p.braces.size()); ++b) {
    auto s = sampleSeam(p, b, 360);
    EXPECT_TRUE(s.ok());
    out.push_back(fj::moved(*s, T));
  }
  return out;
}

/// The fitted tube against the true cylinder (axis point anywhere on the true axis).
void expectTube(const FoundTube& t, const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double radius) {
  EXPECT_NEAR(t.radius, radius, 0.0003);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(t.axis.dot(axis.normalized())))), units::degToRad(0.05));
  const Eigen::Vector3d w = t.axisPoint - point;
  EXPECT_LT((w - w.dot(axis.normalized()) * axis.normalized()).norm(), 0.0003);
  EXPECT_LT(t.residual, 0.0002);
}

/// One joint type per test (each fit is a second or so; under the sanitizers much more).
class JointSeamsTypeTest : public ::testing::TestWithParam<TubularJointType> {};

TEST_P(JointSeamsTypeTest, TheParametricJointReimportedFromStlHasItsSeams) {
  {
    const TubularJointType type = GetParam();
    const P p = P::defaults(type);
    auto found = throughStl(fj::jointMesh(p));
    ASSERT_TRUE(found.ok()) << found.error().message;
    ASSERT_EQ(found->joint.braces.size(), p.braces.size());
    EXPECT_EQ(found->joint.source, TubeSource::Mesh);
    expectTube(found->joint.chord, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.5 * p.chordOuterDiameter);
    EXPECT_NEAR(found->joint.chord.wallThickness, p.chordWallThickness, 0.0005);
    EXPECT_NEAR(2 * found->joint.chord.halfLength, p.chordLength, 0.01);
    auto axes = resolveBraces(p);
    for (std::size_t b = 0; b < p.braces.size(); ++b) {
      expectTube(found->joint.braces[b], (*axes)[b].origin, (*axes)[b].d, (*axes)[b].outerRadius);
      EXPECT_GT(found->joint.braces[b].axis.dot((*axes)[b].d), 0.99) << "a brace's axis points away from the chord";
      EXPECT_NEAR(found->joint.braces[b].wallThickness, p.braces[b].wallThickness, 0.0005);
      EXPECT_NEAR(found->geometry.braces[b].angle, p.braces[b].angle, units::degToRad(0.05));
    }
    const double error = fj::worstSeamError(found->seams, analyticSeams(p));
    EXPECT_LT(error, kSeamTolerance);
    RecordProperty("seam_error_mm_" + std::string(toString(type)), std::to_string(units::mToMm(error)));
    std::cout << toString(type) << ": seam error " << units::mToMm(error) << " mm, chord residual "
              << units::mToMm(found->joint.chord.residual) << " mm\n";
    // The same weld sections as the parametric joint (names and places).
    auto mine = makeWeldSections(found->geometry);
    auto theirs = makeWeldSections(p);
    ASSERT_TRUE(mine && theirs);
    ASSERT_EQ(mine->size(), theirs->size());
    for (std::size_t k = 0; k < mine->size(); ++k) {
      EXPECT_EQ((*mine)[k].name, (*theirs)[k].name);
      EXPECT_LT(((*mine)[k].start.position - (*theirs)[k].start.position).norm(), kSeamTolerance);
    }
  }
}

TEST_P(JointSeamsTypeTest, TheFileFrameDoesNotMatter) {
  const Pose T = fj::someFileFrame();
  {
    const P p = P::defaults(GetParam());
    TriangleMesh mesh = fj::jointMesh(p);
    mesh.transform(T);
    auto found = throughStl(mesh);
    ASSERT_TRUE(found.ok()) << found.error().message;
    EXPECT_LT(fj::worstSeamError(found->seams, analyticSeams(p, T)), kSeamTolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(TYK, JointSeamsTypeTest,
                         ::testing::Values(TubularJointType::T, TubularJointType::Y, TubularJointType::K),
                         [](const ::testing::TestParamInfo<TubularJointType>& typeInfo) { return std::string(toString(typeInfo.param)); });

TEST(JointSeamsTest, AnXJointFindsBothBraces) {
  // X: a T joint and the same turned half a turn about the chord axis: braces above and below,
  // coaxial (one cylinder for RANSAC, two tubes apart along it).
  P t = P::defaults(TubularJointType::T);
  TriangleMesh x = fj::jointMesh(t);
  TriangleMesh below = x;
  Pose half = Pose::Identity();
  half.linear() = Eigen::AngleAxisd(units::kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  below.transform(half);
  x.append(below);
  auto found = throughStl(x);
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_EQ(found->joint.braces.size(), 2u);
  auto expected = analyticSeams(t);
  expected.push_back(fj::moved(expected[0], half));
  EXPECT_LT(fj::worstSeamError(found->seams, expected), kSeamTolerance);
}

TEST(JointSeamsTest, AMultiplanarKtJointFindsEveryBrace) {
  // KT: three braces on one chord, the middle one upright, and a fourth out of their plane.
  std::vector<P> parts;
  for (auto [position, angle, lean] : {std::tuple{-0.9, 45.0, BraceLean::MinusX}, std::tuple{0.0, 90.0, BraceLean::PlusX},
                                       std::tuple{0.9, 45.0, BraceLean::PlusX}}) {
    P p = P::defaults(angle == 90.0 ? TubularJointType::T : TubularJointType::Y);
    p.chordLength = 3.2;
    p.braces[0].position = position;
    p.braces[0].angle = units::degToRad(angle);
    p.braces[0].lean = lean;
    p.braces[0].outerDiameter = 0.2;
    ASSERT_TRUE(validate(p)) << validate(p).error().message;
    parts.push_back(p);
  }
  TriangleMesh kt;
  std::vector<std::vector<SeamPoint>> ktSeams;
  for (const P& p : parts) {
    kt.append(fj::jointMesh(p));
    ktSeams.push_back(analyticSeams(p)[0]);
  }
  // Multiplanar: the upright brace again, turned a quarter turn about the chord axis.
  Pose quarter = Pose::Identity();
  quarter.linear() = Eigen::AngleAxisd(0.5 * units::kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  TriangleMesh side = fj::jointMesh(parts[1]);
  side.transform(quarter);
  kt.append(side);
  ktSeams.push_back(fj::moved(ktSeams[1], quarter));
  auto found = throughStl(kt);
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_EQ(found->joint.braces.size(), 4u);
  EXPECT_LT(fj::worstSeamError(found->seams, ktSeams), kSeamTolerance);
}

TEST(JointSeamsTest, NoiseAndHolesStillFit) {
  const P p = P::defaults(TubularJointType::Y);
  TriangleMesh mesh = fj::jointMesh(p);
  fj::addNoise(mesh, 0.0003, 7);
  const double before = fj::area(mesh);
  fj::punchHoles(mesh, 30, 0.1, 11);
  EXPECT_LT(fj::area(mesh), 0.97 * before) << "the holes remove a few per cent of the surface";
  auto found = throughStl(mesh);
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_EQ(found->joint.braces.size(), 1u);
  EXPECT_LT(found->joint.chord.residual, 0.0005);
  const double error = fj::worstSeamError(found->seams, analyticSeams(p));
  std::cout << "noise 0.3 mm and holes: seam error " << units::mToMm(error) << " mm, residuals "
            << units::mToMm(found->joint.chord.residual) << " / " << units::mToMm(found->joint.braces[0].residual)
            << " mm\n";
  EXPECT_LT(error, kSeamTolerance);
}

TEST(JointSeamsTest, TooMuchMissingIsAClearError) {
  const P p = P::defaults(TubularJointType::T);
  // The brace (everything within its radius + 5 mm of its axis above z = 0.2 m, down into the
  // chord) cut down to a 60 deg strip along its length: not a tube any more.
  TriangleMesh mesh = fj::jointMesh(p);
  std::erase_if(mesh.triangles, [&](const Eigen::Vector3i& t) {
    const Eigen::Vector3d c = (mesh.vertices[static_cast<std::size_t>(t[0])] + mesh.vertices[static_cast<std::size_t>(t[1])] +
                               mesh.vertices[static_cast<std::size_t>(t[2])]) / 3.0;
    return c.z() > 0.2 && std::hypot(c.x(), c.y()) < 0.1365 + 0.005 &&
           std::abs(std::atan2(c.y(), c.x())) > units::degToRad(30.0);
  });
  auto found = throughStl(mesh);
  ASSERT_FALSE(found.ok());
  EXPECT_NE(found.error().message.find("only one tube found"), std::string::npos) << found.error().message;
  EXPECT_NE(found.error().message.find("part.stl"), std::string::npos) << found.error().message;

  // Nothing round at all: a box.
  TriangleMesh box;
  for (int k = 0; k < 8; ++k) box.vertices.emplace_back(k & 1 ? 0.3 : 0.0, k & 2 ? 0.2 : 0.0, k & 4 ? 0.1 : 0.0);
  for (const auto& f : std::vector<Eigen::Vector3i>{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}})
    box.triangles.push_back(f);
  found = throughStl(box);
  ASSERT_FALSE(found.ok());
  EXPECT_NE(found.error().message.find("tube fit:"), std::string::npos) << found.error().message;
  // flat faces, so rectangular sections were looked for too: the box is solid, not a tube
  EXPECT_NE(found.error().message.find("solid (no bore"), std::string::npos) << found.error().message;
}

TEST(JointSeamsTest, AStepPartGivesItsExactTubesAndTheAnalyticSeam) {
  // the committed seed: a T joint written by OpenCASCADE from the parametric defaults
  auto found = findJointSeams(weldcell::test::sourceDir() / "tests/data/step/t-joint.step");
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(found->joint.source, TubeSource::Step);
  ASSERT_EQ(found->joint.braces.size(), 1u);
  EXPECT_EQ(found->joint.chord.residual, 0.0);
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  EXPECT_NEAR(found->joint.chord.radius, 0.5 * p.chordOuterDiameter, 1e-6);
  EXPECT_NEAR(found->joint.braces[0].radius, 0.5 * p.braces[0].outerDiameter, 1e-6);
  // every seam point on both cylinders
  const FoundTube& c = found->joint.chord;
  const FoundTube& b = found->joint.braces[0];
  auto radial = [](const FoundTube& t, const Eigen::Vector3d& q) { return ((q - t.axisPoint) - (q - t.axisPoint).dot(t.axis) * t.axis).norm(); };
  ASSERT_FALSE(found->seams[0].empty());
  for (const auto& s : found->seams[0]) {
    EXPECT_NEAR(radial(c, s.position), c.radius, 1e-6);
    EXPECT_NEAR(radial(b, s.position), b.radius, 1e-6);
  }
  auto missing = findJointSeams(std::filesystem::path("/nonexistent/part.STEP"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/part.STEP"), std::string::npos) << missing.error().message;
}

TEST(JointSeamsTest, CancelStops) {
  Progress progress;
  progress.cancel.cancel();
  auto found = findJointSeams(fj::jointMesh(P::defaults(TubularJointType::T)), {}, progress);
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error().code, Error::Code::Cancelled);
}

}  // namespace joint_seams_test
}  // namespace weldcell::geometry
