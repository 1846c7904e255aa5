#pragma once
/// Typed DDS subscription of one ROS topic; the callback runs on a Fast DDS listener thread.

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/qos.hpp"
#include "snake_dc/runtime/thread_handover.hpp"

namespace snake_dc::runtime {

template <class PubSubType>
class Subscription : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Message = typename PubSubType::type;
  using Callback = std::function<void(const Message&, const eprosima::fastdds::dds::SampleInfo&)>;

  /// Calls `callback` for every valid sample, in arrival order, from the DDS listener thread.
  Subscription(DdsParticipant& participant, const std::string& dds_topic, const QosProfile& qos, Callback callback)
      : Subscription(participant, participant.topic<PubSubType>(dds_topic), qos, std::move(callback)) {}
  /// On a topic already made (participant.topic(name, factory): a type named at run time), or a
  /// filtered one (participant.min_period_topic).
  Subscription(DdsParticipant& participant, eprosima::fastdds::dds::TopicDescription* topic, const QosProfile& qos,
               Callback callback)
      : participant_(participant), callback_(std::move(callback)) {
    const std::string dds_topic = topic->get_name();
    handed_over(this);  // to Fast DDS's listener thread, by the reader made below
    subscriber_ = participant.get()->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
    reader_ = subscriber_ ? subscriber_->create_datareader(topic, reader_qos(qos), this) : nullptr;
    if (reader_ == nullptr) throw std::runtime_error("cannot create DDS reader on " + dds_topic);
    participant_.add_endpoint(reader_->guid(), false);
  }
  ~Subscription() override {
    participant_.remove_endpoint(reader_->guid());
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
    participant_.get()->delete_subscriber(subscriber_);
    taken_over(this);  // after the last callback (Fast DDS ends them before the reader goes)
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  /// Number of matched writers.
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }
  eprosima::fastrtps::rtps::GUID_t guid() const { return reader_->guid(); }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    taken_over(this);
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && callback_) callback_(sample_, info);
    }
    handed_over(this);  // what the callback did, to whoever destroys this after it
  }

  DdsParticipant& participant_;
  Callback callback_;
  Message sample_;  // reused: sequences keep their capacity between samples
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace snake_dc::runtime
