#pragma once
// MCAP's little-endian primitives and record framing (https://mcap.dev/spec), shared by the writer
// and the reader of this library.

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake_dc::bag::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// Appends MCAP primitives to a byte buffer.
struct Bytes {
  std::vector<std::uint8_t> b;
  template <class T>
  Bytes& le(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
      b.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i)));
    return *this;
  }
  Bytes& u8(std::uint8_t v) { return le(v); }
  Bytes& u16(std::uint16_t v) { return le(v); }
  Bytes& u32(std::uint32_t v) { return le(v); }
  Bytes& u64(std::uint64_t v) { return le(v); }
  Bytes& raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    b.insert(b.end(), c, c + n);
    return *this;
  }
  Bytes& str(const std::string& s) { return u32(static_cast<std::uint32_t>(s.size())).raw(s.data(), s.size()); }
  Bytes& map(const std::map<std::string, std::string>& m) {
    Bytes inner;
    for (const auto& [k, v] : m) inner.str(k).str(v);
    return u32(static_cast<std::uint32_t>(inner.b.size())).raw(inner.b.data(), inner.b.size());
  }
};

/// One record: opcode, u64 content length, content.
inline std::vector<std::uint8_t> record(Op op, const Bytes& content) {
  Bytes r;
  r.u8(op).u64(content.b.size()).raw(content.b.data(), content.b.size());
  return std::move(r.b);
}

/// Reads MCAP primitives from a byte range; throws std::runtime_error on overrun.
struct Cursor {
  const std::uint8_t* p;
  const std::uint8_t* end;
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end - p) < n) throw std::runtime_error("record ends early");
  }
  template <class T>
  T le() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    p += sizeof(T);
    return static_cast<T>(v);
  }
  std::string str() {
    const auto n = le<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n;
    return s;
  }
  std::map<std::string, std::string> map() {
    const auto n = le<std::uint32_t>();
    need(n);
    Cursor inner{p, p + n};
    p += n;
    std::map<std::string, std::string> m;
    while (inner.p < inner.end) {
      std::string k = inner.str();
      m[k] = inner.str();
    }
    return m;
  }
};

}  // namespace snake_dc::bag::mcap
