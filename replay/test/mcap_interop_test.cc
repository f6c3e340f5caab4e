// Interoperability: files from McapWriter must open in Foxglove's TypeScript reader (@mcap/core),
// both indexed (summary, chunk and message indexes, summary CRC) and streamed (chunk CRCs).
// tests/interop/mcap_js/read_mcap.mjs does the reading and prints JSON; this test compares it with
// what was written. It fails (never skips) when node or the npm packages are missing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "liftsim/replay/mcap_reader.h"
#include "liftsim/replay/mcap_writer.h"
#include "mcap_test_util.h"

namespace liftsim::replay {
namespace {

using testing::ReadFileBytes;
using testing::TempPath;
using testing::WriteFileBytes;
using testing::WriteSampleFile;

constexpr const char* kSetupHint =
    "run scripts/setup (it runs `npm ci --prefix tests/interop/mcap_js`)";

struct NodeResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Checks that node and the npm packages are there; returns an explanation when they are not.
std::string MissingTools() {
  const std::string node = LIFTSIM_NODE_EXECUTABLE;
  if (node.empty() || node.find("NOTFOUND") != std::string::npos ||
      !std::filesystem::exists(node)) {
    return std::string("node (Node.js) was not found when CMake configured; install it and ") +
           kSetupHint;
  }
  const std::filesystem::path dir = LIFTSIM_MCAP_JS_DIR;
  for (const char* package : {"@mcap/core", "fzstd", "@foxglove/crc"}) {
    if (!std::filesystem::exists(dir / "node_modules" / package / "package.json")) {
      return "npm package " + std::string(package) + " is missing from " +
             (dir / "node_modules").string() + "; " + kSetupHint;
    }
  }
  return {};
}

NodeResult RunReadMcap(const std::string& mcap_path) {
  const std::string script = std::string(LIFTSIM_MCAP_JS_DIR) + "/read_mcap.mjs";
  const std::string err_path = TempPath("node_stderr.txt");
  for (const std::string& s : {mcap_path, script, err_path}) {
    EXPECT_EQ(s.find('\''), std::string::npos) << "cannot quote " << s;
  }
  const std::string command = "'" + std::string(LIFTSIM_NODE_EXECUTABLE) + "' '" + script + "' '" +
                              mcap_path + "' 2>'" + err_path + "'";
  NodeResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    result.err = "popen failed for: " + command;
    return result;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
    result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  result.err = text.str();
  return result;
}

// Reads `path` with @mcap/core and compares with the sample and with liftsim's own reader.
void CheckWithMcapCore(const std::string& path, const testing::SampleFile& sample,
                       const std::string& compression) {
  const NodeResult node = RunReadMcap(path);
  ASSERT_EQ(node.exit_code, 0) << "read_mcap.mjs failed:\n" << node.err << node.out;
  const nlohmann::json j = nlohmann::json::parse(node.out);

  McapReader reader;
  ASSERT_TRUE(reader.Open(path).ok());
  std::map<std::string, int> counts;
  for (const auto& m : sample.messages)
    ++counts[reader.channels().at(m.channel_id).topic];

  for (const char* mode : {"indexed", "stream"}) {
    SCOPED_TRACE(mode);
    const nlohmann::json& r = j.at(mode);
    EXPECT_EQ(r["library"], "liftsim");
    EXPECT_EQ(r["profile"], "");
    ASSERT_EQ(r["channels"].size(), 3u);
    EXPECT_EQ(r["channels"][0]["topic"], "/crane/state");
    EXPECT_EQ(r["channels"][0]["messageEncoding"], "cdr");
    EXPECT_EQ(r["channels"][0]["schemaName"], "liftsim::CraneState");
    EXPECT_EQ(r["channels"][0]["schemaEncoding"], "omgidl");
    EXPECT_EQ(r["channels"][0]["metadata"]["qos"], "reliable");
    EXPECT_EQ(r["channels"][1]["topic"], "/can/rx");
    EXPECT_EQ(r["channels"][1]["messageEncoding"], "x-liftsim-can-frame");
    EXPECT_EQ(r["channels"][1]["schemaId"], 0);
    EXPECT_EQ(r["channels"][1]["schemaName"], "");
    EXPECT_EQ(r["channels"][2]["topic"], "/instructor/command");
    EXPECT_EQ(r["channels"][2]["schemaName"], "liftsim::Command");
    EXPECT_EQ(r["messageCount"], sample.messages.size());
    for (const auto& [topic, count] : counts)
      EXPECT_EQ(r["messageCounts"][topic], count) << topic;
    EXPECT_EQ(r["startTime"], std::to_string(sample.messages.front().log_time));
    EXPECT_EQ(r["endTime"], std::to_string(sample.messages.back().log_time));
    EXPECT_EQ(r["chunkCount"], reader.chunks().size());
    ASSERT_EQ(r["metadata"].size(), 1u);
    EXPECT_EQ(r["metadata"][0]["name"], "session");
    EXPECT_EQ(r["metadata"][0]["metadata"]["seed"], "42");
    ASSERT_EQ(r["attachments"].size(), 1u);
    EXPECT_EQ(r["attachments"][0]["name"], "scenario.yaml");
    EXPECT_EQ(r["attachments"][0]["mediaType"], "application/yaml");
    EXPECT_EQ(r["attachments"][0]["size"], sample.scenario_text.size());
  }
  const nlohmann::json& indexed = j["indexed"];
  EXPECT_EQ(indexed["compressions"], nlohmann::json::array({compression}));
  EXPECT_EQ(indexed["dataSectionCrcOk"], true);
  EXPECT_EQ(indexed["statistics"]["messageCount"], sample.messages.size());
  EXPECT_EQ(indexed["statistics"]["schemaCount"], 2);
  EXPECT_EQ(indexed["statistics"]["channelCount"], 3);
  EXPECT_EQ(indexed["statistics"]["chunkCount"], reader.chunks().size());
  // The stream reader saw every summary record type liftsim writes.
  const nlohmann::json& records = j["stream"]["recordCounts"];
  for (const char* type : {"Header", "Schema", "Channel", "Message", "MessageIndex", "Metadata",
                           "Attachment", "DataEnd", "Statistics", "ChunkIndex", "AttachmentIndex",
                           "MetadataIndex", "SummaryOffset", "Footer"}) {
    EXPECT_TRUE(records.contains(type)) << type;
  }
}

McapWriterOptions SmallChunks(McapCompression compression) {
  McapWriterOptions options;
  options.chunk_size = 8192;
  options.compression = compression;
  return options;
}

class McapInteropTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string missing = MissingTools();
    ASSERT_TRUE(missing.empty()) << missing;
  }
};

