// STEP/IGES translated in a child process (StepReadOptions::isolate, the default): the same part
// as in-process, the same errors, OCCT's crash and its time limit as errors naming the file, and
// fuzz_step's hang reproduction (78 damaged files in one process) read to the end.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "StepTestFiles.hpp"
#include "TestData.hpp"
#include "common/Diagnostics.hpp"
#include "geometry/StepReader.hpp"

namespace weldcell::geometry {
namespace step_isolation_test {

using test::step_files::JointFile;
using test::step_files::Layout;

void expectSameTube(const FoundTube& a, const FoundTube& b) {
  EXPECT_EQ(a.axisPoint, b.axisPoint);
  EXPECT_EQ(a.axis, b.axis);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.halfLength, b.halfLength);
  EXPECT_EQ(a.support, b.support);
  EXPECT_EQ(a.wallThickness, b.wallThickness);
}

/// The isolated read of `path` gives exactly the in-process one: mesh, parts, tubes, joint, notes.
void expectSameAsInProcess(const std::filesystem::path& path, StepReadOptions options = {}) {
  SCOPED_TRACE(path.filename().string());
  options.isolate = false;
  auto here = readStep(path, options);
  options.isolate = true;
  auto there = readStep(path, options);
  ASSERT_TRUE(here.ok()) << here.error().message;
  ASSERT_TRUE(there.ok()) << there.error().message;
  EXPECT_FALSE(here->mesh.empty());
  EXPECT_EQ(there->mesh.vertices, here->mesh.vertices);
  EXPECT_EQ(there->mesh.triangles, here->mesh.triangles);
  EXPECT_EQ(there->partCount, here->partCount);
  EXPECT_EQ(there->notes, here->notes);
  ASSERT_EQ(there->tubes.size(), here->tubes.size());
  for (std::size_t i = 0; i < here->tubes.size(); ++i) expectSameTube(there->tubes[i], here->tubes[i]);
  ASSERT_EQ(there->joint.ok(), here->joint.ok());
  if (!here->joint.ok()) {
    EXPECT_EQ(there->joint.error().message, here->joint.error().message);
    return;
  }
  EXPECT_EQ(there->joint->source, TubeSource::Step);
  expectSameTube(there->joint->chord, here->joint->chord);
  ASSERT_EQ(there->joint->braces.size(), here->joint->braces.size());
  for (std::size_t i = 0; i < here->joint->braces.size(); ++i)
    expectSameTube(there->joint->braces[i], here->joint->braces[i]);
}

/// Both paths fail on `path` with the same code and message, which names the file.
void expectSameError(const std::filesystem::path& path, const std::string& words, StepReadOptions options = {}) {
  SCOPED_TRACE(path.filename().string());
  options.isolate = false;
  auto here = readStep(path, options);
  options.isolate = true;
  auto there = readStep(path, options);
  ASSERT_FALSE(here.ok());
  ASSERT_FALSE(there.ok());
  EXPECT_EQ(there.error().code, here.error().code);
  EXPECT_EQ(there.error().message, here.error().message);
  EXPECT_NE(there.error().message.find(path.string()), std::string::npos) << there.error().message;
  EXPECT_NE(there.error().message.find(words), std::string::npos) << there.error().message;
}

void expectNoZombie() {
  int status = 0;
  EXPECT_LE(::waitpid(-1, &status, WNOHANG), 0) << "a read's child process was left unreaped";
}

class StepReaderIsolationTest : public ::testing::Test {
 protected:
  test::TempDir dir;
};

TEST_F(StepReaderIsolationTest, IsolatedReadGivesTheInProcessPart) {
  const auto t = TubularJointParameters::defaults(TubularJointType::T);
  const auto k = TubularJointParameters::defaults(TubularJointType::K);
  ASSERT_EQ(test::step_files::write(dir / "t.step", {test::step_files::jointTubes(t, true)}), "");
  JointFile mm{test::step_files::jointTubes(k, true)};
  mm.unit = "MM";
  mm.schema = "AP242DIS";
  ASSERT_EQ(test::step_files::write(dir / "k-mm.step", mm), "");
  JointFile assembly{test::step_files::jointTubes(t, false)};
  assembly.layout = Layout::Assembly;
  assembly.box = true;
  ASSERT_EQ(test::step_files::write(dir / "assembly.step", assembly), "");
  JointFile iges{test::step_files::jointTubes(t, true)};
  iges.iges = true;
  ASSERT_EQ(test::step_files::write(dir / "t.igs", iges), "");

  expectSameAsInProcess(dir / "t.step");
  expectSameAsInProcess(dir / "k-mm.step");
  expectSameAsInProcess(dir / "assembly.step");
  StepReadOptions withIges;
  withIges.readIges = true;
  expectSameAsInProcess(dir / "t.igs", withIges);
  StepReadOptions fine;
  fine.chordTolerance = 0.1e-3;
  expectSameAsInProcess(dir / "t.step", fine);
  expectNoZombie();
}

TEST_F(StepReaderIsolationTest, ErrorsOfTheChildAreTheInProcessOnes) {
  test::writeText(dir / "garbage.step",
                  "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT(('',(0.,0.,\n"
                  "#2=))))((;\nENDSEC;\nEND-ISO-10303-21;\n");
  test::writeText(dir / "noshape.step",
                  "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('a','',(''),(''),'','','');\n"
                  "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\n"
                  "ENDSEC;\nEND-ISO-10303-21;\n");
  // OCCT's parser fails on an entity (its model's check, read in the child).
  test::writeText(dir / "parse.step",
                  "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('a','',(''),(''),'','','');\n"
                  "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\n"
                  "#2=CARTESIAN_POINT('',(0.5 part));\nENDSEC;\nEND-ISO-10303-21;\n");
  // Parsed, then refused by the entity checks in the child (a vertex on a 2D point).
  const auto seed = test::readText(test::sourceDir() / "tests/data/fuzz/fuzz_step/vertex-on-a-2d-point.step.bin");
  ASSERT_FALSE(seed.empty());
  test::writeText(dir / "vertex.step", seed);
  ::testing::internal::CaptureStdout();
  expectSameError(dir / "garbage.step", "");
  expectSameError(dir / "noshape.step", "no ");
  expectSameError(dir / "parse.step", "damaged: Undefined Parsing");
  expectSameError(dir / "vertex.step", "damaged STEP file: entity");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "") << "OpenCASCADE printed";
  expectNoZombie();
}

