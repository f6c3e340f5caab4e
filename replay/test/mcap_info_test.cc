#include "liftsim/replay/mcap_info.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "liftsim/replay/crc32.h"
#include "liftsim/replay/mcap_writer.h"
#include "mcap_test_util.h"

namespace liftsim::replay {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using testing::LeU64;
using testing::PutLeU32;
using testing::PutLeU64;
using testing::ReadFileBytes;
using testing::TempPath;
using testing::WriteFileBytes;
using testing::WriteSampleFile;

McapWriterOptions SmallChunks() {
  McapWriterOptions options;
  options.chunk_size = 4096;
  options.profile = "x-liftsim";
  return options;
}

TEST(McapInfoTest, CountsEveryChannelByReadingTheMessages) {
  const std::string path = TempPath("info.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(), 1000);
  McapInfo info;
  const McapStatus status = ReadMcapInfo(path, &info);
  ASSERT_TRUE(status.ok()) << status.error;
  EXPECT_EQ(info.profile, "x-liftsim");
  EXPECT_EQ(info.library, "liftsim");
  EXPECT_TRUE(info.summary_present);
  EXPECT_FALSE(info.truncated);
  EXPECT_TRUE(info.warnings.empty()) << info.warnings.front();
  EXPECT_EQ(info.message_count, 1000u);
  EXPECT_EQ(info.start_time, 1'000'000'000u);
  EXPECT_EQ(info.end_time, 1'000'000'000ull + 999ull * 10'000'000ull);
  EXPECT_GE(info.chunk_count, 5u);
  EXPECT_EQ(info.compression, "zstd");
  EXPECT_EQ(info.metadata_names, (std::vector<std::string>{"session"}));
  EXPECT_EQ(info.attachment_names, (std::vector<std::string>{"scenario.yaml"}));

  ASSERT_EQ(info.channels.size(), 3u);
  const McapChannelInfo& state = info.channels[0];
  EXPECT_EQ(state.id, sample.state_channel);
  EXPECT_EQ(state.topic, "/crane/state");
  EXPECT_EQ(state.message_encoding, "cdr");
  EXPECT_EQ(state.schema_name, "liftsim::CraneState");
  EXPECT_EQ(state.schema_encoding, "omgidl");
  EXPECT_EQ(state.message_count, 600u);
  EXPECT_EQ(state.first_log_time, 1'000'000'000u);
  EXPECT_EQ(state.last_log_time, 1'000'000'000ull + 997ull * 10'000'000ull);  // i = 997: i % 5 == 2
  const McapChannelInfo& can = info.channels[1];
  EXPECT_EQ(can.topic, "/can/rx");
  EXPECT_EQ(can.schema_name, "");
  EXPECT_EQ(can.message_count, 200u);
  EXPECT_EQ(can.first_log_time, 1'030'000'000u);
  EXPECT_EQ(info.channels[2].message_count, 200u);
}

TEST(McapInfoTest, ReportsAStatisticsRecordThatDisagreesWithTheMessages) {
  const std::string path = TempPath("badstats.mcap");
  WriteSampleFile(path, SmallChunks(), 300);
  auto bytes = ReadFileBytes(path);
  const std::size_t footer = bytes.size() - 8 - 29;
  const uint64_t summary_start = LeU64(bytes, footer + 9);
  // Find the Statistics record in the summary and add one to its message_count; clear the
  // summary CRC (0 = not available) so the summary is still used.
  std::size_t at = summary_start;
  while (std::to_integer<uint8_t>(bytes[at]) != 0x0B)
    at += 9 + LeU64(bytes, at + 1);
  PutLeU64(&bytes, at + 9, LeU64(bytes, at + 9) + 1);
  PutLeU32(&bytes, footer + 25, 0);
  WriteFileBytes(path, bytes);

  McapInfo info;
  ASSERT_TRUE(ReadMcapInfo(path, &info).ok());
  EXPECT_TRUE(info.summary_present);
  EXPECT_EQ(info.message_count, 300u);
  EXPECT_THAT(
      info.warnings,
      Contains(HasSubstr("Statistics message_count is 301 but reading the file gives 300")));
}

TEST(McapInfoTest, TruncatedRecordingIsReadAndFlagged) {
  const std::string path = TempPath("crash.mcap");
  McapWriterOptions options = SmallChunks();
  options.compression = McapCompression::kNone;
  WriteSampleFile(path, options, 500);
  auto bytes = ReadFileBytes(path);
  bytes.resize(bytes.size() * 2 / 3);  // lost the summary and part of the data
  WriteFileBytes(path, bytes);

  McapInfo info;
  const McapStatus status = ReadMcapInfo(path, &info);
  ASSERT_TRUE(status.ok()) << status.error;
  EXPECT_FALSE(info.summary_present);
  EXPECT_TRUE(info.truncated);
  EXPECT_EQ(info.compression, "none");
  EXPECT_GT(info.message_count, 200u);
  EXPECT_LT(info.message_count, 500u);
  EXPECT_THAT(info.warnings, Contains(HasSubstr("truncated at offset")));
  EXPECT_THAT(FormatInfoText(info), HasSubstr("truncated:   yes"));
}

TEST(McapInfoTest, ErrorsAreReturnedWithWhatWasRead) {
  McapInfo info;
  const McapStatus status = ReadMcapInfo("/nonexistent-liftsim/none.mcap", &info);
  EXPECT_THAT(status.error, HasSubstr("/nonexistent-liftsim/none.mcap"));
  EXPECT_EQ(info.message_count, 0u);
}

TEST(McapInfoTest, TextReportHasOneLinePerChannel) {
  const std::string path = TempPath("text.mcap");
  WriteSampleFile(path, SmallChunks(), 100);
  McapInfo info;
  ASSERT_TRUE(ReadMcapInfo(path, &info).ok());
  const std::string text = FormatInfoText(info);
  EXPECT_THAT(text, HasSubstr("library:     liftsim\n"));
  EXPECT_THAT(text, HasSubstr("messages:    100\n"));
  EXPECT_THAT(text, HasSubstr("start:       1.000000000 s\n"));
  EXPECT_THAT(text, HasSubstr("duration:    0.990000000 s\n"));
  EXPECT_THAT(text, HasSubstr("chunks:      "));
  EXPECT_THAT(
      text, ::testing::ContainsRegex("1  /crane/state +60  liftsim::CraneState \\[omgidl\\]  cdr +"
                                     "1\\.000000000  1\\.970000000"));
  EXPECT_THAT(text, ::testing::ContainsRegex("2  /can/rx +20  \\(none\\) +x-liftsim-can-frame"));
  EXPECT_THAT(text, HasSubstr("metadata:    session\n"));
  EXPECT_THAT(text, HasSubstr("attachments: scenario.yaml\n"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("warning")));
}

TEST(McapInfoTest, JsonCarriesTheSameFacts) {
  const std::string path = TempPath("json.mcap");
  WriteSampleFile(path, SmallChunks(), 50);
  McapInfo info;
  ASSERT_TRUE(ReadMcapInfo(path, &info).ok());
  const nlohmann::json j = InfoToJson(info);
  EXPECT_EQ(j["message_count"], 50);
  EXPECT_EQ(j["profile"], "x-liftsim");
  EXPECT_EQ(j["summary_present"], true);
  EXPECT_EQ(j["compression"], "zstd");
  EXPECT_EQ(j["start_time_ns"].get<uint64_t>(), 1'000'000'000u);
  ASSERT_EQ(j["channels"].size(), 3u);
  EXPECT_EQ(j["channels"][0]["topic"], "/crane/state");
  EXPECT_EQ(j["channels"][0]["schema_name"], "liftsim::CraneState");
  EXPECT_EQ(j["channels"][0]["message_count"], 30);
  EXPECT_EQ(j["attachments"][0], "scenario.yaml");
  EXPECT_TRUE(j["warnings"].empty());
  // Round-trips through text.
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

}  // namespace
}  // namespace liftsim::replay
