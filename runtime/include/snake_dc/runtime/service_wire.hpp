#pragma once
/// The bytes of a ROS 2 service request or reply, as either rmw writes them.
///
/// rmw_fastrtps writes the plain CDR of the request and relates request and reply through the
/// sample identities in the RTPS inline QoS. rmw_cyclonedds puts its own header before the request
/// fields: {uint64 client id, int64 sequence number}, echoed at the head of the reply. Both use
/// the same topic and type names, so a service that answers both takes the bytes and decides per
/// sample (service.hpp), through SerializedType (serialized_type.hpp).

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace snake_dc::runtime {

/// rmw_cyclonedds' cdds_request_header_t.
struct CycloneRequestHeader {
  std::uint64_t client_id = 0;  ///< the client's request writer instance handle
  std::int64_t sequence = 0;    ///< the client's request number
  bool operator==(const CycloneRequestHeader& o) const { return client_id == o.client_id && sequence == o.sequence; }
};

/// CDR of `value` (with rmw_cyclonedds' header first when given), little endian XCDR1.
template <class T>
std::vector<std::uint8_t> encode_cdr(const T& value, const std::optional<CycloneRequestHeader>& header) {
  const std::size_t size = 4 + (header ? 16 : 0) + T::getCdrSerializedSize(value) + 8;
  std::vector<std::uint8_t> bytes(size);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  if (header) cdr << header->client_id << header->sequence;
  value.serialize(cdr);
  bytes.resize(cdr.getSerializedDataLength());
  return bytes;
}

/// Reads `value` (after rmw_cyclonedds' header when `header` is given); false when the bytes do
/// not hold one.
template <class T>
bool decode_cdr(const std::vector<std::uint8_t>& bytes, T& value, CycloneRequestHeader* header) {
  if (bytes.size() < 4) return false;
  std::vector<std::uint8_t> copy(bytes);  // FastBuffer wants a mutable buffer
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(copy.data()), copy.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    if (header) cdr >> header->client_id >> header->sequence;
    value.deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  return true;
}

}  // namespace snake_dc::runtime