TEST_F(McapInteropTest, ZstdFileReadsInMcapCoreIndexedAndStreamed) {
  const std::string path = TempPath("interop_zstd.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(McapCompression::kZstd), 3000);
  CheckWithMcapCore(path, sample, "zstd");
}

TEST_F(McapInteropTest, UncompressedFileReadsInMcapCoreIndexedAndStreamed) {
  const std::string path = TempPath("interop_none.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(McapCompression::kNone), 1000);
  CheckWithMcapCore(path, sample, "");
}

TEST_F(McapInteropTest, FileWithoutMessagesReadsInMcapCore) {
  const std::string path = TempPath("interop_empty.mcap");
  auto writer = McapWriter::Open(path);
  writer->AddChannel(0, "/idle", "json");
  writer->Close();
  const NodeResult node = RunReadMcap(path);
  ASSERT_EQ(node.exit_code, 0) << node.err;
  const nlohmann::json j = nlohmann::json::parse(node.out);
  EXPECT_EQ(j["indexed"]["messageCount"], 0);
  EXPECT_EQ(j["stream"]["channels"][0]["topic"], "/idle");
}

// The harness must be able to fail: a corrupted chunk is rejected by @mcap/core.
TEST_F(McapInteropTest, CorruptedChunkIsRejectedByMcapCore) {
  const std::string path = TempPath("interop_corrupt.mcap");
  WriteSampleFile(path, SmallChunks(McapCompression::kNone), 500);
  McapReader reader;
  ASSERT_TRUE(reader.Open(path).ok());
  const McapChunkInfo chunk = reader.chunks().at(1);
  auto bytes = ReadFileBytes(path);
  bytes[chunk.chunk_start_offset + chunk.chunk_length - 1] ^= std::byte{0x01};  // last data byte
  WriteFileBytes(path, bytes);
  const NodeResult node = RunReadMcap(path);
  EXPECT_NE(node.exit_code, 0);
  EXPECT_NE(node.err.find("CRC"), std::string::npos) << node.err;
}

}  // namespace
}  // namespace liftsim::replay
