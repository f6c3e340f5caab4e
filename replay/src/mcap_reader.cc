#include "liftsim/replay/mcap_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <utility>

#include "liftsim/replay/crc32.h"
#include "mcap_format.h"

namespace liftsim::replay {

using mcap::ByteReader;

namespace {

// std::strerror is not thread safe; the error category's message is.
std::string ErrnoText(int err) {
  return std::generic_category().message(err);
}

std::string Hex32(uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08" PRIX32, v);
  return text;
}

std::string RecordName(uint8_t op) {
  char text[48];
  std::snprintf(text, sizeof text, "%s record (opcode 0x%02X)", mcap::OpcodeName(op), op);
  return text;
}

// A record located in the file: opcode, where it starts, and its content.
struct RecordView {
  uint8_t opcode = 0;
  uint64_t offset = 0;
  std::span<const std::byte> content;
  uint64_t end() const { return offset + mcap::kRecordPrefixSize + content.size(); }
};

enum class RecordRead { kOk, kEnd, kIncomplete };

// Reads the record at `offset` of `region` (whose first byte is at file offset `base`).
RecordRead ReadRecordAt(std::span<const std::byte> region, uint64_t base, uint64_t offset,
                        RecordView* record) {
  const uint64_t rel = offset - base;
  if (rel == region.size()) return RecordRead::kEnd;
  ByteReader r(region.subspan(rel));
  uint64_t length = 0;
  if (!r.U8(&record->opcode) || !r.U64(&length) || length > r.remaining()) {
    return RecordRead::kIncomplete;
  }
  record->offset = offset;
  record->content = region.subspan(rel + mcap::kRecordPrefixSize, length);
  return RecordRead::kOk;
}

// Record parsers. Each returns false when the content is too short for its fields; unknown
// trailing fields (allowed by the spec for forward compatibility) are ignored.
bool ParseSchema(std::span<const std::byte> c, McapSchema* s) {
  ByteReader r(c);
  return r.U16(&s->id) && r.String(&s->name) && r.String(&s->encoding) && r.String(&s->data);
}

bool ParseChannel(std::span<const std::byte> c, McapChannel* ch) {
  ByteReader r(c);
  return r.U16(&ch->id) && r.U16(&ch->schema_id) && r.String(&ch->topic) &&
         r.String(&ch->message_encoding) && r.StringMap(&ch->metadata);
}

bool ParseMessage(std::span<const std::byte> c, McapMessageView* m) {
  ByteReader r(c);
  if (!r.U16(&m->channel_id) || !r.U32(&m->sequence) || !r.U64(&m->log_time) ||
      !r.U64(&m->publish_time)) {
    return false;
  }
  m->data = c.subspan(r.pos());  // the message data is the rest of the record
  return true;
}

struct ChunkRecord {
  uint64_t start_time = 0;
  uint64_t end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
  std::span<const std::byte> records;
};

bool ParseChunk(std::span<const std::byte> c, ChunkRecord* k) {
  ByteReader r(c);
  return r.U64(&k->start_time) && r.U64(&k->end_time) && r.U64(&k->uncompressed_size) &&
         r.U32(&k->uncompressed_crc) && r.String(&k->compression) && r.Bytes64(&k->records);
}

bool ParseMetadata(std::span<const std::byte> c, McapMetadata* m) {
  ByteReader r(c);
  return r.String(&m->name) && r.StringMap(&m->metadata);
}

struct AttachmentRecord {
  McapAttachmentInfo info;
  std::span<const std::byte> data;
  uint32_t crc = 0;
  std::size_t crc_covered = 0;  // content bytes before the crc field
};

bool ParseAttachment(std::span<const std::byte> c, AttachmentRecord* a) {
  ByteReader r(c);
  if (!r.U64(&a->info.log_time) || !r.U64(&a->info.create_time) || !r.String(&a->info.name) ||
      !r.String(&a->info.media_type) || !r.Bytes64(&a->data)) {
    return false;
  }
  a->crc_covered = r.pos();
  a->info.data_size = a->data.size();
  return r.U32(&a->crc);
}

bool ParseStatistics(std::span<const std::byte> c, McapStatistics* s) {
  ByteReader r(c);
  return r.U64(&s->message_count) && r.U16(&s->schema_count) && r.U32(&s->channel_count) &&
         r.U32(&s->attachment_count) && r.U32(&s->metadata_count) && r.U32(&s->chunk_count) &&
         r.U64(&s->message_start_time) && r.U64(&s->message_end_time) &&
         r.U16U64Map(&s->channel_message_counts);
}

bool ParseChunkIndex(std::span<const std::byte> c, McapChunkInfo* k) {
  ByteReader r(c);
  return r.U64(&k->message_start_time) && r.U64(&k->message_end_time) &&
         r.U64(&k->chunk_start_offset) && r.U64(&k->chunk_length) &&
         r.U16U64Map(&k->message_index_offsets) && r.U64(&k->message_index_length) &&
         r.String(&k->compression) && r.U64(&k->compressed_size) && r.U64(&k->uncompressed_size);
}

bool ParseAttachmentIndex(std::span<const std::byte> c, McapAttachmentInfo* a) {
  ByteReader r(c);
  return r.U64(&a->offset) && r.U64(&a->length) && r.U64(&a->log_time) && r.U64(&a->create_time) &&
         r.U64(&a->data_size) && r.String(&a->name) && r.String(&a->media_type);
}

// Total content size of the zstd frames in `data`, from their headers (*known is false when a frame
// does not state it). Returns false when `data` is not a sequence of zstd frames.
bool ZstdContentSize(std::span<const std::byte> data, uint64_t* total, bool* known) {
  *total = 0;
  *known = true;
  while (!data.empty()) {
    const std::size_t frame = ZSTD_findFrameCompressedSize(data.data(), data.size());
    if (ZSTD_isError(frame) || frame == 0 || frame > data.size()) return false;
    const unsigned long long content = ZSTD_getFrameContentSize(data.data(), data.size());
    if (content == ZSTD_CONTENTSIZE_ERROR) return false;
    if (content == ZSTD_CONTENTSIZE_UNKNOWN) {
      *known = false;
    } else if (content > UINT64_MAX - *total) {
      return false;
    } else {
      *total += content;
    }
    data = data.subspan(frame);
  }
  return true;
}

struct MetadataIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  std::string name;
};

bool ParseMetadataIndex(std::span<const std::byte> c, MetadataIndex* m) {
  ByteReader r(c);
  return r.U64(&m->offset) && r.U64(&m->length) && r.String(&m->name);
}

}  // namespace

