#pragma once
/// DDS's TIME_BASED_FILTER (minimum separation), which Fast DDS 2.9 does not implement, as a Fast
/// DDS custom content filter: a sample passes to a reader when at least the period has gone by on
/// the evaluating side's steady clock since the last sample passed to that reader. Every
/// DdsParticipant registers the factory, so a writer of ours evaluates its readers' filters before
/// sending: a filtered-out sample costs the loop no send (docs/performance.md, "Where the loop's
/// time goes"); other vendors' writers send everything and the reader filters.

#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include <atomic>
#include <cstdint>
#include <string>

namespace snake_dc::runtime {

/// The filter class name, registered on every DdsParticipant.
inline constexpr const char* kMinPeriodFilterClass = "SNAKE_DC_MIN_PERIOD";

/// The filter expression for a minimum period of `period_ns` ns: its decimal digits.
std::string min_period_expression(std::int64_t period_ns);

class MinPeriodFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression, const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
  /// Samples the filters made here refused (on a writer's side: sends saved).
  std::uint64_t refused() const { return refused_.load(); }

 private:
  std::atomic<std::uint64_t> refused_{0};
};

}  // namespace snake_dc::runtime
