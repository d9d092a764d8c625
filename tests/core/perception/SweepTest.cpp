#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "PerceptionTestScenes.hpp"
#include "TestData.hpp"
#include "common/Units.hpp"
#include "perception/Sweep.hpp"

namespace weldcell::perception {
namespace {

SweepScene scene() {
  SweepScene s;
  s.workpiece = scenes::joint();
  s.T_world_part = scenes::nominalPose();
  s.fixed = scenes::fixedObjects();
  s.sensors = scenes::sensors();
  s.modelCloud = scenes::jointModelCloud();
  return s;
}

TEST(Sweep, RecordsErrorsAgainstTheTruthAndWritesCsvAndSvg) {
  SweepSettings s;
  s.axis = SweepAxis::X;
  s.maxOffset = 0.2;
  s.steps = 3;
  s.registration.crop = scenes::benchCrop();
  auto rows = runSweep(scene(), s);
  ASSERT_TRUE(rows.ok()) << rows.error().message;
  ASSERT_EQ(rows->size(), 3u);
  EXPECT_DOUBLE_EQ((*rows)[1].offset, 0.1);
  EXPECT_NEAR((*rows)[2].T_world_part_true.translation().x(), 0.2, 1e-12);
  for (const auto& r : *rows) {
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_TRUE(r.result.converged) << r.result.message;
    EXPECT_LT(r.translationError, 0.002);
    EXPECT_LT(r.rotationError, units::degToRad(0.5));
  }
  weldcell::test::TempDir dir;
  ASSERT_TRUE(writeSweepCsv(dir / "s.csv", *rows, s.axis).ok());
  ASSERT_TRUE(writeSweepSvg(dir / "s.svg", *rows, s.axis, "x sweep").ok());
  std::ifstream csv(dir / "s.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("offset_mm,converged,fitness_mm2", 0), 0u);
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 3);
  std::stringstream svg;
  svg << std::ifstream(dir / "s.svg").rdbuf();
  EXPECT_NE(svg.str().find("<svg"), std::string::npos);
  EXPECT_NE(svg.str().find("translation error [mm]"), std::string::npos);
  EXPECT_EQ(svg.str().find("nan"), std::string::npos);
}

TEST(Sweep, ARefusedRegistrationLeavesItsRowWithoutScoreOrError) {
  SweepSettings s;
  s.steps = 1;
  s.maxOffset = 0.1;
  s.registration.crop = CropBox{Eigen::AlignedBox3d(Eigen::Vector3d(10, 10, 10), Eigen::Vector3d(11, 11, 11)),
                                geometry::Pose::Identity()};  // holds no point
  auto rows = runSweep(scene(), s);
  ASSERT_TRUE(rows.ok()) << rows.error().message;
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_NE((*rows)[0].error.find("leaves no point"), std::string::npos) << (*rows)[0].error;
  EXPECT_FALSE((*rows)[0].result.converged);
  weldcell::test::TempDir dir;
  ASSERT_TRUE(writeSweepCsv(dir / "s.csv", *rows, s.axis).ok());
  ASSERT_TRUE(writeSweepSvg(dir / "s.svg", *rows, s.axis, "refused").ok());
  std::ifstream csv(dir / "s.csv");
  std::string header, line;
  std::getline(csv, header);
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("100,0,,,,,,", 0), 0u) << line;  // not a 0 mm error
  EXPECT_NE(line.find("leaves no point"), std::string::npos) << line;
  std::stringstream svg;
  svg << std::ifstream(dir / "s.svg").rdbuf();
  EXPECT_EQ(svg.str().find("nan"), std::string::npos);
  EXPECT_NE(svg.str().find("not converged"), std::string::npos);
}

TEST(Sweep, AComparisonRegistersTheSameCapturesWithEveryMethod) {
  SweepSettings s;
  s.axis = SweepAxis::X;
  s.maxOffset = 0.1;
  s.steps = 2;
  s.registration.crop = scenes::benchCrop();
  RegistrationSettings icp = s.registration;
  icp.method = RegistrationMethod::Icp;
  auto series = runSweepComparison(scene(), s, {{"pipeline", s.registration}, {"icp", icp}});
  ASSERT_TRUE(series.ok()) << series.error().message;
  ASSERT_EQ(series->size(), 2u);
  EXPECT_EQ((*series)[0].method, "pipeline");
  EXPECT_EQ((*series)[1].method, "icp");
  // the reference: each method swept alone sees the same captures (same offsets, same noise seeds)
  for (std::size_t k = 0; k < 2; ++k) {
    SweepSettings alone = s;
    alone.registration = k == 0 ? s.registration : icp;
    auto rows = runSweep(scene(), alone);
    ASSERT_TRUE(rows.ok()) << rows.error().message;
    const auto& got = (*series)[k].rows;
    ASSERT_EQ(got.size(), rows->size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_DOUBLE_EQ(got[i].offset, (*rows)[i].offset);
      EXPECT_EQ(got[i].result.converged, (*rows)[i].result.converged);
      EXPECT_NEAR(got[i].translationError, (*rows)[i].translationError, 1e-9) << k << "/" << i;
      EXPECT_NEAR(got[i].result.fitness, (*rows)[i].result.fitness, 1e-12) << k << "/" << i;
    }
  }
  // at no offset ICP starts on the truth and stays near it (5.3 mm on this small noisy scene)
  EXPECT_LT((*series)[1].rows[0].translationError, 0.01);

  weldcell::test::TempDir dir;
  ASSERT_TRUE(writeSweepCsv(dir / "c.csv", *series, s.axis).ok());
  ASSERT_TRUE(writeSweepSvg(dir / "c.svg", *series, s.axis, "compare").ok());
  std::ifstream csv(dir / "c.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("method,offset_mm,converged,fitness_mm2", 0), 0u) << line;
  std::vector<std::string> methods;
  while (std::getline(csv, line)) methods.push_back(line.substr(0, line.find(',')));
  EXPECT_EQ(methods, (std::vector<std::string>{"pipeline", "pipeline", "icp", "icp"}));
  std::stringstream svg;
  svg << std::ifstream(dir / "c.svg").rdbuf();
  EXPECT_NE(svg.str().find("data-method='pipeline'"), std::string::npos);
  EXPECT_NE(svg.str().find("data-method='icp'"), std::string::npos);
  EXPECT_NE(svg.str().find("<g class='legend'>"), std::string::npos);
  EXPECT_EQ(svg.str().find("nan"), std::string::npos);
  EXPECT_FALSE(runSweepComparison(scene(), s, {}).ok());  // no method
}

TEST(Sweep, OffsetPoseRotatesAboutWorldZThroughThePartOrigin) {
  const geometry::Pose T = scenes::nominalPose();
  const geometry::Pose Y = offsetPose(T, SweepAxis::Yaw, units::kPi / 2);
  EXPECT_TRUE(Y.translation().isApprox(T.translation()));
  EXPECT_TRUE((Y.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(offsetPose(T, SweepAxis::Z, 0.6).translation().z(), T.translation().z() + 0.6, 1e-12);
}

TEST(Sweep, BadSettingsAreRefused) {
  SweepSettings s;
  s.steps = 0;
  EXPECT_FALSE(runSweep(scene(), s).ok());
  SweepScene empty = scene();
  empty.sensors.clear();
  auto r = runSweep(empty, SweepSettings{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no sensor"), std::string::npos);
  EXPECT_EQ(sweepAxisFromString("yaw"), SweepAxis::Yaw);
  EXPECT_FALSE(sweepAxisFromString("roll").has_value());
}

}  // namespace
}  // namespace weldcell::perception