struct McapReader::Mapping {
  void* address = nullptr;
  std::size_t size = 0;
  ~Mapping() {
    if (address != nullptr) munmap(address, size);
  }
};

McapReader::McapReader() = default;
McapReader::~McapReader() = default;

McapStatus McapReader::Error(uint64_t offset, const std::string& what) const {
  return {"MCAP file '" + name_ + "' at offset " + std::to_string(offset) + ": " + what};
}

void McapReader::Reset() {
  mapping_.reset();
  buffer_.clear();
  bytes_ = {};
  data_start_ = 0;
  profile_.clear();
  library_.clear();
  ResetStructure();
}

void McapReader::ResetStructure() {
  summary_present_ = false;
  truncated_ = false;
  truncated_at_ = 0;
  warnings_.clear();
  schemas_.clear();
  channels_.clear();
  metadata_.clear();
  attachments_.clear();
  chunks_.clear();
  statistics_.reset();
}

McapStatus McapReader::Open(const std::string& path, const McapReaderOptions& options) {
  Reset();
  options_ = options;
  name_ = path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {"cannot open MCAP file '" + path + "': " + ErrnoText(errno)};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return {"cannot stat MCAP file '" + path + "': " + ErrnoText(err)};
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return {"MCAP file '" + path + "' is not a regular file"};
  }
  if (st.st_size > 0) {
    void* address =
        ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    const int err = errno;
    ::close(fd);
    if (address == MAP_FAILED) {
      return {"cannot map MCAP file '" + path + "': " + ErrnoText(err)};
    }
    mapping_ = std::make_unique<Mapping>();
    mapping_->address = address;
    mapping_->size = static_cast<std::size_t>(st.st_size);
    bytes_ = std::span(static_cast<const std::byte*>(address), mapping_->size);
  } else {
    ::close(fd);
  }
  return Load();
}

McapStatus McapReader::OpenBuffer(std::span<const std::byte> bytes, const std::string& name,
                                  const McapReaderOptions& options) {
  Reset();
  options_ = options;
  name_ = name;
  buffer_.assign(bytes.begin(), bytes.end());
  bytes_ = buffer_;
  return Load();
}

