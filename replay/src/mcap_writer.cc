#include "liftsim/replay/mcap_writer.h"

#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include "liftsim/replay/crc32.h"
#include "mcap_format.h"

namespace liftsim::replay {

using mcap::ByteWriter;
using State = detail::McapWriterState;

namespace {

// std::strerror is not thread safe; the error category's message is.
std::string ErrnoText(int err) {
  return std::generic_category().message(err);
}

struct MessageIndexEntry {
  uint64_t log_time;
  uint64_t offset;  // of the Message record in the uncompressed chunk records
};

struct MetadataIndexEntry {
  uint64_t offset;
  uint64_t length;
  std::string name;
};

}  // namespace

namespace detail {

struct McapWriterState {
  std::mutex mu;
  McapWriterOptions options;
  std::FILE* file = nullptr;
  bool closed = false;
  uint64_t position = 0;        // bytes written so far = offset of the next record
  uint32_t data_crc = 0;        // running CRC of everything from the leading magic to DataEnd
  std::vector<uint8_t> record;  // scratch for one record outside chunks

  std::map<uint16_t, McapSchema> schemas;
  std::map<uint16_t, McapChannel> channels;
  McapStatistics stats;

  // The open chunk: uncompressed records and their index.
  std::vector<uint8_t> chunk;
  std::map<uint16_t, std::vector<MessageIndexEntry>> chunk_message_index;
  uint64_t chunk_start_time = 0;
  uint64_t chunk_end_time = 0;
  std::vector<uint8_t> compressed;
  ZSTD_CCtx* zstd = nullptr;

  std::vector<McapChunkInfo> chunk_indexes;
  std::vector<McapAttachmentInfo> attachment_indexes;
  std::vector<MetadataIndexEntry> metadata_indexes;

