// McapInfo: what an MCAP file holds, from a full read (like `mcap info`, but counted by actually
// reading every message and cross-checked against the file's Statistics record).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "liftsim/replay/mcap_reader.h"

namespace liftsim::replay {

struct McapChannelInfo {
  uint16_t id = 0;
  std::string topic;
  std::string message_encoding;
  std::string schema_name;  // "" when the channel has no schema
  std::string schema_encoding;
  uint64_t message_count = 0;   // counted by reading the messages
  uint64_t first_log_time = 0;  // 0 when the channel has no messages
  uint64_t last_log_time = 0;
};

struct McapInfo {
  std::string path;
  uint64_t file_size = 0;
  std::string profile;
  std::string library;
  std::vector<McapChannelInfo> channels;  // by channel id
  uint64_t message_count = 0;
  uint64_t start_time = 0;  // earliest message log time; 0 without messages
  uint64_t end_time = 0;    // latest message log time
  uint64_t chunk_count = 0;
  std::string compression;  // chunk compressions seen, e.g. "zstd", "none", "none, zstd"
  bool summary_present = false;
  bool truncated = false;
  std::vector<std::string> metadata_names;
  std::vector<std::string> attachment_names;
  // Reader warnings (truncation, ignored summary) and disagreements between the messages read and
  // the Statistics / Chunk Index records. Empty for a healthy file.
  std::vector<std::string> warnings;
};

// Reads `path` completely into *info. On error *info holds what was read before the error.
McapStatus ReadMcapInfo(const std::string& path, McapInfo* info);

// A readable report in the spirit of `mcap info`: file facts, then one line per channel (id,
// topic, message count, schema name [encoding], message encoding, first/last log time in s).
std::string FormatInfoText(const McapInfo& info);

nlohmann::json InfoToJson(const McapInfo& info);

}  // namespace liftsim::replay