TEST_F(StepReaderIsolationTest, CrashOfOcctIsAnErrorNamingTheFile) {
  // The committed IGES seed with one B-spline curve's upper index of sum (36) made 9999: OCCT
  // 7.6's IGES parser reads past its parameters (a segmentation fault in-process).
  std::string text = test::readText(test::sourceDir() / "tests/data/step/t-joint.igs");
  const std::string line = "126,36,8,0,0,1,0,0.,0.,0.,0.,0.,0.,0.,0.,0.,0.376524515,         0000029P0000020";
  const std::string damaged = "126,9999,8,0,0,1,0,0.,0.,0.,0.,0.,0.,0.,0.,0.,0.376524515,       0000029P0000020";
  const auto at = text.find(line);
  ASSERT_NE(at, std::string::npos) << "tests/data/step/t-joint.igs changed: pick another B-spline curve";
  text.replace(at, line.size(), damaged);
  const auto path = dir / "crash.igs";
  test::writeText(path, text);
  StepReadOptions options;
  options.readIges = true;
  auto part = readStep(path, options);
  ASSERT_FALSE(part.ok());
  EXPECT_EQ(part.error().code, Error::Code::ParseError);
  EXPECT_EQ(part.error().message,
            path.string() + ": OpenCASCADE crashed reading it (Segmentation fault); the read was stopped");
  expectNoZombie();
}