  ~McapWriterState() {
    if (zstd != nullptr) ZSTD_freeCCtx(zstd);
    if (file != nullptr) std::fclose(file);
  }
};

}  // namespace detail

namespace {

[[noreturn]] void ThrowIo(const std::string& path, const char* what, int err) {
  throw std::runtime_error("MCAP file '" + path + "': " + what + " failed: " + ErrnoText(err));
}

void CheckOpen(const State& s, const std::string& path) {
  if (s.closed) throw std::logic_error("McapWriter: '" + path + "' is already closed");
}

}  // namespace

// The helpers below run with s.mu held.
namespace {

void WriteRaw(State& s, const std::string& path, const void* data, std::size_t size,
              bool in_data_section) {
  if (size == 0) return;
  if (std::fwrite(data, 1, size, s.file) != size) ThrowIo(path, "write", errno);
  if (in_data_section) s.data_crc = Crc32Update(s.data_crc, data, size);
  s.position += size;
}

void WriteRecord(State& s, const std::string& path) {
  WriteRaw(s, path, s.record.data(), s.record.size(), /*in_data_section=*/true);
  s.record.clear();
}

void SerializeSchema(ByteWriter& w, const McapSchema& schema) {
  const std::size_t r = w.BeginRecord(mcap::kSchema);
  w.U16(schema.id);
  w.String(schema.name);
  w.String(schema.encoding);
  w.String(schema.data);  // uint32-length-prefixed bytes: same encoding as a string
  w.EndRecord(r);
}

void SerializeChannel(ByteWriter& w, const McapChannel& channel) {
  const std::size_t r = w.BeginRecord(mcap::kChannel);
  w.U16(channel.id);
  w.U16(channel.schema_id);
  w.String(channel.topic);
  w.String(channel.message_encoding);
  w.StringMap(channel.metadata);
  w.EndRecord(r);
}

// Writes the open chunk and its MessageIndex records; no-op when the chunk has no messages.
void FinishChunk(State& s, const std::string& path) {
  if (s.chunk_message_index.empty()) return;

  McapChunkInfo index;
  index.message_start_time = s.chunk_start_time;
  index.message_end_time = s.chunk_end_time;
  index.uncompressed_size = s.chunk.size();
  const uint32_t crc = Crc32(s.chunk.data(), s.chunk.size());

  std::span<const uint8_t> payload(s.chunk);
  if (s.options.compression == McapCompression::kZstd) {
    index.compression = "zstd";
    s.compressed.resize(ZSTD_compressBound(s.chunk.size()));
    const std::size_t n = ZSTD_compressCCtx(s.zstd, s.compressed.data(), s.compressed.size(),
                                            s.chunk.data(), s.chunk.size(), s.options.zstd_level);
    if (ZSTD_isError(n)) {
      throw std::runtime_error("MCAP file '" + path +
                               "': zstd compression failed: " + ZSTD_getErrorName(n));
    }
    payload = std::span<const uint8_t>(s.compressed.data(), n);
  }
  index.compressed_size = payload.size();

  // Chunk record: the header fields go through the scratch buffer, the (large) payload is
  // written straight from the chunk or compression buffer.
  ByteWriter w(&s.record);
  w.U8(mcap::kChunk);
  const uint64_t content_length = 8 + 8 + 8 + 4 + 4 + index.compression.size() + 8 + payload.size();
  w.U64(content_length);
  w.U64(index.message_start_time);
  w.U64(index.message_end_time);
  w.U64(index.uncompressed_size);
  w.U32(crc);
  w.String(index.compression);
  w.U64(payload.size());
  index.chunk_start_offset = s.position;
  index.chunk_length = mcap::kRecordPrefixSize + content_length;
  WriteRecord(s, path);
  WriteRaw(s, path, payload.data(), payload.size(), /*in_data_section=*/true);

  const uint64_t message_index_start = s.position;
  for (const auto& [channel_id, entries] : s.chunk_message_index) {
    index.message_index_offsets[channel_id] = s.position + s.record.size();
    const std::size_t r = w.BeginRecord(mcap::kMessageIndex);
    w.U16(channel_id);
    const std::size_t array = w.BeginLength32();
    for (const MessageIndexEntry& e : entries) {
      w.U64(e.log_time);
      w.U64(e.offset);
    }
    w.EndLength32(array);
    w.EndRecord(r);
  }
  WriteRecord(s, path);
  index.message_index_length = s.position - message_index_start;

  s.chunk_indexes.push_back(std::move(index));
  ++s.stats.chunk_count;
  s.chunk.clear();
  s.chunk_message_index.clear();
}

void WriteSummaryAndFooter(State& s, const std::string& path) {
  const uint64_t summary_start = s.position;
  std::vector<uint8_t> out;
  ByteWriter w(&out);

  struct Group {
    uint8_t opcode;
    uint64_t start;
    uint64_t length;
  };
  std::vector<Group> groups;
  auto group = [&](mcap::Opcode op, auto&& write_records) {
    const std::size_t begin = out.size();
    write_records();
    if (out.size() > begin) groups.push_back({op, summary_start + begin, out.size() - begin});
  };

  group(mcap::kSchema, [&] {
    for (const auto& [id, schema] : s.schemas)
      SerializeSchema(w, schema);
  });
  group(mcap::kChannel, [&] {
    for (const auto& [id, channel] : s.channels)
      SerializeChannel(w, channel);
  });
  group(mcap::kStatistics, [&] {
    const McapStatistics& st = s.stats;
    const std::size_t r = w.BeginRecord(mcap::kStatistics);
    w.U64(st.message_count);
    w.U16(st.schema_count);
    w.U32(st.channel_count);
    w.U32(st.attachment_count);
    w.U32(st.metadata_count);
    w.U32(st.chunk_count);
    w.U64(st.message_start_time);
    w.U64(st.message_end_time);
    const std::size_t map = w.BeginLength32();
    for (const auto& [channel_id, count] : st.channel_message_counts) {
      w.U16(channel_id);
      w.U64(count);
    }
    w.EndLength32(map);
    w.EndRecord(r);
  });
  group(mcap::kChunkIndex, [&] {
    for (const McapChunkInfo& c : s.chunk_indexes) {
      const std::size_t r = w.BeginRecord(mcap::kChunkIndex);
      w.U64(c.message_start_time);
      w.U64(c.message_end_time);
      w.U64(c.chunk_start_offset);
      w.U64(c.chunk_length);
      const std::size_t map = w.BeginLength32();
      for (const auto& [channel_id, offset] : c.message_index_offsets) {
        w.U16(channel_id);
        w.U64(offset);
      }
      w.EndLength32(map);
      w.U64(c.message_index_length);
      w.String(c.compression);
      w.U64(c.compressed_size);
      w.U64(c.uncompressed_size);
      w.EndRecord(r);
    }
  });
  group(mcap::kAttachmentIndex, [&] {
    for (const McapAttachmentInfo& a : s.attachment_indexes) {
      const std::size_t r = w.BeginRecord(mcap::kAttachmentIndex);
      w.U64(a.offset);
      w.U64(a.length);
      w.U64(a.log_time);
      w.U64(a.create_time);
      w.U64(a.data_size);
      w.String(a.name);
      w.String(a.media_type);
      w.EndRecord(r);
    }
  });
  group(mcap::kMetadataIndex, [&] {
    for (const MetadataIndexEntry& m : s.metadata_indexes) {
      const std::size_t r = w.BeginRecord(mcap::kMetadataIndex);
      w.U64(m.offset);
      w.U64(m.length);
      w.String(m.name);
      w.EndRecord(r);
    }
  });

  const uint64_t summary_offset_start = summary_start + out.size();
  for (const Group& g : groups) {
    const std::size_t r = w.BeginRecord(mcap::kSummaryOffset);
    w.U8(g.opcode);
    w.U64(g.start);
    w.U64(g.length);
    w.EndRecord(r);
  }

  // The summary CRC covers the summary and summary offset sections and the footer up to and
  // including summary_offset_start (opcode and length prefix too).
  w.U8(mcap::kFooter);
  w.U64(mcap::kFooterContentSize);
  w.U64(summary_start);  // never 0 here: the Statistics group always exists
  w.U64(summary_offset_start);
  w.U32(Crc32(out.data(), out.size()));
  w.Raw(mcap::kMagic.data(), mcap::kMagic.size());
  WriteRaw(s, path, out.data(), out.size(), /*in_data_section=*/false);
}

}  // namespace

McapWriter::McapWriter(std::string path, const McapWriterOptions& options)
    : path_(std::move(path)), state_(std::make_unique<State>()) {
  state_->options = options;
}

std::unique_ptr<McapWriter> McapWriter::Open(const std::string& path,
                                             const McapWriterOptions& options) {
  if (options.chunk_size == 0) {
    throw std::invalid_argument("McapWriter: chunk_size must be positive for '" + path + "'");
  }
  std::unique_ptr<McapWriter> writer(new McapWriter(path, options));
  State& s = *writer->state_;
  if (options.compression == McapCompression::kZstd) {
    s.zstd = ZSTD_createCCtx();
    if (s.zstd == nullptr) throw std::runtime_error("McapWriter: cannot create a zstd context");
  }
  s.file = std::fopen(path.c_str(), "wb");
  if (s.file == nullptr) {
    throw std::runtime_error("cannot open MCAP file '" + path +
                             "' for writing: " + ErrnoText(errno));
  }
  s.chunk.reserve(std::min<uint64_t>(options.chunk_size, 16u << 20));

  ByteWriter w(&s.record);
  w.Raw(mcap::kMagic.data(), mcap::kMagic.size());
  const std::size_t r = w.BeginRecord(mcap::kHeader);
  w.String(options.profile);
  w.String(options.library);
  w.EndRecord(r);
  WriteRecord(s, path);
  return writer;
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liftsim: closing MCAP file failed: %s\n", e.what());
  }
}

