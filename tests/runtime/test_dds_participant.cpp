// DdsParticipant's topic registry: one topic, one type; one type name, raw CDR or generated, not
// both on one participant (a raw reader on a topic first made typed would be handed samples
// decoded as the typed message: the Foxglove bridge read a freed /clock as a 2^60-byte string).
#include "snake_dc/runtime/dds_participant.hpp"

#include <gtest/gtest.h>

#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/runtime/serialized_type.hpp"
#include "std_msgs/msg/StringPubSubTypes.h"

using namespace snake_dc::runtime;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(DdsParticipant, ATopicIsEitherRawOrTypedAndKeepsItsType) {
  DdsParticipant p("registry_probe");
  auto* typed = p.topic<rosgraph_msgs::msg::ClockPubSubType>("rt/clock");
  EXPECT_EQ(p.topic<rosgraph_msgs::msg::ClockPubSubType>("rt/clock"), typed);  // made once
  const auto raw_clock = [] { return new SerializedType("rosgraph_msgs::msg::dds_::Clock_", 16); };
  EXPECT_EQ(error_of([&] { p.topic("rt/clock", raw_clock); }),
            "DDS type rosgraph_msgs::msg::dds_::Clock_ on rt/clock is registered on participant registry_probe "
            "as the generated type: raw and typed endpoints of one type need two participants");
  EXPECT_EQ(error_of([&] { p.topic("rt/other_clock", raw_clock); }),
            "DDS type rosgraph_msgs::msg::dds_::Clock_ on rt/other_clock is registered on participant registry_probe "
            "as the generated type: raw and typed endpoints of one type need two participants");
  EXPECT_EQ(error_of([&] { p.topic<std_msgs::msg::StringPubSubType>("rt/clock"); }),
            "DDS topic rt/clock has type rosgraph_msgs::msg::dds_::Clock_, not std_msgs::msg::dds_::String_");
  // Raw on a participant of its own is fine, and raw stays raw there.
  DdsParticipant q("registry_probe_raw");
  auto* raw = q.topic("rt/clock", raw_clock);
  EXPECT_EQ(q.topic("rt/clock", raw_clock), raw);
  EXPECT_EQ(error_of([&] { q.topic<rosgraph_msgs::msg::ClockPubSubType>("rt/clock"); }),
            "DDS type rosgraph_msgs::msg::dds_::Clock_ on rt/clock is registered on participant registry_probe_raw "
            "as raw CDR: raw and typed endpoints of one type need two participants");
}
