// MCAP wire format constants and little-endian (de)serialisation helpers shared by the writer and
// the reader (internal to liftsim_replay). Layouts follow https://mcap.dev/spec, major version 0.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace liftsim::replay::mcap {

inline constexpr std::array<uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Every record is <u8 opcode><u64 content length><content>.
inline constexpr std::size_t kRecordPrefixSize = 1 + 8;
inline constexpr std::size_t kFooterContentSize = 8 + 8 + 4;
inline constexpr std::size_t kFooterRecordSize = kRecordPrefixSize + kFooterContentSize;
inline constexpr std::size_t kDataEndRecordSize = kRecordPrefixSize + 4;
// Fixed part of a Message record before its data: channel_id, sequence, log_time, publish_time.
inline constexpr std::size_t kMessageHeaderSize = 2 + 4 + 8 + 8;

// Human-readable opcode name for error messages.
inline const char* OpcodeName(uint8_t op) {
  switch (op) {
    case kHeader:
      return "Header";
    case kFooter:
      return "Footer";
    case kSchema:
      return "Schema";
    case kChannel:
      return "Channel";
    case kMessage:
      return "Message";
    case kChunk:
      return "Chunk";
    case kMessageIndex:
      return "MessageIndex";
    case kChunkIndex:
      return "ChunkIndex";
    case kAttachment:
      return "Attachment";
    case kAttachmentIndex:
      return "AttachmentIndex";
    case kStatistics:
      return "Statistics";
    case kMetadata:
      return "Metadata";
    case kMetadataIndex:
      return "MetadataIndex";
    case kSummaryOffset:
      return "SummaryOffset";
    case kDataEnd:
      return "DataEnd";
    default:
      return "unknown";
  }
}

// Appends little-endian fields to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>* out) : out_(out) {}

  void U8(uint8_t v) { out_->push_back(v); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void Raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    out_->insert(out_->end(), p, p + size);
  }
  // String and uint32-length-prefixed Bytes share one encoding.
  void String(std::string_view s) {
    U32(static_cast<uint32_t>(s.size()));
    Raw(s.data(), s.size());
  }
  void StringMap(const std::map<std::string, std::string>& map) {
    const std::size_t length_at = BeginLength32();
    for (const auto& [key, value] : map) {
      String(key);
      String(value);
    }
    EndLength32(length_at);
  }
  // Starts a u32 byte-length prefix to be filled in by EndLength32 (for Map and Array fields).
  std::size_t BeginLength32() {
    U32(0);
    return out_->size();
  }
  void EndLength32(std::size_t start) {
    const auto length = static_cast<uint32_t>(out_->size() - start);
    for (int i = 0; i < 4; ++i)
      (*out_)[start - 4 + i] = static_cast<uint8_t>(length >> (8 * i));
  }
  // Starts a record; EndRecord patches its u64 content length. Returns the record start.
  std::size_t BeginRecord(Opcode op) {
    const std::size_t start = out_->size();
    U8(op);
    U64(0);
    return start;
  }
  void EndRecord(std::size_t record_start) {
    const uint64_t length = out_->size() - record_start - kRecordPrefixSize;
    for (int i = 0; i < 8; ++i) {
      (*out_)[record_start + 1 + i] = static_cast<uint8_t>(length >> (8 * i));
    }
  }

 private:
  void Le(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i)
      out_->push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t>* out_;
};

// Reads little-endian fields from a bounded span. Every read checks the remaining length; after
// the first failure ok() stays false and all further reads fail, so a parser can read a whole
// record and check once. Nothing here can read outside the span.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> data) : data_(data) {}

  bool ok() const { return ok_; }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return ok_ ? data_.size() - pos_ : 0; }

  bool U8(uint8_t* v) { return Le(v, 1); }
  bool U16(uint16_t* v) { return Le(v, 2); }
  bool U32(uint32_t* v) { return Le(v, 4); }
  bool U64(uint64_t* v) { return Le(v, 8); }
  bool Bytes(std::size_t size, std::span<const std::byte>* out) {
    if (!Need(size)) return false;
    *out = data_.subspan(pos_, size);
    pos_ += size;
    return true;
  }
  bool Skip(std::size_t size) {
    if (!Need(size)) return false;
    pos_ += size;
    return true;
  }
  bool String(std::string* out) {
    uint32_t size = 0;
    std::span<const std::byte> bytes;
    if (!U32(&size) || !Bytes(size, &bytes)) return false;
    out->assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return true;
  }
  bool Bytes32(std::span<const std::byte>* out) {
    uint32_t size = 0;
    return U32(&size) && Bytes(size, out);
  }
  bool Bytes64(std::span<const std::byte>* out) {
    uint64_t size = 0;
    if (!U64(&size)) return false;
    if (size > remaining()) return Fail();
    return Bytes(static_cast<std::size_t>(size), out);
  }
  bool StringMap(std::map<std::string, std::string>* out) {
    std::span<const std::byte> bytes;
    if (!Bytes32(&bytes)) return false;
    ByteReader entries(bytes);
    while (entries.remaining() > 0) {
      std::string key;
      std::string value;
      if (!entries.String(&key) || !entries.String(&value)) return Fail();
      (*out)[std::move(key)] = std::move(value);
    }
    return true;
  }
  bool U16U64Map(std::map<uint16_t, uint64_t>* out) {
    std::span<const std::byte> bytes;
    if (!Bytes32(&bytes)) return false;
    ByteReader entries(bytes);
    while (entries.remaining() > 0) {
      uint16_t key = 0;
      uint64_t value = 0;
      if (!entries.U16(&key) || !entries.U64(&value)) return Fail();
      (*out)[key] = value;
    }
    return true;
  }

 private:
  bool Fail() {
    ok_ = false;
    return false;
  }
  bool Need(std::size_t size) {
    if (!ok_ || size > data_.size() - pos_) return Fail();
    return true;
  }
  template <typename T>
  bool Le(T* v, std::size_t bytes) {
    if (!Need(bytes)) return false;
    uint64_t value = 0;
    for (std::size_t i = 0; i < bytes; ++i) {
      value |= static_cast<uint64_t>(std::to_integer<uint8_t>(data_[pos_ + i])) << (8 * i);
    }
    *v = static_cast<T>(value);
    pos_ += bytes;
    return true;
  }

  std::span<const std::byte> data_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace liftsim::replay::mcap
