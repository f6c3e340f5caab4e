// Byte-level checks of the files McapWriter produces, against the MCAP specification. These parse
// the bytes with the small independent helpers in this file, not with McapReader.
#include "liftsim/replay/mcap_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zstd.h>

#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/replay/crc32.h"
#include "liftsim/replay/mcap_reader.h"
#include "mcap_test_util.h"

namespace liftsim::replay {
namespace {

using testing::AsBytes;
using ::testing::HasSubstr;
using testing::LeU16;
using testing::LeU32;
using testing::LeU64;
using testing::ReadFileBytes;
using testing::TempPath;
using testing::WriteSampleFile;

constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

struct Rec {
  uint8_t op;
  std::size_t offset;
  std::span<const std::byte> content;
};

// Splits [begin, end) of `file` into records; fails the test if they do not tile it exactly.
std::vector<Rec> Records(std::span<const std::byte> file, std::size_t begin, std::size_t end) {
  std::vector<Rec> out;
  std::size_t at = begin;
  while (at < end) {
    EXPECT_LE(at + 9, end) << "record prefix past the end at " << at;
    if (at + 9 > end) break;
    const uint64_t len = LeU64(file, at + 1);
    EXPECT_LE(at + 9 + len, end) << "record content past the end at " << at;
    if (at + 9 + len > end) break;
    out.push_back({std::to_integer<uint8_t>(file[at]), at, file.subspan(at + 9, len)});
    at += 9 + len;
  }
  EXPECT_EQ(at, end);
  return out;
}

std::string Str(std::span<const std::byte> c, std::size_t* at) {
  const uint32_t n = LeU32(c, *at);
  std::string s(reinterpret_cast<const char*>(c.data() + *at + 4), n);
  *at += 4 + n;
  return s;
}

struct Footer {
  std::size_t offset;
  uint64_t summary_start;
  uint64_t summary_offset_start;
  uint32_t summary_crc;
};

Footer ReadFooter(std::span<const std::byte> file) {
  // The Footer is the last 1 + 8 + 20 bytes before the trailing magic.
  const std::size_t at = file.size() - 8 - (1 + 8 + 20);
  EXPECT_EQ(std::to_integer<uint8_t>(file[at]), 0x02);
  EXPECT_EQ(LeU64(file, at + 1), 20u);
  return {at, LeU64(file, at + 9), LeU64(file, at + 17), LeU32(file, at + 25)};
}

McapWriterOptions SmallChunks(McapCompression compression = McapCompression::kZstd) {
  McapWriterOptions options;
  options.chunk_size = 4096;
  options.compression = compression;
  return options;
}

TEST(McapWriterTest, StartsWithMagicAndHeader) {
  const std::string path = TempPath("header.mcap");
  McapWriterOptions options;
  options.profile = "x-liftsim";
  options.library = "liftsim 0.1.0";
  WriteSampleFile(path, options, 10);
  const auto file = ReadFileBytes(path);
  ASSERT_GT(file.size(), 64u);
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(std::to_integer<uint8_t>(file[i]), kMagic[i]) << i;
  EXPECT_EQ(std::to_integer<uint8_t>(file[8]), 0x01);  // Header opcode
  EXPECT_EQ(LeU64(file, 9), 4u + 9u + 4u + 13u);       // two u32-prefixed strings
  std::size_t at = 0;
  const auto content = std::span(file).subspan(17, LeU64(file, 9));
  EXPECT_EQ(Str(content, &at), "x-liftsim");
  EXPECT_EQ(Str(content, &at), "liftsim 0.1.0");
}

TEST(McapWriterTest, EndsWithFooterAndMagicAndValidSummaryCrc) {
  const std::string path = TempPath("footer.mcap");
  WriteSampleFile(path, SmallChunks(), 500);
  const auto file = ReadFileBytes(path);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(std::to_integer<uint8_t>(file[file.size() - 8 + i]), kMagic[i]) << i;
  }
  const Footer footer = ReadFooter(file);
  ASSERT_GT(footer.summary_start, 0u);
  ASSERT_GT(footer.summary_offset_start, footer.summary_start);
  ASSERT_LT(footer.summary_offset_start, footer.offset);
  // Summary CRC: from summary_start through the Footer's summary_offset_start field.
  const std::size_t covered = footer.offset + 1 + 8 + 8 + 8 - footer.summary_start;
  EXPECT_EQ(footer.summary_crc, Crc32(std::span(file).subspan(footer.summary_start, covered)));
}

TEST(McapWriterTest, DataEndCarriesDataSectionCrcAndPrecedesSummary) {
  const std::string path = TempPath("dataend.mcap");
  WriteSampleFile(path, SmallChunks(), 300);
  const auto file = ReadFileBytes(path);
  const Footer footer = ReadFooter(file);
  const std::size_t data_end = footer.summary_start - 13;
  EXPECT_EQ(std::to_integer<uint8_t>(file[data_end]), 0x0F);
  EXPECT_EQ(LeU64(file, data_end + 1), 4u);
  // The data section CRC covers every byte before DataEnd, leading magic and Header included
  // (what the reference writers do; the TypeScript interop test checks it independently too).
  EXPECT_EQ(LeU32(file, data_end + 9), Crc32(std::span(file).first(data_end)));
  // And the records from the Header to DataEnd tile the data section exactly.
  const auto records = Records(file, 8, data_end + 13);
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records.front().op, 0x01);
  EXPECT_EQ(records.back().op, 0x0F);
}