McapStatus McapReader::LoadHeader() {
  if (bytes_.empty()) return Error(0, "file is empty, expected the MCAP magic");
  if (bytes_.size() < mcap::kMagic.size() ||
      std::memcmp(bytes_.data(), mcap::kMagic.data(), mcap::kMagic.size()) != 0) {
    return Error(0, "not an MCAP file: expected magic 89 4D 43 41 50 30 0D 0A");
  }
  RecordView header;
  const uint64_t at = mcap::kMagic.size();
  if (ReadRecordAt(bytes_, 0, at, &header) != RecordRead::kOk) {
    return Error(at, "file ends inside the Header record");
  }
  if (header.opcode != mcap::kHeader) {
    return Error(at,
                 "expected the Header record (opcode 0x01), found " + RecordName(header.opcode));
  }
  ByteReader r(header.content);
  if (!r.String(&profile_) || !r.String(&library_)) {
    return Error(at, "Header record too short for its profile and library strings");
  }
  data_start_ = header.end();
  return {};
}

McapStatus McapReader::Load() {
  if (McapStatus s = LoadHeader(); !s.ok()) return s;

  // A complete file ends with Footer + magic; the Footer has a fixed size.
  const uint64_t size = bytes_.size();
  const uint64_t tail = mcap::kFooterRecordSize + mcap::kMagic.size();
  bool footer_found = false;
  if (size >= data_start_ + tail && std::memcmp(bytes_.data() + size - mcap::kMagic.size(),
                                                mcap::kMagic.data(), mcap::kMagic.size()) == 0) {
    const uint64_t footer_offset = size - tail;
    RecordView footer;
    if (ReadRecordAt(bytes_, 0, footer_offset, &footer) == RecordRead::kOk &&
        footer.opcode == mcap::kFooter && footer.content.size() == mcap::kFooterContentSize) {
      footer_found = true;
      ByteReader r(footer.content);
      uint64_t summary_start = 0;
      r.U64(&summary_start);
      if (summary_start != 0) {
        McapStatus s = LoadSummary(footer_offset);
        if (s.ok()) {
          summary_present_ = true;
          return s;
        }
        ResetStructure();
        warnings_.push_back(s.error + "; the summary is ignored and the file is read linearly");
      }
    }
  }
  if (!footer_found) {
    warnings_.push_back("MCAP file '" + name_ +
                        "' has no Footer (it was not closed); read by a linear scan");
  }
  McapScanResult scan = Scan(/*collect_structure=*/true, nullptr);
  return scan.status;
}

