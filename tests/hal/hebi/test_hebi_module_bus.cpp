// The HEBI bus on HEBI's own imitation group (libhebi's stand-in for real modules: what is
// commanded comes back as feedback), through the vendor's library, not a mock of it.
#include <gtest/gtest.h>

#include <hebi.h>

#include <atomic>
#include <cmath>
#include <mutex>

#include "../../helpers/test_support.hpp"
#include "snake_dc/hal/hebi_module_bus.hpp"

using namespace snake_dc;
using snake_dc::test::wait_until;

namespace {

hal::HebiBusSettings imitation() {
  hal::HebiBusSettings s;
  s.imitation = true;
  return s;
}

std::vector<std::uint16_t> ids(std::size_t n) {  // the calibration's ids in body order: not the group index
  std::vector<std::uint16_t> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<std::uint16_t>(100 + 3 * i));
  return v;
}

struct Received {
  std::mutex mutex;
  std::vector<modules::FeedbackFrame> frames;
  hal::ModuleBus::FeedbackHandler handler() {
    return [this](const modules::FeedbackFrame& f) {
      std::lock_guard<std::mutex> lock(mutex);
      frames.push_back(f);
    };
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mutex);
    return frames.size();
  }
  modules::FeedbackFrame last() {
    std::lock_guard<std::mutex> lock(mutex);
    return frames.back();
  }
};

modules::CommandFrame position_frame(const std::vector<std::uint16_t>& order, double base) {
  modules::CommandFrame f;
  for (std::size_t i = 0; i < order.size(); ++i) {
    modules::RawCommand c;
    c.id = order[order.size() - 1 - i];  // any order: the bus places each by its id
    c.mode = modules::ModuleMode::kPosition;
    c.position = base + 0.1 * static_cast<double>(order.size() - 1 - i);
    c.velocity = 0.25;
    c.torque_limit = 7.0;
    f.modules.push_back(c);
  }
  return f;
}

}  // namespace

TEST(HebiModuleBus, ImitationGroupEchoesPositionsInModuleOrderAndReadsBackItsRates) {
  const auto order = ids(16);
  hal::HebiModuleBus bus(imitation(), order);
  Received got;
  std::string error;
  ASSERT_TRUE(bus.open(got.handler(), error)) << error;
  EXPECT_DOUBLE_EQ(bus.feedback_frequency(), 200.0);
  EXPECT_DOUBLE_EQ(bus.command_lifetime(), 0.25);
  ASSERT_TRUE(wait_until([&] { return got.count() > 5; }));
  // Before any command: the ids in body order, sequence counting up, unreported fields marked.
  auto f = got.last();
  ASSERT_EQ(f.modules.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(f.modules[i].id, order[i]);
  EXPECT_TRUE(f.modules[0].has(modules::kFieldOutputAngle | modules::kFieldImuGyro | modules::kFieldImuAccelerometer));
  EXPECT_FALSE(f.modules[0].has(modules::kFieldImuOrientation));  // the imitation group sends none
  const auto seq = f.sequence;
  // Commanded positions (wrapping past 2 pi: HEBI's high-resolution angle) come back on the next feedback.
  const auto command = position_frame(order, 6.2);
  ASSERT_TRUE(bus.write(command));
  const std::size_t sent_at = got.count();
  ASSERT_TRUE(wait_until([&] { return got.count() >= sent_at + 2; }));
  f = got.last();
  EXPECT_GT(f.sequence, seq);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_NEAR(f.modules[i].output_angle, 6.2 + 0.1 * static_cast<double>(i), 1e-5) << "module " << i;
    EXPECT_TRUE(f.modules[i].has(modules::kFieldVelocity));
    EXPECT_NEAR(f.modules[i].velocity, 0.25, 1e-6);
    EXPECT_FALSE(f.modules[i].has(modules::kFieldEffort));  // effort was not commanded, so none is echoed
  }
  const auto [low, high] = bus.effort_limits(5);
  EXPECT_DOUBLE_EQ(low, -7.0);
  EXPECT_DOUBLE_EQ(high, 7.0);
  const auto described = bus.describe();
  EXPECT_EQ(described.at(1), (std::pair<std::string, std::string>{"hebi_library", "2.0.0"}));
  bus.close();
  EXPECT_FALSE(bus.write(command));  // nothing is written after close()
}

