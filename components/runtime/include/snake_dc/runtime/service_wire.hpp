#pragma once
/// The bytes of a ROS 2 service request or reply, as either rmw writes them.
///
/// rmw_fastrtps writes the plain CDR of the request and relates request and reply through the
/// sample identities in the RTPS inline QoS. rmw_cyclonedds puts its own header before the request
/// fields: {uint64 client id, int64 sequence number}, echoed at the head of the reply. Both use
/// the same topic and type names, so a service that answers both takes the bytes and decides per
/// sample (service.hpp); ServiceWireType is the DDS type that hands it those bytes.

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace snake_dc::runtime {

/// rmw_cyclonedds' cdds_request_header_t.
struct CycloneRequestHeader {
  std::uint64_t client_id = 0;  ///< the client's request writer instance handle
  std::int64_t sequence = 0;    ///< the client's request number
  bool operator==(const CycloneRequestHeader& o) const {
    return client_id == o.client_id && sequence == o.sequence;
  }
};

/// One serialized sample: encapsulation header and CDR body, as on the wire.
struct ServiceWireSample {
  std::vector<std::uint8_t> cdr;
};

/// CDR of `value` (with rmw_cyclonedds' header first when given), little endian XCDR1.
template <class T>
std::vector<std::uint8_t> encode_service_sample(const T& value,
                                                const std::optional<CycloneRequestHeader>& header) {
  const std::size_t size = 4 + (header ? 16 : 0) + T::getCdrSerializedSize(value) + 8;
  std::vector<std::uint8_t> bytes(size);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  if (header) cdr << header->client_id << header->sequence;
  value.serialize(cdr);
  bytes.resize(cdr.getSerializedDataLength());
  return bytes;
}

/// Reads `value` (after rmw_cyclonedds' header when `header` is given); false when the bytes do
/// not hold one.
template <class T>
bool decode_service_sample(const std::vector<std::uint8_t>& bytes, T& value,
                           CycloneRequestHeader* header) {
  if (bytes.size() < 4) return false;
  std::vector<std::uint8_t> copy(bytes);  // FastBuffer wants a mutable buffer
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(copy.data()), copy.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    if (header) cdr >> header->client_id >> header->sequence;
    value.deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  return true;
}

/// DDS type with the name of PubSubType's that takes and gives serialized samples unchanged.
template <class PubSubType>
class ServiceWireType : public eprosima::fastdds::dds::TopicDataType {
 public:
  using type = ServiceWireSample;

  ServiceWireType() {
    PubSubType typed;
    setName(typed.getName());
    m_typeSize = typed.m_typeSize + 16;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<ServiceWireSample*>(data)->cdr;
    if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = bytes[1] == 1 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto& bytes = static_cast<ServiceWireSample*>(data)->cdr;
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<ServiceWireSample*>(data)->cdr.size()); };
  }
  void* createData() override { return new ServiceWireSample(); }
  void deleteData(void* data) override { delete static_cast<ServiceWireSample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace snake_dc::runtime