McapStatus McapReader::LoadSummary(uint64_t footer_offset) {
  RecordView footer;
  ReadRecordAt(bytes_, 0, footer_offset, &footer);
  ByteReader fr(footer.content);
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
  fr.U64(&summary_start);
  fr.U64(&summary_offset_start);
  fr.U32(&summary_crc);

  if (summary_start < data_start_ || summary_start > footer_offset) {
    return Error(footer_offset, "Footer summary_start " + std::to_string(summary_start) +
                                    " is outside the file's records (" +
                                    std::to_string(data_start_) + ".." +
                                    std::to_string(footer_offset) + ")");
  }
  if (summary_offset_start != 0 &&
      (summary_offset_start < summary_start || summary_offset_start > footer_offset)) {
    return Error(footer_offset, "Footer summary_offset_start " +
                                    std::to_string(summary_offset_start) +
                                    " is outside the summary section");
  }
  if (options_.verify_crcs && summary_crc != 0) {
    // Covers the summary through the Footer's summary_offset_start field.
    const uint64_t covered = footer_offset + mcap::kRecordPrefixSize + 8 + 8 - summary_start;
    const uint32_t actual = Crc32(bytes_.subspan(summary_start, covered));
    if (actual != summary_crc) {
      return Error(footer_offset, "summary CRC mismatch: Footer says " + Hex32(summary_crc) +
                                      ", bytes from " + std::to_string(summary_start) + " give " +
                                      Hex32(actual));
    }
  }

  const auto region = bytes_.subspan(summary_start, footer_offset - summary_start);
  std::vector<MetadataIndex> metadata_indexes;
  for (uint64_t at = summary_start;;) {
    RecordView rec;
    const RecordRead read = ReadRecordAt(region, summary_start, at, &rec);
    if (read == RecordRead::kEnd) break;
    if (read == RecordRead::kIncomplete) {
      return Error(at, "summary record runs past the Footer");
    }
    const std::string bad = RecordName(rec.opcode) + " too short for its fields";
    switch (rec.opcode) {
      case mcap::kSchema: {
        McapSchema schema;
        if (!ParseSchema(rec.content, &schema)) return Error(at, bad);
        if (schema.id != 0) schemas_[schema.id] = std::move(schema);
        break;
      }
      case mcap::kChannel: {
        McapChannel channel;
        if (!ParseChannel(rec.content, &channel)) return Error(at, bad);
        channels_[channel.id] = std::move(channel);
        break;
      }
      case mcap::kStatistics: {
        McapStatistics stats;
        if (!ParseStatistics(rec.content, &stats)) return Error(at, bad);
        if (statistics_) return Error(at, "second Statistics record in the summary");
        statistics_ = std::move(stats);
        break;
      }
      case mcap::kChunkIndex: {
        McapChunkInfo chunk;
        if (!ParseChunkIndex(rec.content, &chunk)) return Error(at, bad);
        if (chunk.chunk_start_offset < data_start_ || chunk.chunk_length > summary_start ||
            chunk.chunk_start_offset > summary_start - chunk.chunk_length) {
          return Error(at, "ChunkIndex points outside the data section (chunk at " +
                               std::to_string(chunk.chunk_start_offset) + ", length " +
                               std::to_string(chunk.chunk_length) + ")");
        }
        chunks_.push_back(std::move(chunk));
        break;
      }
      case mcap::kAttachmentIndex: {
        McapAttachmentInfo attachment;
        if (!ParseAttachmentIndex(rec.content, &attachment)) return Error(at, bad);
        attachments_.push_back(std::move(attachment));
        break;
      }
      case mcap::kMetadataIndex: {
        MetadataIndex index;
        if (!ParseMetadataIndex(rec.content, &index)) return Error(at, bad);
        metadata_indexes.push_back(std::move(index));
        break;
      }
      case mcap::kSummaryOffset:
        break;  // only an access aid; everything is parsed anyway
      case mcap::kHeader:
      case mcap::kFooter:
      case mcap::kMessage:
      case mcap::kChunk:
      case mcap::kMessageIndex:
      case mcap::kAttachment:
      case mcap::kMetadata:
      case mcap::kDataEnd:
        return Error(at, RecordName(rec.opcode) + " is not allowed in the summary section");
      default:
        break;  // unknown record types are skipped
    }
    at = rec.end();
  }

  // Metadata content lives in the data section; the index says where.
  for (const MetadataIndex& index : metadata_indexes) {
    RecordView rec;
    if (index.offset < data_start_ || index.offset >= summary_start ||
        ReadRecordAt(bytes_.first(summary_start), 0, index.offset, &rec) != RecordRead::kOk ||
        rec.opcode != mcap::kMetadata || rec.end() - rec.offset != index.length) {
      return Error(index.offset, "MetadataIndex '" + index.name +
                                     "' does not point at a Metadata record of length " +
                                     std::to_string(index.length));
    }
    McapMetadata metadata;
    if (!ParseMetadata(rec.content, &metadata)) {
      return Error(index.offset, "Metadata record too short for its fields");
    }
    metadata_.push_back(std::move(metadata));
  }
  std::sort(chunks_.begin(), chunks_.end(), [](const McapChunkInfo& a, const McapChunkInfo& b) {
    return a.chunk_start_offset < b.chunk_start_offset;
  });
  return {};
}

McapStatus McapReader::AddSchema(uint64_t offset, McapSchema schema) {
  if (schema.id == 0) return {};  // invalid per the spec; readers ignore it
  auto [it, inserted] = schemas_.try_emplace(schema.id, schema);
  if (!inserted && !(it->second == schema)) {
    return Error(offset,
                 "Schema id " + std::to_string(schema.id) + " redefined with different content");
  }
  return {};
}

McapStatus McapReader::AddChannel(uint64_t offset, McapChannel channel) {
  auto [it, inserted] = channels_.try_emplace(channel.id, channel);
  if (!inserted && !(it->second == channel)) {
    return Error(offset, "Channel id " + std::to_string(channel.id) + " (topic '" + channel.topic +
                             "') redefined with different content");
  }
  return {};
}

