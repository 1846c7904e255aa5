#include "snake_dc/bag/mcap_writer.hpp"

#include <zlib.h>
#include <zstd.h>

#include <stdexcept>

#include "mcap_records.hpp"

namespace snake_dc::bag {

using namespace mcap;

namespace {
std::uint32_t crc(std::uint32_t running, const std::vector<std::uint8_t>& bytes) {
  return static_cast<std::uint32_t>(::crc32(running, bytes.data(), static_cast<uInt>(bytes.size())));
}
}  // namespace

McapWriter::McapWriter(const std::string& path, Options options)
    : path_(path), options_(std::move(options)), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write MCAP file '" + path + "'");
  emit(std::vector<std::uint8_t>(kMagic, kMagic + 8));
  Bytes header;
  header.str(options_.profile).str(options_.library);
  emit(record(kHeader, header));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception&) {
  }
}

void McapWriter::emit(const std::vector<std::uint8_t>& bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc(data_crc_, bytes);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  schemas_.push_back({name, encoding, data});
  schema_in_chunk_.push_back(false);
  return static_cast<std::uint16_t>(schemas_.size());  // ids start at 1: 0 means "no schema"
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema_id == 0 || schema_id > schemas_.size())
    throw std::invalid_argument("no schema " + std::to_string(schema_id));
  channels_.push_back({schema_id, topic, message_encoding, metadata});
  channel_in_chunk_.push_back(false);
  return static_cast<std::uint16_t>(channels_.size());  // ids start at 1, as other writers' do
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                       std::uint64_t publish_time, const std::vector<std::uint8_t>& data) {
  if (closed_) throw std::logic_error("MCAP file '" + path_ + "' is closed");
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument("no channel " + std::to_string(channel_id));
  auto append = [&](const std::vector<std::uint8_t>& r) { chunk_.insert(chunk_.end(), r.begin(), r.end()); };
  const Channel& c = channels_[channel_id - 1];
  // A chunk holds the schema and channel records its messages need (readers of one chunk need them).
  if (!schema_in_chunk_[c.schema_id - 1]) {
    const Schema& s = schemas_[c.schema_id - 1];
    Bytes r;
    r.u16(c.schema_id).str(s.name).str(s.encoding).str(s.data);
    append(record(kSchema, r));
    schema_in_chunk_[c.schema_id - 1] = true;
  }
  if (!channel_in_chunk_[channel_id - 1]) {
    Bytes r;
    r.u16(channel_id).u16(c.schema_id).str(c.topic).str(c.message_encoding).map(c.metadata);
    append(record(kChannel, r));
    channel_in_chunk_[channel_id - 1] = true;
  }
  if (chunk_index_.empty()) {
    chunk_start_ = chunk_end_ = log_time;
  } else {
    chunk_start_ = std::min(chunk_start_, log_time);
    chunk_end_ = std::max(chunk_end_, log_time);
  }
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  Bytes r;
  r.u16(channel_id).u32(sequence).u64(log_time).u64(publish_time).raw(data.data(), data.size());
  append(record(kMessage, r));
  if (message_count_ == 0 || log_time < start_time_) start_time_ = log_time;
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_index_.empty()) {
    chunk_.clear();
    return;
  }
  std::vector<std::uint8_t> compressed(ZSTD_compressBound(chunk_.size()));
  const std::size_t n =
      ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), options_.zstd_level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  compressed.resize(n);
  Bytes content;
  content.u64(chunk_start_).u64(chunk_end_).u64(chunk_.size()).u32(crc(0, chunk_)).str("zstd").u64(compressed.size());
  content.raw(compressed.data(), compressed.size());
  ChunkIndex index{chunk_start_, chunk_end_, offset_, 0, 0, compressed.size(), chunk_.size(), {}};
  const auto chunk_record = record(kChunk, content);
  emit(chunk_record);
  index.length = chunk_record.size();
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Bytes r;
    r.u16(channel).u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) r.u64(time).u64(at);
    index.index_offsets[channel] = offset_;
    emit(record(kMessageIndex, r));
  }
  index.index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
  chunk_end_ = 0;
  std::fill(schema_in_chunk_.begin(), schema_in_chunk_.end(), false);
  std::fill(channel_in_chunk_.begin(), channel_in_chunk_.end(), false);
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  Bytes data_end;
  data_end.u32(data_crc_);
  emit(record(kDataEnd, data_end));

  // Summary: one group per record type, each group's extent in a Summary Offset.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  auto put = [&](const std::vector<std::uint8_t>& bytes) {
    summary_crc = crc(summary_crc, bytes);
    out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    offset_ += bytes.size();
  };
  std::vector<std::tuple<Op, std::uint64_t, std::uint64_t>> groups;
  auto group = [&](Op op, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& r : records) put(r);
    groups.emplace_back(op, start, offset_ - start);
  };
  std::vector<std::vector<std::uint8_t>> records;
  for (std::size_t i = 0; i < schemas_.size(); ++i) {
    Bytes r;
    r.u16(static_cast<std::uint16_t>(i + 1)).str(schemas_[i].name).str(schemas_[i].encoding).str(schemas_[i].data);
    records.push_back(record(kSchema, r));
  }
  group(kSchema, records);
  records.clear();
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    Bytes r;
    r.u16(static_cast<std::uint16_t>(i + 1)).u16(c.schema_id).str(c.topic).str(c.message_encoding).map(c.metadata);
    records.push_back(record(kChannel, r));
  }
  group(kChannel, records);
  Bytes stats;
  stats.u64(message_count_)
      .u16(static_cast<std::uint16_t>(schemas_.size()))
      .u32(static_cast<std::uint32_t>(channels_.size()));
  stats.u32(0).u32(0).u32(static_cast<std::uint32_t>(chunk_indexes_.size())).u64(start_time_).u64(end_time_);
  stats.u32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [channel, count] : channel_counts_) stats.u16(channel).u64(count);
  group(kStatistics, {record(kStatistics, stats)});
  records.clear();
  for (const auto& c : chunk_indexes_) {
    Bytes r;
    r.u64(c.start_time).u64(c.end_time).u64(c.offset).u64(c.length);
    r.u32(static_cast<std::uint32_t>(c.index_offsets.size() * 10));
    for (const auto& [channel, at] : c.index_offsets) r.u16(channel).u64(at);
    r.u64(c.index_length).str("zstd").u64(c.compressed_size).u64(c.uncompressed_size);
    records.push_back(record(kChunkIndex, r));
  }
  group(kChunkIndex, records);
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& [op, start, length] : groups) {
    Bytes r;
    r.u8(op).u64(start).u64(length);
    put(record(kSummaryOffset, r));
  }
  // Footer: the CRC covers the summary sections and the footer up to its own crc field.
  Bytes footer_head;
  footer_head.u8(kFooter).u64(8 + 8 + 4).u64(summary_start).u64(summary_offset_start);
  summary_crc = crc(summary_crc, footer_head.b);
  footer_head.u32(summary_crc);
  out_.write(reinterpret_cast<const char*>(footer_head.b.data()), static_cast<std::streamsize>(footer_head.b.size()));
  out_.write(reinterpret_cast<const char*>(kMagic), 8);
  out_.close();
  if (!out_) throw std::runtime_error("cannot finish MCAP file '" + path_ + "'");
}

}  // namespace snake_dc::bag