TEST_F(StepReaderIsolationTest, TimeLimitStopsTheReadNamingTheFile) {
  const auto t = TubularJointParameters::defaults(TubularJointType::T);
  const auto path = dir / "t.step";
  ASSERT_EQ(test::step_files::write(path, {test::step_files::jointTubes(t, true)}), "");
  StepReadOptions options;
  options.timeLimitSeconds = 1e-4;  // far less than a fork and OCCT's parse of a joint take
  auto part = readStep(path, options);
  ASSERT_FALSE(part.ok());
  EXPECT_EQ(part.error().code, Error::Code::Failed);
  EXPECT_EQ(part.error().message, path.string() +
                                      ": OpenCASCADE did not finish reading it within 0.0001 s (a damaged file?); "
                                      "the read was stopped");
  expectNoZombie();
  // and the next read, with time, is whole
  EXPECT_TRUE(readStep(path).ok());
}

TEST_F(StepReaderIsolationTest, TimeLimitOutsideItsRangeIsRefused) {
  for (const double s : {0.0, -1.0, 3600.5, std::nan("")}) {
    StepReadOptions options;
    options.timeLimitSeconds = s;
    auto part = readStep(dir / "x.step", options);
    ASSERT_FALSE(part.ok());
    EXPECT_EQ(part.error().code, Error::Code::InvalidArgument);
    EXPECT_NE(part.error().message.find("timeLimitSeconds"), std::string::npos) << part.error().message;
  }
}

// fuzz_step's open finding: OCCT 7.6 spun in StepData_StepReaderData::SetEntityNumbers on the 78th
// of these files read in one process (it reads memory it never initialised there, so whether it
// spins depends on what earlier reads left in the heap; it spun on other files of the set too).
// Isolated, every read ends: a part, an error, or the time limit's error. (Since 2026-12-25 the
// trigger is refused before OCCT: strings must end where OCCT's lexer ends them.)
TEST_F(StepReaderIsolationTest, FuzzStepHangReproductionReadsToTheEnd) {
  const auto tarball = test::sourceDir() / "tests/data/fuzz/open/fuzz_step-hang-after-77-reads.tar.xz";
  const std::string command = "tar -xJf '" + tarball.string() + "' -C '" + dir.path().string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "step-hang"))
    if (e.path().extension() == ".step") files.push_back(e.path());
  std::sort(files.begin(), files.end());  // the order that hung
  ASSERT_EQ(files.size(), 78u);
  StepReadOptions options;  // fuzz_step's
  options.maxFileBytes = 1u << 20;
  options.maxTriangles = 200'000;
  options.chordTolerance = 1e-3;
  options.timeLimitSeconds = 3;
  std::size_t parts = 0, errors = 0, stopped = 0, occtWords = 0, stringsRefused = 0;
  for (const auto& f : files) {
    auto part = readStep(f, options);
    if (part.ok()) {
      ++parts;
      EXPECT_FALSE(part->mesh.empty()) << f;
      continue;
    }
    ++errors;
    const std::string& m = part.error().message;
    EXPECT_EQ(m.rfind(f.string() + ": ", 0), 0u) << m;
    if (m.find("did not finish reading it within 3 s") != std::string::npos) ++stopped;
    if (m.find("Undefined Parsing") != std::string::npos) ++occtWords;
    if (m.find("(OpenCASCADE would") != std::string::npos) ++stringsRefused;
  }
  EXPECT_EQ(parts + errors, files.size());
  EXPECT_GT(parts, 0u);
  // OCCT's own words from the children came back in the errors
  EXPECT_GT(occtWords, 0u);
  // The files whose strings OCCT ends elsewhere than the exchange-structure check (where it then
  // saw entities defined twice and references to none: the spin's trigger) are refused before it.
  EXPECT_GT(stringsRefused, 0u);
  ::testing::Test::RecordProperty("parts", static_cast<int>(parts));
  ::testing::Test::RecordProperty("errors", static_cast<int>(errors));
  ::testing::Test::RecordProperty("stopped_at_the_time_limit", static_cast<int>(stopped));
  expectNoZombie();
}

}  // namespace step_isolation_test
}  // namespace weldcell::geometry