McapStatus McapReader::DecodeChunk(uint64_t offset, std::span<const std::byte> content,
                                   McapChunkInfo* info, std::span<const std::byte>* records) {
  ChunkRecord chunk;
  if (!ParseChunk(content, &chunk)) return Error(offset, "Chunk record too short for its fields");
  info->message_start_time = chunk.start_time;
  info->message_end_time = chunk.end_time;
  info->chunk_start_offset = offset;
  info->chunk_length = mcap::kRecordPrefixSize + content.size();
  info->compression = chunk.compression;
  info->compressed_size = chunk.records.size();
  info->uncompressed_size = chunk.uncompressed_size;

  if (chunk.compression.empty()) {
    if (chunk.records.size() != chunk.uncompressed_size) {
      return Error(offset, "uncompressed Chunk holds " + std::to_string(chunk.records.size()) +
                               " bytes but declares uncompressed_size " +
                               std::to_string(chunk.uncompressed_size));
    }
    *records = chunk.records;
  } else if (chunk.compression == "zstd") {
    if (chunk.uncompressed_size > options_.max_chunk_uncompressed_size) {
      return Error(offset, "Chunk declares uncompressed_size " +
                               std::to_string(chunk.uncompressed_size) +
                               ", above the reader's limit of " +
                               std::to_string(options_.max_chunk_uncompressed_size));
    }
    const auto size = static_cast<std::size_t>(chunk.uncompressed_size);
    if (chunk.records.empty() && size == 0) {
      *records = {};
    } else {
      // Check the size in the zstd frame headers before allocating for it.
      bool known = false;
      uint64_t framed = 0;
      if (!ZstdContentSize(chunk.records, &framed, &known)) {
        return Error(offset, "Chunk records are not valid zstd data");
      }
      if (known && framed != chunk.uncompressed_size) {
        return Error(offset, "zstd data decompresses to " + std::to_string(framed) +
                                 " bytes but the Chunk declares " + std::to_string(size));
      }
      chunk_buffer_.resize(size);
      const std::size_t n =
          ZSTD_decompress(chunk_buffer_.data(), size, chunk.records.data(), chunk.records.size());
      if (ZSTD_isError(n)) {
        return Error(offset, std::string("zstd decompression failed: ") + ZSTD_getErrorName(n));
      }
      if (n != size) {
        return Error(offset, "zstd data decompressed to " + std::to_string(n) +
                                 " bytes but the Chunk declares " + std::to_string(size));
      }
      *records = std::span<const std::byte>(chunk_buffer_.data(), size);
    }
  } else {
    return Error(offset, "unsupported Chunk compression '" + chunk.compression +
                             "' (liftsim reads zstd and uncompressed chunks)");
  }

  if (options_.verify_crcs && chunk.uncompressed_crc != 0) {
    const uint32_t actual = Crc32(*records);
    if (actual != chunk.uncompressed_crc) {
      return Error(offset, "Chunk CRC mismatch: record says " + Hex32(chunk.uncompressed_crc) +
                               ", uncompressed records give " + Hex32(actual));
    }
  }
  return {};
}

