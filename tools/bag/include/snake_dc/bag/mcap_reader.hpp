#pragma once
/// Reads an MCAP file the way a linear reader does (https://mcap.dev/spec): schemas, channels and
/// messages in file order, chunks decompressed (zstd or none) and their CRCs checked. For replay
/// (`snakectl bag play`) and tests; the independent check of the writer is npm's @mcap/core.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace snake_dc::bag {

struct McapSchema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};
struct McapChannel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};
struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;  ///< ns
  std::vector<std::uint8_t> data;
};

/// What a file holds, read whole.
struct McapContents {
  std::string profile, library;
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
  std::vector<McapMessage> messages;  ///< in file order
};

/// Reads `path`. Throws std::runtime_error naming the file and the offset of what is wrong.
McapContents read_mcap(const std::string& path);

}  // namespace snake_dc::bag
