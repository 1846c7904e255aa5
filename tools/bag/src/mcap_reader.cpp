#include "snake_dc/bag/mcap_reader.hpp"

#include <zlib.h>
#include <zstd.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "mcap_records.hpp"

namespace snake_dc::bag {

using namespace mcap;

namespace {

// Reads the records of [p, end) into `out`; chunks recurse into their decompressed records.
void read_records(const std::uint8_t* begin, const std::uint8_t* p, const std::uint8_t* end, McapContents& out,
                  bool& data_end, const std::string& where) {
  while (p < end && !data_end) {
    Cursor head{p, end};
    const auto op = head.le<std::uint8_t>();
    const auto length = head.le<std::uint64_t>();
    head.need(length);
    Cursor c{head.p, head.p + length};
    const std::size_t at = static_cast<std::size_t>(p - begin);
    try {
      switch (op) {
        case kHeader:
          out.profile = c.str();
          out.library = c.str();
          break;
        case kSchema: {
          McapSchema s;
          s.id = c.le<std::uint16_t>();
          s.name = c.str();
          s.encoding = c.str();
          s.data = c.str();
          out.schemas[s.id] = s;
          break;
        }
        case kChannel: {
          McapChannel ch;
          ch.id = c.le<std::uint16_t>();
          ch.schema_id = c.le<std::uint16_t>();
          ch.topic = c.str();
          ch.message_encoding = c.str();
          ch.metadata = c.map();
          out.channels[ch.id] = ch;
          break;
        }
        case kMessage: {
          McapMessage m;
          m.channel_id = c.le<std::uint16_t>();
          m.sequence = c.le<std::uint32_t>();
          m.log_time = c.le<std::uint64_t>();
          m.publish_time = c.le<std::uint64_t>();
          m.data.assign(c.p, c.end);
          out.messages.push_back(std::move(m));
          break;
        }
        case kChunk: {
          c.le<std::uint64_t>();  // message start and end time: the messages say
          c.le<std::uint64_t>();
          const auto size = c.le<std::uint64_t>();
          const auto expected_crc = c.le<std::uint32_t>();
          const std::string compression = c.str();
          const auto compressed = c.le<std::uint64_t>();
          c.need(compressed);
          std::vector<std::uint8_t> records(size);
          if (compression == "zstd") {
            const std::size_t n = ZSTD_decompress(records.data(), records.size(), c.p, compressed);
            if (ZSTD_isError(n) || n != size) throw std::runtime_error("chunk does not decompress to its size");
          } else if (compression.empty()) {
            if (compressed != size) throw std::runtime_error("uncompressed chunk of the wrong size");
            std::copy(c.p, c.p + size, records.begin());
          } else {
            throw std::runtime_error("chunk compression '" + compression + "' is not supported");
          }
          if (expected_crc != 0 &&
              static_cast<std::uint32_t>(::crc32(0, records.data(), static_cast<uInt>(records.size()))) != expected_crc)
            throw std::runtime_error("chunk CRC mismatch");
          bool inner_end = false;
          read_records(records.data(), records.data(), records.data() + records.size(), out, inner_end,
                       where + " chunk at " + std::to_string(at));
          break;
        }
        case kDataEnd:
          data_end = true;
          break;
        default:
          break;  // indexes and the rest: a linear reader needs none of them
      }
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where + ": record 0x" + std::to_string(op) + " at byte " + std::to_string(at) + ": " +
                               e.what());
    }
    p = head.p + length;
  }
}

}  // namespace

McapContents read_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read MCAP file '" + path + "'");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 16 || !std::equal(kMagic, kMagic + 8, bytes.begin()) ||
      !std::equal(kMagic, kMagic + 8, bytes.end() - 8))
    throw std::runtime_error(path + ": not an MCAP file (magic bytes missing at its start or end)");
  McapContents out;
  bool data_end = false;
  read_records(bytes.data(), bytes.data() + 8, bytes.data() + bytes.size() - 8, out, data_end, path);
  if (!data_end) throw std::runtime_error(path + ": no Data End record (the writer did not finish)");
  return out;
}

}  // namespace snake_dc::bag
