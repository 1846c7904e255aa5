// The DDS module bus closing while its feedback handler runs and answers with a command, as the
// HAL's does: close() waits for the handler, so it must not hold what write() needs meanwhile.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <thread>

#include "../helpers/test_support.hpp"
#include "snake_dc/hal/dds_module_bus.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::fresh;
using snake_dc::test::wait_until;

// Under the old close() (the bus's lock held while the reader was deleted) this deadlocked every
// time, as the HAL's shutdown did now and then (HostileInput: 1 run in 32 of a loop beside the demo).
TEST(DdsModuleBus, ClosesWhileItsHandlerAnswersFeedbackWithACommand) {
  const std::string ns = "/" + fresh("bus_close");
  DdsParticipant participant(fresh("bus_close"));
  hal::DdsModuleBus bus(participant, ns + "/module_feedback", ns + "/module_commands");
  std::atomic<bool> in_handler{false}, closing{false}, wrote{false};
  std::string error;
  ASSERT_TRUE(bus.open(
      [&](const modules::FeedbackFrame&) {
        if (in_handler.exchange(true)) return;  // the first sample only
        wait_until([&] { return closing.load(); }, std::chrono::seconds(10));
        // close() has been called: give it the time to reach the reader's deletion (which waits
        // for this handler), then answer, as the HAL does.
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        bus.write(modules::CommandFrame{});
        wrote = true;
      },
      error))
      << error;

  // Feedback from another thread (in one process Fast DDS runs the handler in the writer's).
  DdsParticipant modules_side(fresh("bus_close_modules"));
  Publisher<snake_msgs::msg::ModuleFeedbackArrayPubSubType> feedback(
      modules_side, topic_to_dds(ns + "/module_feedback"), QosProfile::sensor_data());
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    snake_msgs::msg::ModuleFeedbackArray m;
    m.modules().resize(1);
    while (!stop && !in_handler) {
      feedback.publish(m);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the writer's pace, not a wait
    }
  });
  ASSERT_TRUE(wait_until([&] { return in_handler.load(); }, std::chrono::seconds(10)));

  closing = true;
  auto closed = std::async(std::launch::async, [&] { bus.close(); });
  if (closed.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    // Deadlocked: nothing can be joined or destroyed; end the process so the run goes on.
    std::fprintf(stderr, "DdsModuleBus::close() did not return within 10 s: deadlocked with its handler\n");
    std::_Exit(1);
  }
  EXPECT_TRUE(wrote);
  EXPECT_FALSE(bus.write(modules::CommandFrame{}));  // nothing is written after close()
  stop = true;
  writer.join();
}