uint16_t McapWriter::AddSchema(std::string_view name, std::string_view encoding,
                               std::string_view data) {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  CheckOpen(s, path_);
  if (s.schemas.size() >= std::numeric_limits<uint16_t>::max()) {
    throw std::runtime_error("McapWriter: too many schemas in '" + path_ + "' (max 65535)");
  }
  McapSchema schema{static_cast<uint16_t>(s.schemas.size() + 1), std::string(name),
                    std::string(encoding), std::string(data)};
  ByteWriter w(&s.record);
  SerializeSchema(w, schema);
  WriteRecord(s, path_);
  const uint16_t id = schema.id;
  s.schemas.emplace(id, std::move(schema));
  s.stats.schema_count = static_cast<uint16_t>(s.schemas.size());
  return id;
}

uint16_t McapWriter::AddChannel(uint16_t schema_id, std::string_view topic,
                                std::string_view message_encoding,
                                const std::map<std::string, std::string>& metadata) {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  CheckOpen(s, path_);
  if (schema_id != 0 && s.schemas.count(schema_id) == 0) {
    throw std::invalid_argument("McapWriter: channel '" + std::string(topic) +
                                "' refers to unknown schema id " + std::to_string(schema_id));
  }
  if (s.channels.size() >= std::numeric_limits<uint16_t>::max()) {
    throw std::runtime_error("McapWriter: too many channels in '" + path_ + "' (max 65535)");
  }
  McapChannel channel{static_cast<uint16_t>(s.channels.size() + 1), schema_id, std::string(topic),
                      std::string(message_encoding), metadata};
  ByteWriter w(&s.record);
  SerializeChannel(w, channel);
  WriteRecord(s, path_);
  const uint16_t id = channel.id;
  s.channels.emplace(id, std::move(channel));
  s.stats.channel_count = static_cast<uint32_t>(s.channels.size());
  return id;
}

