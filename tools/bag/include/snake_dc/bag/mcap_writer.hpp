#pragma once
/// An MCAP writer, from the public specification (https://mcap.dev/spec, major version 0), with
/// what rosbag2's MCAP storage writes and readers rely on: Header (profile "ros2"), Schemas and
/// Channels before their first message inside the chunk, messages in zstd-compressed Chunks of
/// about chunk_size bytes, a Message Index per channel after each chunk, Data End, and the summary
/// section (Schemas, Channels, Statistics, Chunk Indexes) with Summary Offsets and the Footer, so a
/// reader finds everything without scanning (ros2 bag info, Foxglove, PlotJuggler, @mcap/core).
/// CRCs (CRC-32 as zlib computes it) on every chunk, the data section and the summary.
/// No DDS, no clock: times are what the caller gives. Not thread safe.

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace snake_dc::bag {

class McapWriter {
 public:
  struct Options {
    std::string profile = "ros2";  ///< Header profile (rosbag2's)
    std::string library = "snake_dc mcap_writer";
    std::size_t chunk_size = 1 << 20;  ///< uncompressed bytes before a chunk is closed
    int zstd_level = 3;                ///< ZSTD_compress level (rosbag2's default preset)
  };

  /// Creates `path` and writes magic and Header. Throws std::runtime_error naming the file.
  explicit McapWriter(const std::string& path, Options options);
  explicit McapWriter(const std::string& path) : McapWriter(path, Options{}) {}
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema ("sensor_msgs/msg/JointState", "ros2msg", definition text); returns its id (> 0).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// A channel of a schema ("/snake/joint_states", "cdr", metadata); returns its id.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);
  /// One message: times in ns, data as on the wire (CDR with its encapsulation header).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
             const std::vector<std::uint8_t>& data);
  /// Writes the last chunk, the summary and the footer, and closes the file (idempotent; the
  /// destructor calls it). Throws std::runtime_error when the file could not be written.
  void close();

  std::uint64_t message_count() const { return message_count_; }
  /// Messages written per channel id.
  const std::map<std::uint16_t, std::uint64_t>& channel_message_counts() const { return channel_counts_; }

 private:
  struct Schema {
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, compressed_size, uncompressed_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void flush_chunk();
  void emit(const std::vector<std::uint8_t>& bytes);  // to the file, counting the data section CRC

  std::string path_;
  Options options_;
  std::ofstream out_;
  bool closed_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<bool> schema_in_chunk_, channel_in_chunk_;  // written into the current chunk
  std::vector<std::uint8_t> chunk_;                       // uncompressed records of the open chunk
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>>
      chunk_index_;  // channel -> (time, offset)
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
};

}  // namespace snake_dc::bag
