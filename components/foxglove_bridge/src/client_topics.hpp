#pragma once
/// The topics Foxglove clients may publish (client publish): the teleop inputs, each decoded
/// from the client's CDR as its type and published on the bridge's participant.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::foxglove {

/// A topic clients may publish: decodes a client's CDR as its type and publishes it.
struct ClientTopic {
  virtual ~ClientTopic() = default;
  /// False when `cdr` does not decode as the type (nothing is published).
  virtual bool publish(const std::vector<std::uint8_t>& cdr) = 0;
};

struct ClientTopicKind {
  std::string type;  ///< ROS type the client must name as schemaName
  std::unique_ptr<ClientTopic> (*make)(runtime::DdsParticipant&, const std::string&);
};

/// The teleop inputs (relative names: cmd_vel, gait, joy), as the controller subscribes them.
const std::map<std::string, ClientTopicKind>& client_topic_kinds();

}  // namespace snake_dc::foxglove
