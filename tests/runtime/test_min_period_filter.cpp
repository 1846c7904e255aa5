// The min-period content filter (DDS's TIME_BASED_FILTER done by the writer): a reader through a
// min_period_topic gets one sample per period; the writer, in another process, held the rest back
// (its participant's count), and another reader of the same writer still gets every sample.
#include "snake_dc/runtime/min_period_filter.hpp"

#include <gtest/gtest.h>
#include <fastdds/dds/core/LoanableSequence.hpp>

#include <atomic>
#include <cstdio>

#include "../helpers/test_support.hpp"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/runtime/subscription.hpp"

using namespace snake_dc::runtime;
using snake_dc::test::built;
using snake_dc::test::ChildProcess;
using snake_dc::test::fresh;
using snake_dc::test::wait_until;
using Clock = rosgraph_msgs::msg::ClockPubSubType;

/// More samples than min_period_publisher sends (about 1000).
constexpr int kEverySample = 2000;

TEST(MinPeriodFilter, TheWriterPassesOneSamplePerPeriodToAFilteredReaderAndAllToAnother) {
  const std::string topic = "rt/" + fresh("min_period");
  DdsParticipant readers(fresh("filter_readers"));
  std::atomic<int> filtered{0}, all{0};
  // Reliable, so that every sample the writer passes arrives and the count below is exact: best
  // effort, a loaded host lost one now and then (refused 802 for sent - filtered 803, beside the
  // demo). The writer tells a reliable filtered reader of the samples it holds back by GAPs.
  Subscription<Clock> slow(readers, readers.min_period_topic(readers.topic<Clock>(topic), 100'000'000),
                           QosProfile{true, false, kEverySample}, [&](const auto&, const auto&) { ++filtered; });
  // Every sample, on a loaded host too: keep-last deep enough for the whole run (as the writer's),
  // not ROS's 10, which a reader or writer that fell behind under load overwrote (848 of 849).
  Subscription<Clock> fast(readers, topic, QosProfile{true, false, kEverySample},
                           [&](const auto&, const auto&) { ++all; });
  ChildProcess writer({built("min_period_publisher"), topic});
  ASSERT_EQ(writer.wait(std::chrono::milliseconds(60000)), 0) << writer.output();
  int sent = 0;
  unsigned long long refused = 0;
  ASSERT_EQ(std::sscanf(writer.output().c_str(), "sent %d refused %llu", &sent, &refused), 2) << writer.output();
  ASSERT_TRUE(wait_until([&] { return all.load() == sent; }, std::chrono::milliseconds(10000))) << all << "/" << sent;
  // Held back by the writer, not dropped here: the filtered reader gets exactly what the writer
  // did not hold back, and this participant's filter refused nothing.
  ASSERT_TRUE(
      wait_until([&] { return filtered.load() == sent - static_cast<int>(refused); }, std::chrono::milliseconds(10000)))
      << filtered << " of " << sent - static_cast<int>(refused) << " passed";
  EXPECT_EQ(readers.min_period_refused(), 0u);
  // 1.05 s at about 1 kHz: 11 periods of 100 ms begin in it (10 on a slow start).
  EXPECT_GE(filtered.load(), 10);
  EXPECT_LE(filtered.load(), 12);
}

TEST(MinPeriodFilter, TheFactoryRefusesOtherClassesAndBadExpressions) {
  MinPeriodFilterFactory factory;
  eprosima::fastdds::dds::IContentFilter* filter = nullptr;
  const eprosima::fastdds::dds::LoanableSequence<const char*> none;
  using RC = eprosima::fastrtps::types::ReturnCode_t;
  EXPECT_EQ(factory.create_content_filter("DDSSQL", "T", nullptr, "5", none, filter), RC::RETCODE_BAD_PARAMETER);
  for (const char* bad : {"", "x", "5ms", "0", "-3"})
    EXPECT_EQ(factory.create_content_filter(kMinPeriodFilterClass, "T", nullptr, bad, none, filter),
              RC::RETCODE_BAD_PARAMETER)
        << bad;
  EXPECT_EQ(filter, nullptr);
  EXPECT_EQ(factory.create_content_filter(kMinPeriodFilterClass, "T", nullptr, "1000", none, filter), RC::RETCODE_OK);
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(factory.delete_content_filter(kMinPeriodFilterClass, filter), RC::RETCODE_OK);
}