void McapWriter::WriteMessage(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                              uint64_t publish_time_ns, std::span<const std::byte> data) {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  CheckOpen(s, path_);
  if (s.channels.count(channel_id) == 0) {
    throw std::invalid_argument("McapWriter: message for unknown channel id " +
                                std::to_string(channel_id) + " in '" + path_ + "'");
  }
  if (s.chunk_message_index.empty()) {
    s.chunk_start_time = log_time_ns;
    s.chunk_end_time = log_time_ns;
  } else {
    s.chunk_start_time = std::min(s.chunk_start_time, log_time_ns);
    s.chunk_end_time = std::max(s.chunk_end_time, log_time_ns);
  }
  s.chunk_message_index[channel_id].push_back({log_time_ns, s.chunk.size()});

  ByteWriter w(&s.chunk);
  w.U8(mcap::kMessage);
  w.U64(mcap::kMessageHeaderSize + data.size());
  w.U16(channel_id);
  w.U32(sequence);
  w.U64(log_time_ns);
  w.U64(publish_time_ns);
  w.Raw(data.data(), data.size());

  McapStatistics& st = s.stats;
  if (st.message_count == 0) {
    st.message_start_time = log_time_ns;
    st.message_end_time = log_time_ns;
  } else {
    st.message_start_time = std::min(st.message_start_time, log_time_ns);
    st.message_end_time = std::max(st.message_end_time, log_time_ns);
  }
  ++st.message_count;
  ++st.channel_message_counts[channel_id];

  if (s.chunk.size() >= s.options.chunk_size) FinishChunk(s, path_);
}

void McapWriter::AddMetadata(std::string_view name,
                             const std::map<std::string, std::string>& metadata) {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  CheckOpen(s, path_);
  ByteWriter w(&s.record);
  const std::size_t r = w.BeginRecord(mcap::kMetadata);
  w.String(name);
  w.StringMap(metadata);
  w.EndRecord(r);
  s.metadata_indexes.push_back({s.position, s.record.size(), std::string(name)});
  WriteRecord(s, path_);
  ++s.stats.metadata_count;
}

void McapWriter::AddAttachment(std::string_view name, std::string_view media_type,
                               uint64_t log_time_ns, uint64_t create_time_ns,
                               std::span<const std::byte> data) {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  CheckOpen(s, path_);
  ByteWriter w(&s.record);
  const std::size_t r = w.BeginRecord(mcap::kAttachment);
  w.U64(log_time_ns);
  w.U64(create_time_ns);
  w.String(name);
  w.String(media_type);
  w.U64(data.size());
  w.Raw(data.data(), data.size());
  // The attachment CRC covers the record content before it (not the opcode and length).
  const std::size_t content = r + mcap::kRecordPrefixSize;
  w.U32(Crc32(s.record.data() + content, s.record.size() - content));
  w.EndRecord(r);
  s.attachment_indexes.push_back({std::string(name), std::string(media_type), log_time_ns,
                                  create_time_ns, s.position, s.record.size(), data.size()});
  WriteRecord(s, path_);
  ++s.stats.attachment_count;
}

void McapWriter::Flush() {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  CheckOpen(s, path_);
  FinishChunk(s, path_);
  if (std::fflush(s.file) != 0) ThrowIo(path_, "flush", errno);
}

void McapWriter::Close() {
  State& s = *state_;
  std::lock_guard lock(s.mu);
  if (s.closed) return;
  s.closed = true;  // even if what follows throws: a half-closed file takes no more records
  if (s.file == nullptr) return;  // Open() failed before the file existed
  FinishChunk(s, path_);

  ByteWriter w(&s.record);
  const std::size_t r = w.BeginRecord(mcap::kDataEnd);
  w.U32(s.data_crc);  // CRC of all bytes before DataEnd, leading magic and Header included
  w.EndRecord(r);
  WriteRaw(s, path_, s.record.data(), s.record.size(), /*in_data_section=*/false);
  s.record.clear();

  WriteSummaryAndFooter(s, path_);
  std::FILE* file = std::exchange(s.file, nullptr);
  if (std::fclose(file) != 0) ThrowIo(path_, "close", errno);
}

}  // namespace liftsim::replay
