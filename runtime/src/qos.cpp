#include "snake_dc/runtime/qos.hpp"

namespace snake_dc::runtime {

namespace dds = eprosima::fastdds::dds;

namespace {

// What writers and readers share: reliability, durability, keep-last depth, no data sharing.
template <class Qos>
Qos common_qos(Qos qos, const QosProfile& profile) {
  qos.reliability().kind = profile.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = profile.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = profile.depth;
  qos.data_sharing().off();
  return qos;
}

}  // namespace

dds::DataWriterQos writer_qos(const QosProfile& profile) {
  dds::DataWriterQos qos = common_qos(dds::DATAWRITER_QOS_DEFAULT, profile);
  // Synchronous publication: lowest latency on loopback, no extra thread per writer.
  qos.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  return qos;
}

dds::DataReaderQos reader_qos(const QosProfile& profile) { return common_qos(dds::DATAREADER_QOS_DEFAULT, profile); }

}  // namespace snake_dc::runtime
