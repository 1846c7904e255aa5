#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "snake_dc/controller/controller_params.hpp"

using namespace snake_dc::controller;

TEST(ControllerParams, DefaultsAreThePapersAndValid) {
  const ControllerParams p;
  EXPECT_EQ(p.module_count, 16);
  EXPECT_DOUBLE_EQ(p.lateral.gait.amplitude, M_PI / 5.0);
  EXPECT_TRUE(p.planar);
  EXPECT_EQ(p.strategy, Strategy::kDynamicalSystem);
  EXPECT_TRUE(validate(p).empty());
  EXPECT_DOUBLE_EQ(threshold_upper(p.lateral), 2.0 * M_PI / 5.0);
  EXPECT_DOUBLE_EQ(threshold_lower(p.lateral), -2.0 * M_PI / 5.0);
}

TEST(ControllerParams, ZeroAmplitudePlaneUsesAbsoluteThreshold) {
  PlaneParams dorsal;
  dorsal.gait.amplitude = 0.0;
  dorsal.zero_amplitude_threshold = 0.7;
  EXPECT_DOUBLE_EQ(threshold_upper(dorsal), 0.7);
  EXPECT_DOUBLE_EQ(threshold_lower(dorsal), -0.7);
  dorsal.threshold_upper = 1.5;
  EXPECT_DOUBLE_EQ(threshold_upper(dorsal), 1.5);
}

struct BadCase {
  std::string name;
  std::function<void(ControllerParams&)> mutate;
  std::string parameter;
  std::string message_part;
};

class InvalidParams : public ::testing::TestWithParam<BadCase> {};

TEST_P(InvalidParams, EachViolationNamesItsParameter) {
  ControllerParams p;
  p.planar = false;
  GetParam().mutate(p);
  const auto errors = validate(p);
  ASSERT_EQ(errors.size(), 1u) << GetParam().name;
  EXPECT_EQ(errors[0].parameter, GetParam().parameter);
  EXPECT_NE(errors[0].message.find(GetParam().message_part), std::string::npos) << errors[0].message;
}

INSTANTIATE_TEST_SUITE_P(
    Bounds, InvalidParams,
    ::testing::Values(
        BadCase{"modules", [](auto& p) { p.module_count = 1; }, "module_count",
                "expected an integer in [2, 256], got 1"},
        BadCase{"mass", [](auto& p) { p.lateral.mass = -1; }, "lateral.mass", "> 0, got -1"},
        BadCase{"damping", [](auto& p) { p.dorsal.damping = 0; }, "dorsal.damping", "> 0, got 0"},
        BadCase{"stiffness", [](auto& p) { p.lateral.stiffness = NAN; }, "lateral.stiffness",
                "finite number > 0, got nan"},
        BadCase{"eta", [](auto& p) { p.lateral.gait.spatial_frequency = 0; }, "lateral.spatial_frequency", "> 0"},
        BadCase{"eta too many windows", [](auto& p) { p.lateral.gait.spatial_frequency = 100; },
                "lateral.spatial_frequency", "windows alive"},
        BadCase{"omega", [](auto& p) { p.lateral.gait.temporal_frequency = INFINITY; }, "lateral.temporal_frequency",
                "finite"},
        BadCase{"slope", [](auto& p) { p.window_slope = 0; }, "window_slope", "in (0, 200]"},
        BadCase{"slope too steep", [](auto& p) { p.window_slope = 500; }, "window_slope", "got 500"},
        BadCase{"margin", [](auto& p) { p.window_margin = -0.1; }, "window_margin", ">= 0"},
        BadCase{"period", [](auto& p) { p.control_period = 0; }, "control_period", "> 0"},
        BadCase{"transition rate", [](auto& p) { p.transition_rate = 2e6; }, "transition_rate",
                "expected a number in [0.01, 1e+06] (rad/s), got 2e+06"},
        BadCase{"transition rate nan", [](auto& p) { p.transition_rate = NAN; }, "transition_rate", "got nan"},
        BadCase{"deadband", [](auto& p) { p.lateral.torque_deadband = -1; }, "lateral.torque_deadband", ">= 0"},
        BadCase{"amplitude order", [](auto& p) { p.lateral.amplitude_min = 2; }, "lateral.amplitude_min",
                "amplitude_min < amplitude_max"},
        BadCase{"A0 in range", [](auto& p) { p.lateral.gait.amplitude = 2.0; }, "lateral.amplitude",
                "[amplitude_min, amplitude_max]"},
        BadCase{"threshold upper", [](auto& p) { p.lateral.threshold_upper = -1.0; }, "lateral.threshold_upper", "> 0"},
        BadCase{"threshold lower", [](auto& p) { p.dorsal.threshold_lower = 0.5; }, "dorsal.threshold_lower", "< 0"},
        BadCase{"threshold scale", [](auto& p) { p.dorsal.threshold_scale = 0; }, "dorsal.threshold_scale", "> 0"},
        BadCase{"unstable", [](auto& p) { p.lateral.mass = 0.001; }, "lateral.mass", "unstable"},
        BadCase{"no regions", [](auto& p) { p.region_count = 0; }, "region_count",
                "expected an integer in [1, 8], got 0"},
        BadCase{"regions without joints",
                [](auto& p) {
                  p.module_count = 6;
                  p.region_count = 4;
                },
                "region_count",
                "expected at most module_count / 2 = 3 (a joint of each plane in every region), got 4"}),
    [](const ::testing::TestParamInfo<BadCase>& case_info) {
      std::string n = case_info.param.name;
      for (auto& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(ControllerParams, PlanarModeIgnoresDorsal) {
  ControllerParams p;
  p.dorsal.stiffness = -1.0;
  EXPECT_TRUE(validate(p).empty());
  p.planar = false;
  EXPECT_EQ(validate(p).size(), 1u);
}
