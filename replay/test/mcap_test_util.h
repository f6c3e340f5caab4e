// Shared helpers for the MCAP tests: temporary files, sample recordings, and a tiny independent
// little-endian encoder/decoder so tests can check bytes without trusting the code under test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "liftsim/replay/mcap_types.h"
#include "liftsim/replay/mcap_writer.h"

namespace liftsim::replay::testing {

// A unique path under the gtest temporary directory (tests may run in parallel processes).
std::string TempPath(const std::string& stem);

std::vector<std::byte> ReadFileBytes(const std::string& path);
void WriteFileBytes(const std::string& path, std::span<const std::byte> bytes);

uint16_t LeU16(std::span<const std::byte> b, std::size_t at);
uint32_t LeU32(std::span<const std::byte> b, std::size_t at);
uint64_t LeU64(std::span<const std::byte> b, std::size_t at);
void PutLeU32(std::vector<std::byte>* b, std::size_t at, uint32_t v);
void PutLeU64(std::vector<std::byte>* b, std::size_t at, uint64_t v);

std::span<const std::byte> AsBytes(std::string_view s);

struct SampleMessage {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::vector<std::byte> data;

  bool operator==(const SampleMessage&) const = default;
};

struct SampleFile {
  std::vector<SampleMessage> messages;  // in write order
  uint16_t state_channel = 0;           // "/crane/state", cdr, schema liftsim::CraneState
  uint16_t can_channel = 0;             // "/can/rx", no schema
  uint16_t command_channel = 0;         // "/instructor/command", cdr, schema liftsim::Command
  std::map<std::string, std::string> session_metadata;
  std::string scenario_text;  // attachment "scenario.yaml"
};

inline constexpr std::string_view kCraneStateIdl =
    "module liftsim {\n  @final struct CraneState { double hook_z; double slew; };\n};\n";
inline constexpr std::string_view kCommandIdl =
    "module liftsim {\n  @final struct Command { uint32 kind; double value; };\n};\n";

// Writes a recording with three channels, `count` messages of varied sizes (100 Hz from t = 1 s,
// deterministic pseudo-random payloads), one Metadata record and one Attachment.
SampleFile WriteSampleFile(const std::string& path, const McapWriterOptions& options, int count);

// Reads every message of a valid file with the liftsim reader (gtest failure on error).
std::vector<SampleMessage> ReadAllMessages(const std::string& path);

}  // namespace liftsim::replay::testing