TEST(McapWriterTest, SummaryIsGroupedByOpcodeAndSummaryOffsetsPointAtTheGroups) {
  const std::string path = TempPath("summary.mcap");
  WriteSampleFile(path, SmallChunks(), 400);
  const auto file = ReadFileBytes(path);
  const Footer footer = ReadFooter(file);
  const auto summary = Records(file, footer.summary_start, footer.summary_offset_start);
  const auto offsets = Records(file, footer.summary_offset_start, footer.offset);

  // Groups in the order Schema, Channel, Statistics, ChunkIndex, AttachmentIndex, MetadataIndex.
  std::vector<uint8_t> group_order;
  for (const Rec& r : summary) {
    if (group_order.empty() || group_order.back() != r.op) group_order.push_back(r.op);
  }
  EXPECT_EQ(group_order, (std::vector<uint8_t>{0x03, 0x04, 0x0B, 0x08, 0x0A, 0x0D}));

  ASSERT_EQ(offsets.size(), group_order.size());
  uint64_t expected_start = footer.summary_start;
  for (std::size_t g = 0; g < offsets.size(); ++g) {
    const Rec& so = offsets[g];
    EXPECT_EQ(so.op, 0x0E);
    ASSERT_EQ(so.content.size(), 17u);
    const uint8_t group_opcode = std::to_integer<uint8_t>(so.content[0]);
    const uint64_t start = LeU64(so.content, 1);
    const uint64_t length = LeU64(so.content, 9);
    EXPECT_EQ(group_opcode, group_order[g]);
    EXPECT_EQ(start, expected_start);  // groups are contiguous and cover the summary
    for (const Rec& r : Records(file, start, start + length))
      EXPECT_EQ(r.op, group_opcode);
    expected_start = start + length;
  }
  EXPECT_EQ(expected_start, footer.summary_offset_start);
}

