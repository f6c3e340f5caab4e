// Plain records of an MCAP file as the liftsim reader reports them (https://mcap.dev/spec).
// Times are uint64 nanoseconds, as in the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace liftsim::replay {

enum class McapCompression {
  kNone,  // chunk records stored as is (compression field "")
  kZstd,  // chunk records compressed with zstd (compression field "zstd")
};

struct McapSchema {
  uint16_t id = 0;  // never 0 in a valid file
  std::string name;
  std::string encoding;
  std::string data;  // schema text or bytes, as written

  bool operator==(const McapSchema&) const = default;
};

struct McapChannel {
  uint16_t id = 0;
  uint16_t schema_id = 0;  // 0: the channel has no schema
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;

  bool operator==(const McapChannel&) const = default;
};

struct McapMetadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

// An Attachment record's description; the data stays in the file (McapReader::ReadAttachment).
struct McapAttachmentInfo {
  std::string name;
  std::string media_type;
  uint64_t log_time = 0;
  uint64_t create_time = 0;
  uint64_t offset = 0;  // of the Attachment record from the start of the file
  uint64_t length = 0;  // of the whole record, opcode and length prefix included
  uint64_t data_size = 0;
};

struct McapStatistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;  // empty: not available
};

// A Chunk Index record from the summary, or the same facts gathered by a linear scan.
struct McapChunkInfo {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;  // whole Chunk record, opcode and length prefix included
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;  // "" or "zstd" (others are reported, not decoded)
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

// One message as delivered by McapReader::ForEachMessage. `data` points into the reader's
// buffers and is valid only during the callback.
struct McapMessageView {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::span<const std::byte> data;
  uint64_t record_offset = 0;  // of the Message record: in the file, or in the uncompressed chunk
  uint64_t chunk_offset = 0;   // of the enclosing Chunk record in the file; 0 outside chunks
};

}  // namespace liftsim::replay
