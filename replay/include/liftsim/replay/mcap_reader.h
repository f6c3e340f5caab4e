// McapReader: reads MCAP files (https://mcap.dev/spec), written by McapWriter or by other tools.
//
// Open() maps the file, checks the magic and the Header, then takes the file's structure
// (schemas, channels, statistics, chunk indexes, metadata, attachments) from the summary section
// when the Footer points at a valid one, or else from a linear scan of the data section. The scan
// is the crash-recovery path: every complete record before a truncated tail is used, and the
// truncation is reported (truncated(), warnings()), not treated as an error.
//
// The reader is built for untrusted bytes: every length is bounds-checked against its record and
// the file, and malformed input yields an McapStatus whose message names the file, the offset and
// what was expected. Chunks are zstd or uncompressed; their CRCs are verified. After an error,
// whatever was read before it stays available (schemas, channels, ..., messages already
// delivered): a partial result. Only a file without a readable Header gives nothing.
//
// Not thread safe: use one reader per thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "liftsim/replay/mcap_types.h"

namespace liftsim::replay {

// Outcome of a read operation: ok, or an error message (file, offset, what was expected).
struct McapStatus {
  std::string error;
  bool ok() const { return error.empty(); }
};

struct McapReaderOptions {
  bool verify_crcs = true;  // chunk, attachment, summary and data section CRCs (when non-zero)
  // Upper bound on a chunk's declared uncompressed size, so corrupt input cannot make the reader
  // allocate without bound.
  uint64_t max_chunk_uncompressed_size = uint64_t{1} << 30;
};

enum class McapMessageSource {
  kLinearScan,  // every record of the data section in file order; works without a summary
  kChunkIndex,  // seek to each chunk listed in the summary's Chunk Index records (file order)
};

// What a pass over the messages saw.
struct McapScanResult {
  McapStatus status;
  uint64_t message_count = 0;  // messages delivered
  uint64_t chunk_count = 0;
  std::set<std::string> compressions;  // chunk compression fields seen; "" is uncompressed
  bool reached_data_end = false;       // kLinearScan: the DataEnd record was found
  bool truncated = false;              // kLinearScan: the file ends before DataEnd
  uint64_t truncated_at = 0;           // offset of the first incomplete or missing record
};

class McapReader {
 public:
  McapReader();
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  // Opens a file (memory-mapped, read only). Truncation is not an error (see truncated()).
  McapStatus Open(const std::string& path, const McapReaderOptions& options = {});
  // Reads from a copy of `bytes`; `name` stands for the file name in messages.
  McapStatus OpenBuffer(std::span<const std::byte> bytes, const std::string& name = "<memory>",
                        const McapReaderOptions& options = {});

  const std::string& name() const { return name_; }
  uint64_t file_size() const { return bytes_.size(); }
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }

  // True when schemas, channels, etc. came from the summary section (else from a linear scan).
  bool summary_present() const { return summary_present_; }
  // Open() scanned linearly and found the file cut short (no DataEnd, or a partial record).
  bool truncated() const { return truncated_; }
  uint64_t truncated_at() const { return truncated_at_; }
  // Non-fatal findings: truncation, an unusable summary that was replaced by a scan, etc.
  const std::vector<std::string>& warnings() const { return warnings_; }

  const std::map<uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const std::vector<McapMetadata>& metadata() const { return metadata_; }
  const std::vector<McapAttachmentInfo>& attachments() const { return attachments_; }
  // Chunk indexes from the summary, or chunks found by the scan, in file order.
  const std::vector<McapChunkInfo>& chunks() const { return chunks_; }
  // The Statistics record, when the summary has one.
  const std::optional<McapStatistics>& statistics() const { return statistics_; }

  // Delivers every message in file order. Stops at the first error and returns it in the
  // result's status; messages delivered before it stay delivered (a partial result). Channels
  // and schemas found in the data section during a linear scan are added to channels()/schemas().
  McapScanResult ForEachMessage(const std::function<void(const McapMessageView&)>& callback,
                                McapMessageSource source = McapMessageSource::kLinearScan);

  // Reads an attachment's data, checking the record and its CRC.
  McapStatus ReadAttachment(const McapAttachmentInfo& attachment, std::vector<std::byte>* data);

 private:
  struct Mapping;
  using Callback = std::function<void(const McapMessageView&)>;

  void Reset();
  void ResetStructure();
  McapStatus Load();
  McapStatus LoadHeader();
  McapStatus LoadSummary(uint64_t footer_offset);
  // Walks the data section from the first record after the Header to DataEnd or the end of the
  // file. With collect_structure it also records chunks, metadata, attachments and truncation.
  McapScanResult Scan(bool collect_structure, const Callback* callback);
  McapStatus DecodeChunk(uint64_t offset, std::span<const std::byte> content, McapChunkInfo* info,
                         std::span<const std::byte>* records);
  McapStatus ReadChunkRecords(uint64_t chunk_offset, std::span<const std::byte> records,
                              const Callback* callback, McapScanResult* result);
  McapStatus AddSchema(uint64_t offset, McapSchema schema);
  McapStatus AddChannel(uint64_t offset, McapChannel channel);
  McapStatus Error(uint64_t offset, const std::string& what) const;

  McapReaderOptions options_;
  std::string name_;
  std::unique_ptr<Mapping> mapping_;
  std::vector<std::byte> buffer_;  // OpenBuffer's copy
  std::span<const std::byte> bytes_;
  uint64_t data_start_ = 0;  // first record after the Header

  std::string profile_;
  std::string library_;
  bool summary_present_ = false;
  bool truncated_ = false;
  uint64_t truncated_at_ = 0;
  std::vector<std::string> warnings_;
  std::map<uint16_t, McapSchema> schemas_;
  std::map<uint16_t, McapChannel> channels_;
  std::vector<McapMetadata> metadata_;
  std::vector<McapAttachmentInfo> attachments_;
  std::vector<McapChunkInfo> chunks_;
  std::optional<McapStatistics> statistics_;
  std::vector<std::byte> chunk_buffer_;  // decompressed chunk records, reused
};

}  // namespace liftsim::replay