// Decompresses a Chunk record's content; returns the records and checks size and CRC.
std::vector<std::byte> ChunkRecords(std::span<const std::byte> c, std::string* compression) {
  const uint64_t uncompressed_size = LeU64(c, 16);
  const uint32_t crc = LeU32(c, 24);
  std::size_t at = 28;
  *compression = Str(c, &at);
  const uint64_t n = LeU64(c, at);
  EXPECT_EQ(at + 8 + n, c.size());
  const auto payload = c.subspan(at + 8, n);
  std::vector<std::byte> records(uncompressed_size);
  if (compression->empty()) {
    EXPECT_EQ(n, uncompressed_size);
    records.assign(payload.begin(), payload.end());
  } else {
    EXPECT_EQ(*compression, "zstd");
    const std::size_t got =
        ZSTD_decompress(records.data(), records.size(), payload.data(), payload.size());
    EXPECT_FALSE(ZSTD_isError(got));
    EXPECT_EQ(got, uncompressed_size);
  }
  EXPECT_EQ(Crc32(records), crc);
  return records;
}

void CheckChunksAndIndexes(McapCompression compression) {
  const std::string path = TempPath("chunks.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(compression), 600);
  const auto file = ReadFileBytes(path);
  const Footer footer = ReadFooter(file);
  const auto data = Records(file, 8, footer.summary_start);
  const auto summary = Records(file, footer.summary_start, footer.summary_offset_start);

  // Chunk Index records, in order.
  std::vector<Rec> chunk_indexes;
  for (const Rec& r : summary) {
    if (r.op == 0x08) chunk_indexes.push_back(r);
  }

  std::size_t chunk_number = 0;
  std::size_t messages_seen = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i].op == 0x05) ADD_FAILURE() << "message outside a chunk at " << data[i].offset;
    if (data[i].op != 0x06) continue;
    const Rec& chunk = data[i];
    ASSERT_LT(chunk_number, chunk_indexes.size());
    const auto ci = chunk_indexes[chunk_number++].content;
    std::string chunk_compression;
    const auto records = ChunkRecords(chunk.content, &chunk_compression);
    EXPECT_EQ(chunk_compression, compression == McapCompression::kZstd ? "zstd" : "");

    // Messages inside, with their times.
    std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> expected_index;
    uint64_t start = UINT64_MAX, end = 0;
    for (const Rec& r : Records(records, 0, records.size())) {
      ASSERT_EQ(r.op, 0x05) << "only messages inside liftsim chunks";
      const uint16_t channel = LeU16(r.content, 0);
      const uint64_t log_time = LeU64(r.content, 6);
      const auto& m = sample.messages[messages_seen++];
      EXPECT_EQ(channel, m.channel_id);
      EXPECT_EQ(LeU32(r.content, 2), m.sequence);
      EXPECT_EQ(log_time, m.log_time);
      EXPECT_EQ(LeU64(r.content, 14), m.publish_time);
      EXPECT_TRUE(
          std::equal(r.content.begin() + 22, r.content.end(), m.data.begin(), m.data.end()));
      expected_index[channel].push_back({log_time, r.offset});
      start = std::min(start, log_time);
      end = std::max(end, log_time);
    }
    EXPECT_EQ(LeU64(chunk.content, 0), start);
    EXPECT_EQ(LeU64(chunk.content, 8), end);
    // A chunk closes once it reaches the threshold, so only the last one may be smaller.
    if (chunk_number < chunk_indexes.size()) {
      EXPECT_GE(records.size(), 4096u);
    }
    EXPECT_LT(records.size(), 4096u + 400u);

    // One MessageIndex per channel right after the chunk, matching the messages.
    std::map<uint16_t, std::size_t> index_offsets;
    std::size_t j = i + 1;
    for (; j < data.size() && data[j].op == 0x07; ++j) {
      const auto c = data[j].content;
      const uint16_t channel = LeU16(c, 0);
      const uint32_t bytes = LeU32(c, 2);
      ASSERT_EQ(bytes % 16, 0u);
      ASSERT_EQ(c.size(), 6u + bytes);
      std::vector<std::pair<uint64_t, uint64_t>> entries;
      for (uint32_t k = 0; k < bytes; k += 16) {
        entries.push_back({LeU64(c, 6 + k), LeU64(c, 14 + k)});
      }
      EXPECT_EQ(entries, expected_index[channel]) << "channel " << channel;
      index_offsets[channel] = data[j].offset;
    }
    EXPECT_EQ(index_offsets.size(), expected_index.size());

    // The Chunk Index describes this chunk and its message indexes.
    EXPECT_EQ(LeU64(ci, 0), start);
    EXPECT_EQ(LeU64(ci, 8), end);
    EXPECT_EQ(LeU64(ci, 16), chunk.offset);
    EXPECT_EQ(LeU64(ci, 24), 9 + chunk.content.size());
    const uint32_t map_bytes = LeU32(ci, 32);
    ASSERT_EQ(map_bytes, 10u * index_offsets.size());
    std::map<uint16_t, std::size_t> indexed;
    for (uint32_t k = 0; k < map_bytes; k += 10)
      indexed[LeU16(ci, 36 + k)] = LeU64(ci, 38 + k);
    EXPECT_EQ(indexed, index_offsets);
    std::size_t at = 36 + map_bytes;
    const uint64_t message_index_length = LeU64(ci, at);
    const std::size_t after_indexes = j < data.size() ? data[j].offset : footer.summary_start;
    EXPECT_EQ(message_index_length, after_indexes - data[i + 1].offset);
    at += 8;
    EXPECT_EQ(Str(ci, &at), chunk_compression);
    std::size_t name_at = 28;
    Str(chunk.content, &name_at);
    EXPECT_EQ(LeU64(ci, at), LeU64(chunk.content, name_at));  // compressed size
    EXPECT_EQ(LeU64(ci, at + 8), records.size());             // uncompressed size
  }
  EXPECT_EQ(chunk_number, chunk_indexes.size());
  EXPECT_GE(chunk_number, 5u);
  EXPECT_EQ(messages_seen, sample.messages.size());
}