McapStatus McapReader::ReadChunkRecords(uint64_t chunk_offset, std::span<const std::byte> records,
                                        const Callback* callback, McapScanResult* result) {
  for (uint64_t at = 0;;) {
    RecordView rec;
    const RecordRead read = ReadRecordAt(records, 0, at, &rec);
    if (read == RecordRead::kEnd) return {};
    const std::string where = " at offset " + std::to_string(at) + " of its records";
    if (read == RecordRead::kIncomplete) {
      return Error(chunk_offset, "Chunk has an incomplete record" + where);
    }
    switch (rec.opcode) {
      case mcap::kSchema: {
        McapSchema schema;
        if (!ParseSchema(rec.content, &schema)) {
          return Error(chunk_offset, "Schema record too short" + where);
        }
        if (McapStatus s = AddSchema(chunk_offset, std::move(schema)); !s.ok()) return s;
        break;
      }
      case mcap::kChannel: {
        McapChannel channel;
        if (!ParseChannel(rec.content, &channel)) {
          return Error(chunk_offset, "Channel record too short" + where);
        }
        if (McapStatus s = AddChannel(chunk_offset, std::move(channel)); !s.ok()) return s;
        break;
      }
      case mcap::kMessage: {
        McapMessageView message;
        if (!ParseMessage(rec.content, &message)) {
          return Error(chunk_offset, "Message record too short" + where);
        }
        if (channels_.count(message.channel_id) == 0) {
          return Error(chunk_offset, "Message on channel " + std::to_string(message.channel_id) +
                                         " before any Channel record for it" + where);
        }
        message.record_offset = at;
        message.chunk_offset = chunk_offset;
        ++result->message_count;
        if (callback != nullptr) (*callback)(message);
        break;
      }
      case mcap::kHeader:
      case mcap::kFooter:
      case mcap::kChunk:
      case mcap::kMessageIndex:
      case mcap::kChunkIndex:
      case mcap::kAttachment:
      case mcap::kAttachmentIndex:
      case mcap::kStatistics:
      case mcap::kMetadata:
      case mcap::kMetadataIndex:
      case mcap::kSummaryOffset:
      case mcap::kDataEnd:
        return Error(chunk_offset,
                     RecordName(rec.opcode) + " is not allowed inside a Chunk" + where);
      default:
        break;  // unknown record types are skipped
    }
    at = rec.end();
  }
}

McapScanResult McapReader::Scan(bool collect_structure, const Callback* callback) {
  McapScanResult result;
  auto fail = [&](McapStatus status) {
    result.status = std::move(status);
    return result;
  };
  auto stop_truncated = [&](uint64_t at, const std::string& why) {
    result.truncated = true;
    result.truncated_at = at;
    if (collect_structure) {
      truncated_ = true;
      truncated_at_ = at;
      warnings_.push_back("MCAP file '" + name_ + "' is truncated at offset " + std::to_string(at) +
                          " (" + why + "); every complete record before it was read");
    }
    return result;
  };

  for (uint64_t at = data_start_;;) {
    RecordView rec;
    const RecordRead read = ReadRecordAt(bytes_, 0, at, &rec);
    if (read == RecordRead::kEnd) return stop_truncated(at, "the file ends without DataEnd");
    if (read == RecordRead::kIncomplete) {
      return stop_truncated(at, "the last record is incomplete");
    }
    // Opcode 0 is never written; a run of zeros is the unwritten tail of a crashed recording.
    if (rec.opcode == 0) return stop_truncated(at, "zero bytes where a record should start");

    const std::string bad = RecordName(rec.opcode) + " too short for its fields";
    switch (rec.opcode) {
      case mcap::kSchema: {
        McapSchema schema;
        if (!ParseSchema(rec.content, &schema)) return fail(Error(at, bad));
        if (McapStatus s = AddSchema(at, std::move(schema)); !s.ok()) return fail(s);
        break;
      }
      case mcap::kChannel: {
        McapChannel channel;
        if (!ParseChannel(rec.content, &channel)) return fail(Error(at, bad));
        if (McapStatus s = AddChannel(at, std::move(channel)); !s.ok()) return fail(s);
        break;
      }
      case mcap::kMessage: {
        McapMessageView message;
        if (!ParseMessage(rec.content, &message)) return fail(Error(at, bad));
        if (channels_.count(message.channel_id) == 0) {
          return fail(Error(at, "Message on channel " + std::to_string(message.channel_id) +
                                    " before any Channel record for it"));
        }
        message.record_offset = at;
        ++result.message_count;
        if (callback != nullptr) (*callback)(message);
        break;
      }
      case mcap::kChunk: {
        McapChunkInfo info;
        std::span<const std::byte> records;
        if (McapStatus s = DecodeChunk(at, rec.content, &info, &records); !s.ok()) return fail(s);
        if (McapStatus s = ReadChunkRecords(at, records, callback, &result); !s.ok()) {
          return fail(s);
        }
        ++result.chunk_count;
        result.compressions.insert(info.compression);
        if (collect_structure) chunks_.push_back(std::move(info));
        break;
      }
      case mcap::kMetadata: {
        McapMetadata metadata;
        if (!ParseMetadata(rec.content, &metadata)) return fail(Error(at, bad));
        if (collect_structure) metadata_.push_back(std::move(metadata));
        break;
      }
      case mcap::kAttachment: {
        AttachmentRecord attachment;
        if (!ParseAttachment(rec.content, &attachment)) return fail(Error(at, bad));
        attachment.info.offset = at;
        attachment.info.length = rec.end() - at;
        if (collect_structure) attachments_.push_back(std::move(attachment.info));
        break;
      }
      case mcap::kDataEnd: {
        ByteReader r(rec.content);
        uint32_t data_crc = 0;
        if (!r.U32(&data_crc)) return fail(Error(at, bad));
        if (options_.verify_crcs && data_crc != 0) {
          const uint32_t actual = Crc32(bytes_.first(at));
          if (actual != data_crc) {
            return fail(Error(at, "data section CRC mismatch: DataEnd says " + Hex32(data_crc) +
                                      ", bytes 0.." + std::to_string(at) + " give " +
                                      Hex32(actual)));
          }
        }
        result.reached_data_end = true;
        return result;
      }
      case mcap::kHeader:
        return fail(Error(at, "second Header record"));
      case mcap::kFooter:
        // A Footer without DataEnd: not what the spec asks for, but the data section is over.
        result.reached_data_end = true;
        return result;
      default:
        break;  // MessageIndex (rebuilt from chunks when needed), summary records, unknown types
    }
    at = rec.end();
  }
}

