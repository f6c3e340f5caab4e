// McapWriter: writes MCAP files (https://mcap.dev/spec) with zstd-compressed, indexed chunks and a
// full summary section, so that standard MCAP tooling (Foxglove, `mcap` CLI) opens them.
//
// Layout: magic, Header, data section (Schema and Channel records as soon as they are added,
// Chunks each followed by one MessageIndex per channel, Metadata, Attachments), DataEnd with the
// data section CRC, summary (Schema, Channel, Statistics, ChunkIndex, AttachmentIndex,
// MetadataIndex groups), one SummaryOffset per group, Footer, magic.
//
// Crash tolerance: everything before the open chunk is a sequence of complete records, so a reader
// can recover every closed chunk of a file whose summary was never written. Flush() closes the
// open chunk; call it on a timer to bound what a crash can lose.
//
// Thread safety: all public methods lock one internal std::mutex, so the writer may be shared by
// several threads (e.g. a DDS writer thread and the recorder pump thread). It is not meant for the
// real-time thread: it allocates, compresses and does file I/O.
//
// Errors: I/O failures throw std::runtime_error naming the file and the reason; misuse (unknown
// channel or schema id, use after Close) throws std::invalid_argument or std::logic_error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "liftsim/replay/mcap_types.h"

namespace liftsim::replay {

namespace detail {
struct McapWriterState;  // defined in mcap_writer.cc
}  // namespace detail

struct McapWriterOptions {
  std::string profile;              // Header profile; "" = no well-known profile
  std::string library = "liftsim";  // Header library
  // A chunk is closed once its uncompressed records reach this many bytes.
  uint64_t chunk_size = uint64_t{256} * 1024;
  McapCompression compression = McapCompression::kZstd;
  int zstd_level = 3;
};

class McapWriter {
 public:
  // Creates (truncates) `path` and writes the magic and the Header. Throws std::runtime_error
  // ("cannot open MCAP file '<path>' for writing: <reason>") on failure.
  static std::unique_ptr<McapWriter> Open(const std::string& path,
                                          const McapWriterOptions& options = {});

  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  // Calls Close(); an error there is printed to stderr, since a destructor must not throw.
  ~McapWriter();

  // Registers a schema and writes its record into the data section. Returns its id (1, 2, ...).
  uint16_t AddSchema(std::string_view name, std::string_view encoding, std::string_view data);

  // Registers a channel and writes its record into the data section. `schema_id` is 0 (no schema)
  // or an id returned by AddSchema. Returns the channel id (1, 2, ...).
  uint16_t AddChannel(uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                      const std::map<std::string, std::string>& metadata = {});

  // Appends a message to the open chunk; closes the chunk when it reaches options.chunk_size.
  void WriteMessage(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                    uint64_t publish_time_ns, std::span<const std::byte> data);

  // Writes a Metadata record (outside chunks) and indexes it in the summary.
  void AddMetadata(std::string_view name, const std::map<std::string, std::string>& metadata);

  // Writes an Attachment record (outside chunks, with its CRC) and indexes it in the summary.
  void AddAttachment(std::string_view name, std::string_view media_type, uint64_t log_time_ns,
                     uint64_t create_time_ns, std::span<const std::byte> data);

  // Closes the open chunk (if it has messages), writes its message indexes and hands everything
  // to the OS (fflush, not fsync: it protects against a crash of the process, not of the host).
  void Flush();

  // Writes the open chunk, DataEnd, the summary, the footer and the closing magic, then closes
  // the file. Idempotent; the writer accepts no records afterwards.
  void Close();

  const std::string& path() const { return path_; }

 private:
  McapWriter(std::string path, const McapWriterOptions& options);

  std::string path_;
  std::unique_ptr<detail::McapWriterState> state_;
};

}  // namespace liftsim::replay