TEST(McapWriterTest, ZstdChunksMessageIndexesAndChunkIndexesAgree) {
  CheckChunksAndIndexes(McapCompression::kZstd);
}

TEST(McapWriterTest, UncompressedChunksMessageIndexesAndChunkIndexesAgree) {
  CheckChunksAndIndexes(McapCompression::kNone);
}

TEST(McapWriterTest, SchemaChannelMetadataAttachmentAndStatisticsRecords) {
  const std::string path = TempPath("records.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(), 250);
  const auto file = ReadFileBytes(path);
  const Footer footer = ReadFooter(file);
  const auto data = Records(file, 8, footer.summary_start);

  // Schema and Channel records come before the first chunk.
  std::size_t first_chunk = data.size();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i].op == 0x06) {
      first_chunk = i;
      break;
    }
  }
  std::vector<uint8_t> before;
  for (std::size_t i = 0; i < first_chunk; ++i)
    before.push_back(data[i].op);
  EXPECT_EQ(before, (std::vector<uint8_t>{0x01, 0x03, 0x03, 0x04, 0x04, 0x04, 0x0C, 0x09}));

  {  // Schema 1
    const auto c = data[1].content;
    std::size_t at = 2;
    EXPECT_EQ(LeU16(c, 0), 1u);
    EXPECT_EQ(Str(c, &at), "liftsim::CraneState");
    EXPECT_EQ(Str(c, &at), "omgidl");
    EXPECT_EQ(Str(c, &at), testing::kCraneStateIdl);
    EXPECT_EQ(at, c.size());
  }
  {  // Channel 1: id, schema id, topic, encoding, metadata map (u32 byte length, then pairs)
    const auto c = data[3].content;
    EXPECT_EQ(LeU16(c, 0), sample.state_channel);
    EXPECT_EQ(LeU16(c, 2), 1u);
    std::size_t at = 4;
    EXPECT_EQ(Str(c, &at), "/crane/state");
    EXPECT_EQ(Str(c, &at), "cdr");
    const uint32_t map_bytes = LeU32(c, at);
    EXPECT_EQ(map_bytes, (4 + 3 + 4 + 8) + (4 + 7 + 4 + 3));
    at += 4;
    EXPECT_EQ(Str(c, &at), "qos");
    EXPECT_EQ(Str(c, &at), "reliable");
    EXPECT_EQ(Str(c, &at), "rate_hz");
    EXPECT_EQ(Str(c, &at), "100");
    EXPECT_EQ(at, c.size());
    EXPECT_EQ(LeU16(data[4].content, 2), 0u);  // /can/rx has no schema
  }
  {  // Metadata
    const auto c = data[6].content;
    std::size_t at = 0;
    EXPECT_EQ(Str(c, &at), "session");
    at += 4;
    std::map<std::string, std::string> m;
    while (at < c.size()) {
      std::string k = Str(c, &at);
      m[k] = Str(c, &at);
    }
    EXPECT_EQ(m, sample.session_metadata);
  }
  {  // Attachment: times, name, media type, u64-prefixed data, CRC of the preceding content
    const auto c = data[7].content;
    EXPECT_EQ(LeU64(c, 0), 1'000'000'000u);
    EXPECT_EQ(LeU64(c, 8), 0u);
    std::size_t at = 16;
    EXPECT_EQ(Str(c, &at), "scenario.yaml");
    EXPECT_EQ(Str(c, &at), "application/yaml");
    const uint64_t n = LeU64(c, at);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(c.data() + at + 8), n),
              sample.scenario_text);
    at += 8 + n;
    ASSERT_EQ(at + 4, c.size());
    EXPECT_EQ(LeU32(c, at), Crc32(c.first(at)));
  }

  // Statistics in the summary.
  const auto summary = Records(file, footer.summary_start, footer.summary_offset_start);
  std::size_t stats_count = 0;
  for (const Rec& r : summary) {
    if (r.op != 0x0B) continue;
    ++stats_count;
    const auto c = r.content;
    EXPECT_EQ(LeU64(c, 0), 250u);  // messages
    EXPECT_EQ(LeU16(c, 8), 2u);    // schemas
    EXPECT_EQ(LeU32(c, 10), 3u);   // channels
    EXPECT_EQ(LeU32(c, 14), 1u);   // attachments
    EXPECT_EQ(LeU32(c, 18), 1u);   // metadata
    std::size_t chunks = 0;
    for (const Rec& d : data)
      chunks += d.op == 0x06;
    EXPECT_EQ(LeU32(c, 22), chunks);
    EXPECT_EQ(LeU64(c, 26), sample.messages.front().log_time);
    EXPECT_EQ(LeU64(c, 34), sample.messages.back().log_time);
    const uint32_t map_bytes = LeU32(c, 42);
    ASSERT_EQ(map_bytes, 30u);
    std::map<uint16_t, uint64_t> counts;
    for (uint32_t k = 0; k < map_bytes; k += 10)
      counts[LeU16(c, 46 + k)] = LeU64(c, 48 + k);
    EXPECT_EQ(counts, (std::map<uint16_t, uint64_t>{{sample.state_channel, 150},
                                                    {sample.can_channel, 50},
                                                    {sample.command_channel, 50}}));
  }
  EXPECT_EQ(stats_count, 1u);
}

