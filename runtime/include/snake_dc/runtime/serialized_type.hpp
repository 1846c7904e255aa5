#pragma once
/// A DDS type that gives and takes samples as their serialized bytes (encapsulation header and
/// CDR body, as on the wire), under any type name: what a service answering two wire formats
/// (service.hpp), a recorder that stores what it receives (MCAP) and a replay need.

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace snake_dc::runtime {

/// One serialized sample.
struct SerializedSample {
  std::vector<std::uint8_t> cdr;
};

class SerializedType : public eprosima::fastdds::dds::TopicDataType {
 public:
  using type = SerializedSample;

  /// `name`: the DDS type name ("sensor_msgs::msg::dds_::JointState_"); `size_hint`: bytes a
  /// sample usually takes (Fast DDS sizes its first buffers by it; larger samples still go).
  SerializedType(const std::string& name, std::uint32_t size_hint) {
    setName(name.c_str());
    m_typeSize = size_hint + 4;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<SerializedSample*>(data)->cdr;
    if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = bytes[1] == 1 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<SerializedSample*>(data)->cdr.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<SerializedSample*>(data)->cdr.size()); };
  }
  void* createData() override { return new SerializedSample(); }
  void deleteData(void* data) override { delete static_cast<SerializedSample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

/// SerializedType under the name of a generated PubSubType (what Publisher/Subscription take).
template <class PubSubType>
class SerializedTypeOf : public SerializedType {
 public:
  SerializedTypeOf() : SerializedType(PubSubType().getName(), PubSubType().m_typeSize + 16) {}
};

}  // namespace snake_dc::runtime
