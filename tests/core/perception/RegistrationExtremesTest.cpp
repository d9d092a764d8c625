// The sweep's extremes (paper Fig. 4 range and beyond), no initial guess: slow label.
#include <gtest/gtest.h>

#include "PerceptionTestScenes.hpp"
#include "common/Units.hpp"
#include "perception/Registration.hpp"
#include "perception/Sweep.hpp"

namespace weldcell::perception {
namespace {

struct Extreme {
  const char* name;
  SweepAxis axis;
  double offset;
};

class GlobalExtremes : public ::testing::TestWithParam<Extreme> {};

TEST_P(GlobalExtremes, RecoverThePoseTo2mmAndHalfADegree) {
  const geometry::Pose truth = offsetPose(scenes::nominalPose(), GetParam().axis, GetParam().offset);
  const auto clouds = scenes::capture(truth, 99);
  RegistrationSettings s;
  s.method = RegistrationMethod::GlobalIcp;
  s.crop = scenes::benchCrop();
  s.initialGuess = scenes::nominalPose();  // the virtual pose: ignored by the global stage
  auto r = registerModel(scenes::jointModelCloud(), clouds, s);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->converged) << r->message;
  const auto e = geometry::poseError(r->T_scene_model, truth);
  EXPECT_LT(e.translation, 0.002);
  EXPECT_LT(e.rotation, units::degToRad(0.5));
}

INSTANTIATE_TEST_SUITE_P(Sweep, GlobalExtremes,
                         ::testing::Values(Extreme{"x600mm", SweepAxis::X, 0.6}, Extreme{"xMinus600mm", SweepAxis::X, -0.6},
                                           Extreme{"y600mm", SweepAxis::Y, 0.6}, Extreme{"z600mm", SweepAxis::Z, 0.6},
                                           Extreme{"yaw18deg", SweepAxis::Yaw, units::degToRad(18.0)},
                                           Extreme{"y1m", SweepAxis::Y, -1.0},
                                           Extreme{"yaw180deg", SweepAxis::Yaw, units::kPi}),
                         [](const ::testing::TestParamInfo<Extreme>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace weldcell::perception