TEST(McapWriterTest, FileWithoutMessagesIsValid) {
  const std::string path = TempPath("empty.mcap");
  McapWriter::Open(path)->Close();
  const auto file = ReadFileBytes(path);
  // magic, Header(""/"liftsim"), DataEnd, Statistics, SummaryOffset, Footer, magic
  const Footer footer = ReadFooter(file);
  EXPECT_EQ(footer.summary_start, 8u + 9 + 4 + 4 + 7 + 13);
  const auto summary = Records(file, footer.summary_start, footer.summary_offset_start);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].op, 0x0B);
  McapReader reader;
  ASSERT_TRUE(reader.Open(path).ok());
  EXPECT_EQ(reader.ForEachMessage([](const McapMessageView&) {}).message_count, 0u);
}

TEST(McapWriterTest, FlushClosesTheChunkSoAReaderSeesItBeforeClose) {
  const std::string path = TempPath("flush.mcap");
  auto writer = McapWriter::Open(path);
  const uint16_t channel = writer->AddChannel(0, "/can/rx", "x-liftsim-can-frame");
  const std::string payload = "frame";
  for (uint32_t i = 0; i < 3; ++i)
    writer->WriteMessage(channel, i, 10 + i, 10 + i, AsBytes(payload));
  writer->Flush();
  writer->WriteMessage(channel, 3, 20, 20, AsBytes(payload));  // stays in the open chunk

  McapReader reader;
  const McapStatus open = reader.Open(path);
  ASSERT_TRUE(open.ok()) << open.error;
  EXPECT_FALSE(reader.summary_present());
  EXPECT_TRUE(reader.truncated());
  std::vector<uint32_t> sequences;
  const auto scan =
      reader.ForEachMessage([&](const McapMessageView& m) { sequences.push_back(m.sequence); });
  EXPECT_TRUE(scan.status.ok()) << scan.status.error;
  EXPECT_EQ(sequences, (std::vector<uint32_t>{0, 1, 2}));

  writer->Close();
  EXPECT_EQ(testing::ReadAllMessages(path).size(), 4u);
}