McapScanResult McapReader::ForEachMessage(const Callback& callback, McapMessageSource source) {
  if (bytes_.empty() || data_start_ == 0) {
    McapScanResult result;
    result.status = {"MCAP reader for '" + name_ + "' has no open file"};
    return result;
  }
  if (source == McapMessageSource::kLinearScan) return Scan(/*collect_structure=*/false, &callback);

  McapScanResult result;
  if (!summary_present_) {
    result.status = {"MCAP file '" + name_ + "' has no summary, so no chunk index to read by"};
    return result;
  }
  for (const McapChunkInfo& index : chunks_) {
    const uint64_t at = index.chunk_start_offset;
    RecordView rec;
    // LoadSummary checked that the chunk lies inside the data section.
    if (ReadRecordAt(bytes_.first(at + index.chunk_length), 0, at, &rec) != RecordRead::kOk ||
        rec.opcode != mcap::kChunk || rec.end() != at + index.chunk_length) {
      result.status = Error(at, "ChunkIndex does not point at a Chunk record of length " +
                                    std::to_string(index.chunk_length));
      return result;
    }
    McapChunkInfo info;
    std::span<const std::byte> records;
    if (McapStatus s = DecodeChunk(at, rec.content, &info, &records); !s.ok()) {
      result.status = s;
      return result;
    }
    if (info.compression != index.compression || info.compressed_size != index.compressed_size ||
        info.uncompressed_size != index.uncompressed_size) {
      result.status = Error(at,
                            "Chunk record disagrees with its ChunkIndex (compression, "
                            "compressed or uncompressed size)");
      return result;
    }
    if (McapStatus s = ReadChunkRecords(at, records, &callback, &result); !s.ok()) {
      result.status = s;
      return result;
    }
    ++result.chunk_count;
    result.compressions.insert(info.compression);
  }
  return result;
}

McapStatus McapReader::ReadAttachment(const McapAttachmentInfo& attachment,
                                      std::vector<std::byte>* data) {
  const uint64_t at = attachment.offset;
  RecordView rec;
  if (at < data_start_ || attachment.length > bytes_.size() ||
      at > bytes_.size() - attachment.length ||
      ReadRecordAt(bytes_.first(at + attachment.length), 0, at, &rec) != RecordRead::kOk ||
      rec.opcode != mcap::kAttachment || rec.end() != at + attachment.length) {
    return Error(at, "no Attachment record of length " + std::to_string(attachment.length) +
                         " for '" + attachment.name + "'");
  }
  AttachmentRecord parsed;
  if (!ParseAttachment(rec.content, &parsed)) {
    return Error(at, "Attachment record too short for its fields");
  }
  if (options_.verify_crcs && parsed.crc != 0) {
    const uint32_t actual = Crc32(rec.content.first(parsed.crc_covered));
    if (actual != parsed.crc) {
      return Error(at, "Attachment CRC mismatch: record says " + Hex32(parsed.crc) +
                           ", its fields give " + Hex32(actual));
    }
  }
  data->assign(parsed.data.begin(), parsed.data.end());
  return {};
}

}  // namespace liftsim::replay
