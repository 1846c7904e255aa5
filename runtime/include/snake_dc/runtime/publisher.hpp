#pragma once
/// Typed DDS publisher of one ROS topic.

#include <chrono>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <stdexcept>
#include <string>

#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/qos.hpp"
#include "snake_dc/runtime/ros_names.hpp"

namespace snake_dc::runtime {

/// Publishes messages of PubSubType::type on DDS topic `dds_topic` ("rt/..." for ROS topics).
template <class PubSubType>
class Publisher {
 public:
  using Message = typename PubSubType::type;

  Publisher(DdsParticipant& participant, const std::string& dds_topic, const QosProfile& qos)
      : Publisher(participant, participant.topic<PubSubType>(dds_topic), qos) {}
  /// On a topic already made (participant.topic(name, factory): a type named at run time).
  Publisher(DdsParticipant& participant, eprosima::fastdds::dds::Topic* topic, const QosProfile& qos)
      : participant_(participant), topic_name_(topic->get_name()) {
    const std::string& dds_topic = topic_name_;
    publisher_ = participant.get()->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
    writer_ = publisher_ ? publisher_->create_datawriter(topic, writer_qos(qos)) : nullptr;
    if (writer_ == nullptr) throw std::runtime_error("cannot create DDS writer on " + dds_topic);
    participant_.add_endpoint(writer_->guid(), true);
  }
  ~Publisher() {
    participant_.remove_endpoint(writer_->guid());
    publisher_->delete_datawriter(writer_);
    participant_.get()->delete_publisher(publisher_);
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  /// Sends one sample; false when Fast DDS refused it.
  bool publish(const Message& message) { return writer_->write(const_cast<Message*>(&message)); }
  /// Sends one sample with write parameters (sample identities for request/reply).
  bool publish(const Message& message, eprosima::fastrtps::rtps::WriteParams& params) {
    return writer_->write(const_cast<Message*>(&message), params);
  }
  /// Waits until every matched reliable reader has acknowledged every sample written, at most
  /// `timeout` (rclcpp's wait_for_all_acked); false on timeout. Before a writer's process ends.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    const auto ns = timeout.count();
    const eprosima::fastrtps::Duration_t max_wait(static_cast<std::int32_t>(ns / 1'000'000'000),
                                                  static_cast<std::uint32_t>(ns % 1'000'000'000));
    return writer_->wait_for_acknowledgments(max_wait) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  /// Number of matched readers.
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  const std::string& topic_name() const { return topic_name_; }
  eprosima::fastrtps::rtps::GUID_t guid() const { return writer_->guid(); }

 private:
  DdsParticipant& participant_;
  std::string topic_name_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace snake_dc::runtime