TEST(McapWriterTest, CloseIsIdempotentAndLaterWritesAreRejected) {
  const std::string path = TempPath("close.mcap");
  auto writer = McapWriter::Open(path);
  const uint16_t channel = writer->AddChannel(0, "/t", "json");
  writer->Close();
  const auto size = ReadFileBytes(path).size();
  writer->Close();
  EXPECT_EQ(ReadFileBytes(path).size(), size);
  EXPECT_THROW(writer->WriteMessage(channel, 0, 0, 0, {}), std::logic_error);
  EXPECT_THROW(writer->AddChannel(0, "/u", "json"), std::logic_error);
  EXPECT_THROW(writer->Flush(), std::logic_error);
}

TEST(McapWriterTest, MisuseIsReportedWithTheIdAndFile) {
  const std::string path = TempPath("misuse.mcap");
  auto writer = McapWriter::Open(path);
  try {
    writer->WriteMessage(7, 0, 0, 0, {});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown channel id 7"));
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  EXPECT_THROW(writer->AddChannel(3, "/t", "cdr"), std::invalid_argument);
}

TEST(McapWriterTest, OpenFailureNamesTheFileAndTheReason) {
  const std::string path = "/nonexistent-dir-liftsim/x.mcap";
  try {
    McapWriter::Open(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
  }
}

TEST(McapWriterTest, ConcurrentWritersFromTwoThreadsProduceAConsistentFile) {
  const std::string path = TempPath("threads.mcap");
  McapWriterOptions options;
  options.chunk_size = 8192;
  auto writer = McapWriter::Open(path, options);
  const uint16_t a = writer->AddChannel(0, "/dds", "x-test");
  const uint16_t b = writer->AddChannel(0, "/pump", "x-test");
  constexpr uint32_t kPerThread = 5000;
  auto run = [&](uint16_t channel) {
    for (uint32_t i = 0; i < kPerThread; ++i) {
      const uint64_t t = 1000 + i;
      writer->WriteMessage(channel, i, t, t, AsBytes("0123456789abcdef"));
      if (i % 1000 == 999) writer->Flush();
    }
  };
  std::thread ta(run, a);
  std::thread tb(run, b);
  ta.join();
  tb.join();
  writer->Close();

  std::map<uint16_t, uint32_t> next;
  for (const auto& m : testing::ReadAllMessages(path)) {
    EXPECT_EQ(m.sequence, next[m.channel_id]++);  // per-thread order survives interleaving
  }
  EXPECT_EQ(next[a], kPerThread);
  EXPECT_EQ(next[b], kPerThread);
}

}  // namespace
}  // namespace liftsim::replay
