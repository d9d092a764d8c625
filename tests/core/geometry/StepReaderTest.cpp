// STEP/IGES in: files written by OpenCASCADE in the test (T, Y 30 deg, K, X, an assembly with a
// box, millimetres, AP203/AP214/AP242, IGES), read back in metres; tubes, joint and the exact seam
// against the analytic one of Seam.hpp; hostile files give errors naming the file.
#include "geometry/StepReader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "StepTestFiles.hpp"
#include "TestData.hpp"
#include "geometry/Seam.hpp"
#include "geometry/StepSeam.hpp"
#include "geometry/StepTubes.hpp"

namespace weldcell::geometry {
namespace step_reader_test {

using test::step_files::JointFile;
using test::step_files::Layout;
using test::step_files::Tube;

constexpr double kSeamTolerance = 0.2e-3;  // [m] the seam against the analytic curve
constexpr double kPi = std::numbers::pi;

TubularJointParameters yAt30() {
  auto p = TubularJointParameters::defaults(TubularJointType::Y);
  p.braces[0].angle = kPi / 6;
  p.braces[0].length = 1.2;
  p.braces[0].position = -0.3;
  EXPECT_TRUE(validate(p).ok()) << validate(p).error().message;
  return p;
}

std::filesystem::path writeFile(const test::TempDir& dir, const std::string& name, const JointFile& file) {
  const auto path = dir / name;
  const std::string error = test::step_files::write(path, file);
  EXPECT_EQ(error, "") << name;
  return path;
}

StepPart readOk(const std::filesystem::path& path, const StepReadOptions& options = {}) {
  auto part = readStep(path, options);
  EXPECT_TRUE(part.ok()) << (part.ok() ? "" : part.error().message);
  return part.ok() ? std::move(part).value() : StepPart{};
}

/// Chord along x through the origin in every test file.
double distanceToX(const Eigen::Vector3d& p) { return std::hypot(p.y(), p.z()); }

double distanceToLine(const Eigen::Vector3d& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d w = p - o;
  return (w - w.dot(d) * d).norm();
}

/// Every seam point on both cylinders and on the analytic seam of `reference`, the normals and
/// tangents as the analytic ones, the curve closed around the whole brace. Returns the largest
/// distance to the analytic seam.
double expectSeamMatches(const FoundJoint& joint, std::size_t brace, const BraceAxis& reference, double R,
                         int count = 96) {
  auto seam = stepSeam(joint, brace, count);
  EXPECT_TRUE(seam.ok()) << (seam.ok() ? "" : seam.error().message);
  if (!seam.ok()) return 1e9;
  EXPECT_EQ(seam->size(), static_cast<std::size_t>(count));
  const double r = reference.outerRadius;
  double worst = 0.0;
  for (std::size_t k = 0; k < seam->size(); ++k) {
    const SeamPoint& s = (*seam)[k];
    SCOPED_TRACE("brace " + std::to_string(brace) + ", point " + std::to_string(k));
    EXPECT_NEAR(s.t, 2 * kPi * static_cast<double>(k) / count, 1e-12);
    EXPECT_NEAR(distanceToX(s.position), R, kSeamTolerance);
    EXPECT_NEAR(distanceToLine(s.position, reference.origin, reference.d), r, kSeamTolerance);
    const SeamPoint ref = seamPoint(reference, r, R, s.t);
    const double d = (s.position - ref.position).norm();
    worst = std::max(worst, d);
    EXPECT_LT(d, kSeamTolerance);
    EXPECT_LT((s.chordNormal - ref.chordNormal).norm(), 1e-3);
    EXPECT_LT((s.braceNormal - ref.braceNormal).norm(), 1e-3);
    EXPECT_GT(s.tangent.dot(ref.tangent), 0.999);
    EXPECT_NEAR(s.tangent.dot(s.chordNormal), 0.0, 1e-9);
    EXPECT_NEAR(s.tangent.dot(s.braceNormal), 0.0, 1e-9);
    // closed: every step, the last to the first too, is short
    const SeamPoint& next = (*seam)[(k + 1) % seam->size()];
    EXPECT_LT((next.position - s.position).norm(), 4.0 * 2 * kPi * r / count);
  }
  return worst;
}

void expectAxisNear(const BraceAxis& a, const BraceAxis& b) {
  EXPECT_LT((a.origin - b.origin).norm(), 1e-6);
  EXPECT_LT((a.d - b.d).norm(), 1e-6);
  EXPECT_LT((a.e1 - b.e1).norm(), 1e-6);
  EXPECT_LT((a.e2 - b.e2).norm(), 1e-6);
  EXPECT_NEAR(a.outerRadius, b.outerRadius, 1e-6);
  EXPECT_NEAR(a.angle, b.angle, 1e-6);
}

/// The joint of a parametric joint's file: chord on x, every brace's axis and seam as resolveBraces'.
void expectJointOf(const StepPart& part, const TubularJointParameters& p, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(part.joint.ok()) << part.joint.error().message;
  const FoundJoint& joint = *part.joint;
  EXPECT_EQ(joint.source, TubeSource::Step);
  const double R = 0.5 * p.chordOuterDiameter;
  EXPECT_NEAR(joint.chord.radius, R, 1e-6);
  EXPECT_LT((joint.chord.axis - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT(distanceToX(joint.chord.axisPoint), 1e-6);
  EXPECT_NEAR(joint.chord.axisPoint.x(), 0.0, 1e-6);
  EXPECT_NEAR(joint.chord.halfLength, 0.5 * p.chordLength, 1e-6);
  EXPECT_EQ(joint.chord.residual, 0.0);
  EXPECT_GE(joint.chord.support, 1u);
  const auto axes = resolveBraces(p);
  ASSERT_TRUE(axes.ok());
  ASSERT_EQ(joint.braces.size(), axes->size());
  for (std::size_t i = 0; i < axes->size(); ++i) {
    const BraceAxis& ref = (*axes)[i];
    EXPECT_NEAR(joint.braces[i].radius, ref.outerRadius, 1e-6);
    EXPECT_LT((joint.braces[i].axis - ref.d).norm(), 1e-9) << i;
    auto found = braceAxis(joint, i);
    ASSERT_TRUE(found.ok());
    expectAxisNear(*found, ref);
    const double worst = expectSeamMatches(joint, i, ref, R);
    std::ostringstream deviation;
    deviation << std::scientific << worst;
    ::testing::Test::RecordProperty(what + "_brace" + std::to_string(i) + "_seam_max_deviation_m", deviation.str());
  }
}

class StepReaderTest : public ::testing::Test {
 protected:
  test::TempDir dir;
};

TEST_F(StepReaderTest, TJointLoadsInMetresWithItsTubesAndExactSeam) {
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  const auto path = writeFile(dir, "t.step", {test::step_files::jointTubes(p, true)});
  const StepPart part = readOk(path);
  EXPECT_EQ(part.partCount, 1u);
  ASSERT_FALSE(part.mesh.empty());
  EXPECT_TRUE(part.mesh.isValid());
  const auto box = part.mesh.bounds();
  EXPECT_NEAR(box.min().x(), -1.0, 1e-6);
  EXPECT_NEAR(box.max().x(), 1.0, 1e-6);
  EXPECT_NEAR(box.max().z(), resolveBraces(p)->front().length, 1e-6);  // the brace's end cap (0.8 m)
  EXPECT_NEAR(box.min().z(), -0.25, 1e-3);
  EXPECT_NEAR(box.max().y(), 0.25, 1e-3);
  EXPECT_LE(box.max().y(), 0.25 + 1e-9);
  // two outer cylinders; the bores left out
  ASSERT_EQ(part.tubes.size(), 2u);
  expectJointOf(part, p, "T");
  EXPECT_GT(test::countOf([&] {
    std::string all;
    for (const auto& n : part.notes) all += n + "\n";
    return all;
  }(), "bore"), 0);
}

TEST_F(StepReaderTest, YJointAt30DegreesHasTheSaddleOfSeamHpp) {
  const auto p = yAt30();
  const StepPart part = readOk(writeFile(dir, "y30.step", {test::step_files::jointTubes(p, true)}));
  expectJointOf(part, p, "Y30");
}

TEST_F(StepReaderTest, KJointHasBothBracesInOrderAlongTheChord) {
  const auto p = TubularJointParameters::defaults(TubularJointType::K);
  JointFile file{test::step_files::jointTubes(p, true)};
  file.schema = "AP203";
  const StepPart part = readOk(writeFile(dir, "k.step", file));
  expectJointOf(part, p, "K");
  ASSERT_TRUE(part.joint.ok());
  EXPECT_LT(part.joint->braces[0].axisPoint.x(), part.joint->braces[1].axisPoint.x());
}

TEST_F(StepReaderTest, XJointBracesOnOneLineOnBothSidesAreTwoBraces) {
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  auto tubes = test::step_files::jointTubes(p, true);
  Tube below = tubes[1];
  below.axis = -Eigen::Vector3d::UnitZ();
  tubes.push_back(below);
  JointFile file{tubes};
  file.schema = "AP242DIS";
  const StepPart part = readOk(writeFile(dir, "x.step", file));
  ASSERT_TRUE(part.joint.ok()) << part.joint.error().message;
  ASSERT_EQ(part.joint->braces.size(), 2u);
  const double R = 0.25;
  BraceAxis up = resolveBraces(p)->front();
  BraceAxis down = up;
  down.d = -Eigen::Vector3d::UnitZ();
  down.e2 = down.d.cross(down.e1);
  EXPECT_LT((part.joint->braces[0].axis - up.d).norm(), 1e-9);
  EXPECT_LT((part.joint->braces[1].axis - down.d).norm(), 1e-9);
  expectAxisNear(*braceAxis(*part.joint, 0), up);
  expectAxisNear(*braceAxis(*part.joint, 1), down);
  expectSeamMatches(*part.joint, 0, up, R);
  expectSeamMatches(*part.joint, 1, down, R);
}

TEST_F(StepReaderTest, AssemblyInstancesArePlacedAndTheBoxIsLeftOut) {
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  auto tubes = test::step_files::jointTubes(p, true);
  Tube second = tubes[1];
  tubes[1].base.x() = -0.5;
  second.base.x() = 0.5;
  tubes.push_back(second);  // the same brace shape, a second instance
  JointFile file{tubes};
  file.layout = Layout::Assembly;
  file.box = true;
  const auto path = writeFile(dir, "assembly.step", file);
  const std::string text = test::readText(path);
  EXPECT_GE(test::countOf(text, "NEXT_ASSEMBLY_USAGE_OCCURRENCE"), 4);
  const StepPart part = readOk(path);
  EXPECT_EQ(part.partCount, 4u);
  const auto box = part.mesh.bounds();
  EXPECT_NEAR(box.min().x(), -1.0, 1e-6);
  EXPECT_NEAR(box.max().x(), 1.0, 1e-6);
  EXPECT_NEAR(box.max().z(), 0.8, 1e-6);          // the braces stand up: their location applied
  EXPECT_NEAR(box.max().y(), 0.75 + 0.2, 1e-6);    // the box beside the chord
  ASSERT_TRUE(part.joint.ok()) << part.joint.error().message;
  ASSERT_EQ(part.joint->braces.size(), 2u);
  EXPECT_NEAR(part.joint->braces[0].axisPoint.x(), -0.5, 1e-6);
  EXPECT_NEAR(part.joint->braces[1].axisPoint.x(), 0.5, 1e-6);
  bool boxNoted = false;
  for (const auto& n : part.notes) boxNoted = boxNoted || n.find("no cylindrical face") != std::string::npos;
  EXPECT_TRUE(boxNoted);
  for (std::size_t i = 0; i < 2; ++i) {
    BraceAxis ref = resolveBraces(p)->front();
    ref.origin.x() = i == 0 ? -0.5 : 0.5;
    expectSeamMatches(*part.joint, i, ref, 0.25);
  }
}

TEST_F(StepReaderTest, MillimetreFileLoadsInMetres) {
  const auto p = yAt30();
  JointFile file{test::step_files::jointTubes(p, true)};
  file.unit = "MM";
  const auto path = writeFile(dir, "y30-mm.step", file);
  const std::string text = test::readText(path);
  EXPECT_GT(test::countOf(text, ".MILLI."), 0) << "the file declares millimetres";
  EXPECT_GT(test::countOf(text, "250."), 0) << "the chord radius is written as 250 (mm)";
  const StepPart part = readOk(path);
  const auto box = part.mesh.bounds();
  EXPECT_NEAR(box.min().x(), -1.0, 1e-6);
  EXPECT_NEAR(box.max().x(), 1.0, 1e-6);
  expectJointOf(part, p, "Y30mm");
}

TEST_F(StepReaderTest, SeparateSolidsReachingIntoTheChordMakeTheSameJoint) {
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  JointFile file{test::step_files::jointTubes(p, false)};
  file.layout = Layout::Compound;
  const StepPart part = readOk(writeFile(dir, "compound.step", file));
  EXPECT_EQ(part.partCount, 2u);
  expectJointOf(part, p, "compound");
}

TEST_F(StepReaderTest, IgesComesWithTheSameCodeWhenTurnedOn) {
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  JointFile file{test::step_files::jointTubes(p, true)};
  file.iges = true;
  const auto path = writeFile(dir, "t.igs", file);
  auto off = readStep(path);
  ASSERT_FALSE(off.ok()) << "IGES is off by default";
  EXPECT_NE(off.error().message.find("IGES files are not read"), std::string::npos) << off.error().message;
  StepReadOptions withIges;
  withIges.readIges = true;
  const StepPart part = readOk(path, withIges);
  EXPECT_FALSE(part.mesh.empty());
  expectJointOf(part, p, "iges");
}

TEST_F(StepReaderTest, OverlappingBracesAreRefusedNamingBoth) {
  auto p = TubularJointParameters::defaults(TubularJointType::T);
  auto tubes = test::step_files::jointTubes(p, true);
  Tube second = tubes[1];
  tubes[1].base.x() = -0.1;
  second.base.x() = 0.1;
  tubes.push_back(second);
  const StepPart part = readOk(writeFile(dir, "overlap.step", {tubes}));
  EXPECT_FALSE(part.mesh.empty()) << "the mesh loads without a joint";
  ASSERT_FALSE(part.joint.ok());
  const std::string& m = part.joint.error().message;
  EXPECT_NE(m.find("brace 0"), std::string::npos) << m;
  EXPECT_NE(m.find("brace 1"), std::string::npos) << m;
  EXPECT_NE(m.find("overlap"), std::string::npos) << m;
}

TEST_F(StepReaderTest, FinerToleranceGivesMoreTriangles) {
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  const auto path = writeFile(dir, "t.step", {test::step_files::jointTubes(p, false)});
  StepReadOptions coarse;
  coarse.chordTolerance = 2e-3;
  StepReadOptions fine;
  fine.chordTolerance = 0.1e-3;
  EXPECT_GT(readOk(path, fine).mesh.triangleCount(), readOk(path, coarse).mesh.triangleCount());
  StepReadOptions tiny;
  tiny.maxTriangles = 10;
  auto refused = readStep(path, tiny);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("triangles"), std::string::npos) << refused.error().message;
}

// ---- hostile and broken files ------------------------------------------------------------------

void expectError(const std::filesystem::path& path, const std::string& words, const StepReadOptions& options = {}) {
  ::testing::internal::CaptureStdout();
  auto part = readStep(path, options);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(out, "") << "OpenCASCADE printed";
  ASSERT_FALSE(part.ok()) << path;
  const std::string& m = part.error().message;
  EXPECT_NE(m.find(path.string()), std::string::npos) << m;
  EXPECT_NE(m.find(words), std::string::npos) << m;
}

TEST_F(StepReaderTest, MissingEmptyAndTooLargeFilesAreNamed) {
  expectError(dir / "none.step", "no such file");
  test::writeText(dir / "empty.stp", "");
  expectError(dir / "empty.stp", "empty");
  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  const auto path = writeFile(dir, "t.step", {test::step_files::jointTubes(p, false)});
  StepReadOptions small;
  small.maxFileBytes = 1000;
  expectError(path, "more than the limit", small);
}

TEST_F(StepReaderTest, NotStepTruncatedAndCorruptFilesAreNamed) {
  test::writeText(dir / "text.step", "solid joint\nfacet normal 0 0 1\n");
  expectError(dir / "text.step", "not a STEP file");
  test::writeText(dir / "text.iges", "hello\n");
  StepReadOptions withIges;
  withIges.readIges = true;
  expectError(dir / "text.iges", "not an IGES file", withIges);

  const auto p = TubularJointParameters::defaults(TubularJointType::T);
  const auto path = writeFile(dir, "t.step", {test::step_files::jointTubes(p, false)});
  const std::string text = test::readText(path);
  test::writeText(dir / "half.step", text.substr(0, text.size() / 2));
  expectError(dir / "half.step", "truncated");

  test::writeText(dir / "garbage.step",
                  "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT(('',(0.,0.,\n"
                  "#2=))))((;\nENDSEC;\nEND-ISO-10303-21;\n");
  expectError(dir / "garbage.step", "");

  test::writeText(dir / "noshape.step",
                  "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('a','',(''),(''),'','','');\n"
                  "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\n"
                  "ENDSEC;\nEND-ISO-10303-21;\n");
  expectError(dir / "noshape.step", "no ");
}

TEST_F(StepReaderTest, BadOptionsAreRefused) {
  StepReadOptions o;
  o.chordTolerance = 0.0;
  auto part = readStep(dir / "x.step", o);
  ASSERT_FALSE(part.ok());
  EXPECT_NE(part.error().message.find("chordTolerance"), std::string::npos);
}

TEST(StepReaderExtensions, StepAndIgesExtensionsInAnyCase) {
  EXPECT_TRUE(isStepPath("a.STEP"));
  EXPECT_TRUE(isStepPath("a.stp"));
  EXPECT_TRUE(isStepPath("a.Igs"));
  EXPECT_TRUE(isStepPath("a.iges"));
  EXPECT_FALSE(isStepPath("a.stl"));
  EXPECT_EQ(supportedStepExtensions().size(), 4u);
}

// ---- the committed files: seeds of fuzz_step (WELDCELL_UPDATE_GOLDEN=1 rewrites them) ------------

struct SeedFile {
  const char* name;
  JointFile file;
  std::size_t braces;
};

std::vector<SeedFile> seedFiles() {
  const auto t = TubularJointParameters::defaults(TubularJointType::T);
  const auto k = TubularJointParameters::defaults(TubularJointType::K);
  std::vector<SeedFile> seeds;
  seeds.push_back({"t-joint.step", {test::step_files::jointTubes(t, false)}, 1});
  JointFile y{test::step_files::jointTubes(yAt30(), false)};
  y.unit = "MM";
  y.schema = "AP242DIS";
  seeds.push_back({"y30-joint-mm.step", y, 1});
  JointFile kf{test::step_files::jointTubes(k, false)};
  kf.layout = Layout::Compound;  // fused, its intersection curves make it 63 KB
  kf.schema = "AP203";
  seeds.push_back({"k-joint-ap203.step", kf, 2});
  JointFile a{test::step_files::jointTubes(t, false)};
  a.layout = Layout::Assembly;
  a.box = true;
  seeds.push_back({"t-assembly-with-box.step", a, 1});
  JointFile ig{test::step_files::jointTubes(t, false)};
  ig.iges = true;
  seeds.push_back({"t-joint.igs", ig, 1});
  return seeds;
}

TEST(StepSeedFiles, CommittedFilesLoadWithTheirJoint) {
  const auto dirPath = test::sourceDir() / "tests/data/step";
  const char* update = std::getenv("WELDCELL_UPDATE_GOLDEN");
  for (const auto& seed : seedFiles()) {
    SCOPED_TRACE(seed.name);
    const auto path = dirPath / seed.name;
    if (update != nullptr && std::string(update) == "1") {
      std::filesystem::create_directories(dirPath);
      ASSERT_EQ(test::step_files::write(path, seed.file), "");
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " (WELDCELL_UPDATE_GOLDEN=1 writes it)";
    EXPECT_LT(std::filesystem::file_size(path), 50'000u);
    StepReadOptions options;
    options.readIges = seed.file.iges;
    const StepPart part = readOk(path, options);
    ASSERT_TRUE(part.joint.ok()) << part.joint.error().message;
    EXPECT_EQ(part.joint->braces.size(), seed.braces);
    EXPECT_NEAR(part.joint->chord.radius, 0.25, 1e-6);
  }
}

}  // namespace step_reader_test
}  // namespace weldcell::geometry