TEST(HebiModuleBus, FeedbackComesAtTheGroupsRate) {
  auto settings = imitation();
  settings.feedback_frequency = 100.0;
  hal::HebiModuleBus bus(settings, ids(16));
  Received got;
  std::string error;
  ASSERT_TRUE(bus.open(got.handler(), error)) << error;
  ASSERT_TRUE(wait_until([&] { return got.count() >= 2; }));
  const auto first = got.last();
  ASSERT_TRUE(wait_until([&] { return got.count() >= 52; }));
  const auto later = got.last();
  // 50 frames at 100 Hz: 0.5 s of stamps (HEBI's thread keeps its period within a few per cent).
  const double span = static_cast<double>(later.stamp_ns - first.stamp_ns) * 1e-9;
  EXPECT_NEAR(span / static_cast<double>(later.sequence - first.sequence), 0.01, 0.002);
}

TEST(HebiModuleBus, HoldAndLimpAsHebiTakesThem) {
  const auto order = ids(2);
  hal::HebiModuleBus bus(imitation(), order);
  Received got;
  std::string error;
  ASSERT_TRUE(bus.open(got.handler(), error)) << error;
  modules::CommandFrame hold;
  for (auto id : order) hold.modules.push_back({id, modules::ModuleMode::kHold, 0.7, 0.3, 5.0});
  ASSERT_TRUE(bus.write(hold));
  std::size_t n = got.count();
  ASSERT_TRUE(wait_until([&] { return got.count() >= n + 2; }));
  auto f = got.last();
  EXPECT_NEAR(f.modules[1].output_angle, 0.7, 1e-6);
  EXPECT_FALSE(f.modules[1].has(modules::kFieldVelocity));  // hold sends the angle only
  modules::CommandFrame limp = hold;
  for (auto& c : limp.modules) c.mode = modules::ModuleMode::kLimp;
  ASSERT_TRUE(bus.write(limp));
  n = got.count();
  ASSERT_TRUE(wait_until([&] { return got.count() >= n + 2; }));
  f = got.last();
  // Limp is NaN set points; the imitation group echoes them, so its angle is NaN (refused by the
  // HAL: the imitation group is for hold and position) and its velocity is no reading.
  EXPECT_TRUE(std::isnan(f.modules[0].output_angle));
  EXPECT_FALSE(f.modules[0].has(modules::kFieldVelocity));
  EXPECT_DOUBLE_EQ(bus.effort_limits(0).second, 5.0);
}

TEST(HebiModuleBus, OpenRefusesWhatHebiDoesNotTakeNamingTheKey) {
  {
    hal::HebiBusSettings s;  // a lookup with names that do not fit the calibration
    s.names = {"SA022", "SA043", "SA022"};
    hal::HebiModuleBus bus(s, ids(3));
    std::string error;
    EXPECT_FALSE(bus.open([](const modules::FeedbackFrame&) {}, error));
    EXPECT_EQ(error, "hebi.names lists 'SA022' twice");
  }
  {
    hal::HebiBusSettings s;
    s.names = {"SA022", "SA043"};
    hal::HebiModuleBus bus(s, ids(3));
    std::string error;
    EXPECT_FALSE(bus.open([](const modules::FeedbackFrame&) {}, error));
    EXPECT_EQ(error, "hebi.names lists 2 modules, the calibration 3");
  }
  {
    auto s = imitation();
    s.feedback_frequency = 1e6;  // beyond what libhebi runs a group at (the HAL's table stops it earlier)
    hal::HebiModuleBus bus(s, ids(2));
    std::string error;
    EXPECT_FALSE(bus.open([](const modules::FeedbackFrame&) {}, error));
    EXPECT_EQ(error, "hebi.feedback_frequency: HEBI did not take 1000000.000000 Hz");
  }
}

TEST(HebiModuleBus, OnlyMajorVersionTwoIsTaken) {
  EXPECT_EQ(hal::hebi_version_problem(2, 0, 0), "");
  EXPECT_EQ(hal::hebi_version_problem(2, 23, 1), "");
  EXPECT_EQ(hal::hebi_version_problem(1, 8, 0),
            "HEBI's C API 1.8.0 is loaded; the HEBI bus needs major version 2 (libhebi.so.2)");
  EXPECT_EQ(hal::hebi_version_problem(3, 0, 0),
            "HEBI's C API 3.0.0 is loaded; the HEBI bus needs major version 2 (libhebi.so.2)");
  std::int32_t major = 0, minor = 0, revision = 0;  // and the library this test runs on
  hebiGetLibraryVersion(&major, &minor, &revision);
  EXPECT_EQ(hal::hebi_library_version(),
            std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(revision));
}
