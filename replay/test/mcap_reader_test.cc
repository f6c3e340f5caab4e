#include "liftsim/replay/mcap_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "liftsim/replay/crc32.h"
#include "liftsim/replay/mcap_writer.h"
#include "mcap_test_util.h"

namespace liftsim::replay {
namespace {

using testing::AsBytes;
using ::testing::HasSubstr;
using testing::LeU32;
using testing::LeU64;
using testing::PutLeU32;
using testing::PutLeU64;
using testing::ReadFileBytes;
using testing::SampleMessage;
using testing::TempPath;
using testing::WriteFileBytes;
using testing::WriteSampleFile;

McapWriterOptions SmallChunks(McapCompression compression = McapCompression::kZstd) {
  McapWriterOptions options;
  options.chunk_size = 2048;
  options.compression = compression;
  return options;
}

std::vector<SampleMessage> Collect(McapReader& reader, McapScanResult* result,
                                   McapMessageSource source = McapMessageSource::kLinearScan) {
  std::vector<SampleMessage> out;
  *result = reader.ForEachMessage(
      [&](const McapMessageView& m) {
        out.push_back({m.channel_id, m.sequence, m.log_time, m.publish_time,
                       std::vector<std::byte>(m.data.begin(), m.data.end())});
      },
      source);
  return out;
}

void CheckRoundTrip(McapCompression compression) {
  const std::string path = TempPath("roundtrip.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(compression), 2000);
  McapReader reader;
  const McapStatus open = reader.Open(path);
  ASSERT_TRUE(open.ok()) << open.error;
  EXPECT_TRUE(reader.summary_present());
  EXPECT_FALSE(reader.truncated());
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_EQ(reader.library(), "liftsim");
  EXPECT_EQ(reader.profile(), "");

  ASSERT_EQ(reader.schemas().size(), 2u);
  EXPECT_EQ(reader.schemas().at(1),
            (McapSchema{1, "liftsim::CraneState", "omgidl", std::string(testing::kCraneStateIdl)}));
  ASSERT_EQ(reader.channels().size(), 3u);
  const McapChannel& state = reader.channels().at(sample.state_channel);
  EXPECT_EQ(state.topic, "/crane/state");
  EXPECT_EQ(state.message_encoding, "cdr");
  EXPECT_EQ(state.schema_id, 1);
  EXPECT_EQ(state.metadata,
            (std::map<std::string, std::string>{{"qos", "reliable"}, {"rate_hz", "100"}}));
  EXPECT_EQ(reader.channels().at(sample.can_channel).schema_id, 0);

  ASSERT_EQ(reader.metadata().size(), 1u);
  EXPECT_EQ(reader.metadata()[0].name, "session");
  EXPECT_EQ(reader.metadata()[0].metadata, sample.session_metadata);
  ASSERT_EQ(reader.attachments().size(), 1u);
  EXPECT_EQ(reader.attachments()[0].name, "scenario.yaml");
  EXPECT_EQ(reader.attachments()[0].media_type, "application/yaml");
  std::vector<std::byte> attachment;
  ASSERT_TRUE(reader.ReadAttachment(reader.attachments()[0], &attachment).ok());
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(attachment.data()), attachment.size()),
            sample.scenario_text);

  ASSERT_TRUE(reader.statistics().has_value());
  EXPECT_EQ(reader.statistics()->message_count, 2000u);
  EXPECT_GE(reader.chunks().size(), 10u);
  EXPECT_EQ(reader.statistics()->chunk_count, reader.chunks().size());

  McapScanResult linear;
  const auto by_scan = Collect(reader, &linear);
  ASSERT_TRUE(linear.status.ok()) << linear.status.error;
  EXPECT_TRUE(linear.reached_data_end);
  EXPECT_EQ(linear.chunk_count, reader.chunks().size());
  EXPECT_EQ(linear.compressions,
            (std::set<std::string>{compression == McapCompression::kZstd ? "zstd" : ""}));
  EXPECT_TRUE(by_scan == sample.messages);

  McapScanResult indexed;
  const auto by_index = Collect(reader, &indexed, McapMessageSource::kChunkIndex);
  ASSERT_TRUE(indexed.status.ok()) << indexed.status.error;
  EXPECT_TRUE(by_index == sample.messages);
}

TEST(McapReaderTest, RoundTripZstdManyMessagesSeveralChunksAndChannels) {
  CheckRoundTrip(McapCompression::kZstd);
}

TEST(McapReaderTest, RoundTripUncompressed) {
  CheckRoundTrip(McapCompression::kNone);
}

TEST(McapReaderTest, LinearScanWithoutSummaryFindsTheSameStructure) {
  const std::string path = TempPath("nosummary.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(), 700);
  McapReader with_summary;
  ASSERT_TRUE(with_summary.Open(path).ok());
  // Cut the file right after DataEnd: the summary and footer are gone, the data section is whole.
  auto bytes = ReadFileBytes(path);
  const uint64_t summary_start = LeU64(bytes, bytes.size() - 8 - 20);
  bytes.resize(summary_start);
  McapReader reader;
  const McapStatus open = reader.OpenBuffer(bytes, "cut.mcap");
  ASSERT_TRUE(open.ok()) << open.error;
  EXPECT_FALSE(reader.summary_present());
  EXPECT_FALSE(reader.truncated());  // DataEnd is there
  EXPECT_EQ(reader.schemas(), with_summary.schemas());
  EXPECT_EQ(reader.channels(), with_summary.channels());
  ASSERT_EQ(reader.chunks().size(), with_summary.chunks().size());
  for (std::size_t i = 0; i < reader.chunks().size(); ++i) {
    EXPECT_EQ(reader.chunks()[i].chunk_start_offset, with_summary.chunks()[i].chunk_start_offset);
    EXPECT_EQ(reader.chunks()[i].chunk_length, with_summary.chunks()[i].chunk_length);
    EXPECT_EQ(reader.chunks()[i].compressed_size, with_summary.chunks()[i].compressed_size);
  }
  ASSERT_EQ(reader.metadata().size(), 1u);
  EXPECT_EQ(reader.metadata()[0].metadata, sample.session_metadata);
  ASSERT_EQ(reader.attachments().size(), 1u);
  EXPECT_EQ(reader.attachments()[0].offset, with_summary.attachments()[0].offset);
  EXPECT_EQ(reader.attachments()[0].length, with_summary.attachments()[0].length);
  McapScanResult scan;
  EXPECT_TRUE(Collect(reader, &scan) == sample.messages);
  EXPECT_TRUE(scan.status.ok());
  EXPECT_EQ(reader.ForEachMessage([](const McapMessageView&) {}, McapMessageSource::kChunkIndex)
                .status.ok(),
            false);  // no summary, no chunk index
}

TEST(McapReaderTest, RecoversEveryCompleteChunkOfAFileTruncatedInTheLastChunk) {
  const std::string path = TempPath("truncated.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(), 1500);
  McapReader full;
  ASSERT_TRUE(full.Open(path).ok());
  const McapChunkInfo last = full.chunks().back();
  // Messages in chunks before the last one.
  std::size_t expected = 0;
  full.ForEachMessage(
      [&](const McapMessageView& m) { expected += m.chunk_offset < last.chunk_start_offset; });
  ASSERT_GT(expected, 1000u);
  ASSERT_LT(expected, sample.messages.size());

  auto bytes = ReadFileBytes(path);
  bytes.resize(last.chunk_start_offset + last.chunk_length / 2);
  const std::string cut = TempPath("truncated_cut.mcap");
  WriteFileBytes(cut, bytes);

  McapReader reader;
  const McapStatus open = reader.Open(cut);
  ASSERT_TRUE(open.ok()) << open.error;  // truncation is reported, not an error
  EXPECT_FALSE(reader.summary_present());
  EXPECT_TRUE(reader.truncated());
  EXPECT_EQ(reader.truncated_at(), last.chunk_start_offset);
  EXPECT_THAT(reader.warnings(),
              ::testing::Contains(
                  HasSubstr("truncated at offset " + std::to_string(last.chunk_start_offset))));
  EXPECT_EQ(reader.channels().size(), 3u);
  EXPECT_EQ(reader.chunks().size(), full.chunks().size() - 1);
  McapScanResult scan;
  const auto messages = Collect(reader, &scan);
  EXPECT_TRUE(scan.status.ok()) << scan.status.error;
  EXPECT_TRUE(scan.truncated);
  ASSERT_EQ(messages.size(), expected);
  EXPECT_TRUE(std::equal(messages.begin(), messages.end(), sample.messages.begin()));
}

TEST(McapReaderTest, EveryTruncationLengthRecoversExactlyTheCompleteChunks) {
  const std::string path = TempPath("cuts.mcap");
  WriteSampleFile(path, SmallChunks(), 200);
  const auto bytes = ReadFileBytes(path);
  McapReader full;
  ASSERT_TRUE(full.OpenBuffer(bytes).ok());
  std::map<uint64_t, std::size_t> per_chunk;
  full.ForEachMessage([&](const McapMessageView& m) { ++per_chunk[m.chunk_offset]; });
  std::vector<std::pair<uint64_t, std::size_t>> chunk_ends;  // (chunk end, messages up to it)
  std::size_t total = 0;
  for (const McapChunkInfo& c : full.chunks()) {
    total += per_chunk[c.chunk_start_offset];
    chunk_ends.push_back({c.chunk_start_offset + c.chunk_length, total});
  }
  ASSERT_GE(chunk_ends.size(), 5u);

  for (std::size_t size = 0; size < bytes.size(); size += 5) {
    McapReader reader;
    const std::span<const std::byte> prefix(bytes.data(), size);
    const McapStatus open = reader.OpenBuffer(prefix);
    if (size < 8 + 9 + 4 + 4 + 7) {  // not even a whole Header: nothing to recover
      EXPECT_FALSE(open.ok());
      continue;
    }
    ASSERT_TRUE(open.ok()) << "size " << size << ": " << open.error;
    std::size_t expected = 0;
    for (const auto& [end, count] : chunk_ends) {
      if (end <= size) expected = count;
    }
    std::size_t got = 0;
    const auto scan = reader.ForEachMessage([&](const McapMessageView&) { ++got; });
    ASSERT_TRUE(scan.status.ok()) << "size " << size << ": " << scan.status.error;
    ASSERT_EQ(got, expected) << "size " << size;
    EXPECT_TRUE(scan.truncated || scan.reached_data_end);
  }
}

TEST(McapReaderTest, ZeroFilledTailAfterACrashIsATruncation) {
  const std::string path = TempPath("zerotail.mcap");
  WriteSampleFile(path, SmallChunks(), 400);
  McapReader full;
  ASSERT_TRUE(full.Open(path).ok());
  const McapChunkInfo last = full.chunks().back();
  auto bytes = ReadFileBytes(path);
  bytes.resize(last.chunk_start_offset);
  bytes.resize(bytes.size() + 8192, std::byte{0});  // blocks allocated but never written
  McapReader reader;
  ASSERT_TRUE(reader.OpenBuffer(bytes).ok());
  EXPECT_TRUE(reader.truncated());
  EXPECT_EQ(reader.truncated_at(), last.chunk_start_offset);
  EXPECT_EQ(reader.chunks().size(), full.chunks().size() - 1);
}

// Flips a byte inside the first message's data of chunk `n` of an uncompressed file.
std::vector<std::byte> CorruptChunkRecords(const std::vector<std::byte>& bytes,
                                           const McapChunkInfo& chunk) {
  auto out = bytes;
  const std::size_t records = chunk.chunk_start_offset + chunk.chunk_length - chunk.compressed_size;
  out[records + 9 + 22] ^= std::byte{0x40};  // first Message record, first data byte
  return out;
}

TEST(McapReaderTest, DetectsAChunkCrcMismatchAndNamesFileAndOffset) {
  const std::string path = TempPath("crc.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(McapCompression::kNone), 800);
  McapReader good;
  ASSERT_TRUE(good.Open(path).ok());
  const McapChunkInfo bad_chunk = good.chunks()[3];
  const auto bytes = CorruptChunkRecords(ReadFileBytes(path), bad_chunk);

  for (const McapMessageSource source :
       {McapMessageSource::kLinearScan, McapMessageSource::kChunkIndex}) {
    McapReader reader;
    ASSERT_TRUE(reader.OpenBuffer(bytes, "corrupt.mcap").ok());
    McapScanResult scan;
    const auto messages = Collect(reader, &scan, source);
    ASSERT_FALSE(scan.status.ok());
    EXPECT_THAT(scan.status.error, HasSubstr("'corrupt.mcap'"));
    EXPECT_THAT(scan.status.error,
                HasSubstr("at offset " + std::to_string(bad_chunk.chunk_start_offset)));
    EXPECT_THAT(scan.status.error, HasSubstr("Chunk CRC mismatch"));
    // Messages of the three good chunks before it were delivered (a partial result).
    EXPECT_EQ(scan.chunk_count, 3u);
    ASSERT_GT(messages.size(), 0u);
    EXPECT_TRUE(std::equal(messages.begin(), messages.end(), sample.messages.begin()));
  }

  // With CRC checks off the corrupt byte goes through.
  McapReader lenient;
  McapReaderOptions options;
  options.verify_crcs = false;
  ASSERT_TRUE(lenient.OpenBuffer(bytes, "corrupt.mcap", options).ok());
  EXPECT_TRUE(lenient.ForEachMessage([](const McapMessageView&) {}).status.ok());
}

TEST(McapReaderTest, DetectsACorruptedCrcFieldOfAZstdChunk) {
  const std::string path = TempPath("crcfield.mcap");
  WriteSampleFile(path, SmallChunks(), 500);
  McapReader good;
  ASSERT_TRUE(good.Open(path).ok());
  const McapChunkInfo chunk = good.chunks()[1];
  auto bytes = ReadFileBytes(path);
  const std::size_t crc_at = chunk.chunk_start_offset + 9 + 24;
  PutLeU32(&bytes, crc_at, LeU32(bytes, crc_at) ^ 1u);
  McapReader reader;
  ASSERT_TRUE(reader.OpenBuffer(bytes, "crcfield.mcap").ok());
  const auto scan = reader.ForEachMessage([](const McapMessageView&) {});
  EXPECT_THAT(scan.status.error, HasSubstr("Chunk CRC mismatch"));
  EXPECT_THAT(scan.status.error, HasSubstr(std::to_string(chunk.chunk_start_offset)));
}

TEST(McapReaderTest, CorruptSummaryFallsBackToALinearScan) {
  const std::string path = TempPath("badsummary.mcap");
  const auto sample = WriteSampleFile(path, SmallChunks(), 600);
  auto bytes = ReadFileBytes(path);
  const uint64_t summary_start = LeU64(bytes, bytes.size() - 8 - 20);
  bytes[summary_start + 20] ^= std::byte{0x01};  // inside the first summary Schema record
  McapReader reader;
  const McapStatus open = reader.OpenBuffer(bytes, "badsummary.mcap");
  ASSERT_TRUE(open.ok()) << open.error;
  EXPECT_FALSE(reader.summary_present());
  EXPECT_THAT(reader.warnings(), ::testing::Contains(HasSubstr("summary CRC mismatch")));
  McapScanResult scan;
  EXPECT_TRUE(Collect(reader, &scan) == sample.messages);
  EXPECT_TRUE(scan.status.ok()) << scan.status.error;
}

TEST(McapReaderTest, DetectsADataSectionCrcMismatch) {
  const std::string path = TempPath("datacrc.mcap");
  WriteSampleFile(path, SmallChunks(), 100);
  McapReader good;
  ASSERT_TRUE(good.Open(path).ok());
  auto bytes = ReadFileBytes(path);
  // The attachment's data is covered by the data section CRC (and its own, checked on read).
  const McapAttachmentInfo a = good.attachments()[0];
  bytes[a.offset + a.length - 4 - 1] ^= std::byte{0x20};
  McapReader reader;
  ASSERT_TRUE(reader.OpenBuffer(bytes, "datacrc.mcap").ok());
  const auto scan = reader.ForEachMessage([](const McapMessageView&) {});
  EXPECT_THAT(scan.status.error, HasSubstr("data section CRC mismatch"));
  std::vector<std::byte> data;
  EXPECT_THAT(reader.ReadAttachment(reader.attachments()[0], &data).error,
              HasSubstr("Attachment CRC mismatch"));
}

TEST(McapReaderTest, ClearErrorsForFilesThatAreNotMcap) {
  McapReader reader;
  EXPECT_THAT(reader.Open("/nonexistent-liftsim/x.mcap").error,
              HasSubstr("cannot open MCAP file '/nonexistent-liftsim/x.mcap'"));
  const std::string empty = TempPath("empty.bin");
  WriteFileBytes(empty, {});
  EXPECT_THAT(reader.Open(empty).error, HasSubstr("file is empty"));
  const std::string text = TempPath("text.bin");
  WriteFileBytes(text, AsBytes("hello, this is not MCAP at all"));
  const McapStatus status = reader.Open(text);
  EXPECT_THAT(status.error, HasSubstr(text));
  EXPECT_THAT(status.error, HasSubstr("at offset 0"));
  EXPECT_THAT(status.error, HasSubstr("expected magic"));
  EXPECT_FALSE(reader.ForEachMessage([](const McapMessageView&) {}).status.ok());
}

// A hand-built file in the shapes other writers use: Schema and Channel records inside the chunk,
// a message outside any chunk, an unknown extension record, and no summary.
class ByteBuilder {
 public:
  ByteBuilder& U8(uint8_t v) { return Le(v, 1); }
  ByteBuilder& U16(uint16_t v) { return Le(v, 2); }
  ByteBuilder& U32(uint32_t v) { return Le(v, 4); }
  ByteBuilder& U64(uint64_t v) { return Le(v, 8); }
  ByteBuilder& Str(std::string_view s) {
    U32(static_cast<uint32_t>(s.size()));
    return Raw(AsBytes(s));
  }
  ByteBuilder& Raw(std::span<const std::byte> b) {
    bytes.insert(bytes.end(), b.begin(), b.end());
    return *this;
  }
  ByteBuilder& Record(uint8_t op, const ByteBuilder& content) {
    U8(op).U64(content.bytes.size());
    return Raw(content.bytes);
  }
  std::vector<std::byte> bytes;

 private:
  ByteBuilder& Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i)
      bytes.push_back(static_cast<std::byte>(v >> (8 * i)));
    return *this;
  }
};

ByteBuilder Message(uint16_t channel, uint32_t seq, uint64_t t, std::string_view data) {
  ByteBuilder m;
  m.U16(channel).U32(seq).U64(t).U64(t).Raw(AsBytes(data));
  return m;
}

std::vector<std::byte> ForeignFile(std::string_view compression_name) {
  ByteBuilder inner;
  inner.Record(0x03, ByteBuilder().U16(5).Str("pkg/Msg").Str("jsonschema").Str("{}"));
  inner.Record(0x04, ByteBuilder().U16(0).U16(5).Str("/json").Str("json").U32(0));
  inner.Record(0x05, Message(0, 1, 100, "{\"a\":1}"));
  inner.Record(0x05, Message(0, 2, 200, "{\"a\":2}"));
  ByteBuilder chunk;
  chunk.U64(100).U64(200).U64(inner.bytes.size()).U32(Crc32(inner.bytes)).Str(compression_name);
  chunk.U64(inner.bytes.size()).Raw(inner.bytes);

  ByteBuilder file;
  file.Raw(AsBytes(std::string_view("\x89MCAP0\r\n", 8)));
  file.Record(0x01, ByteBuilder().Str("").Str("handmade"));
  file.Record(0x06, chunk);
  file.Record(0x80, ByteBuilder().U64(0xDEADBEEF));  // application extension: skipped
  file.Record(0x05, Message(0, 3, 300, "{\"a\":3}"));
  file.Record(0x0F, ByteBuilder().U32(0));  // no data section CRC
  file.Record(0x02, ByteBuilder().U64(0).U64(0).U32(0));
  file.Raw(AsBytes(std::string_view("\x89MCAP0\r\n", 8)));
  return file.bytes;
}

TEST(McapReaderTest, ReadsRecordsInsideChunksMessagesOutsideChunksAndSkipsUnknownRecords) {
  McapReader reader;
  const McapStatus open = reader.OpenBuffer(ForeignFile(""), "foreign.mcap");
  ASSERT_TRUE(open.ok()) << open.error;
  EXPECT_EQ(reader.library(), "handmade");
  EXPECT_FALSE(reader.summary_present());
  EXPECT_FALSE(reader.truncated());
  ASSERT_EQ(reader.channels().count(0), 1u);
  EXPECT_EQ(reader.channels().at(0).topic, "/json");
  EXPECT_EQ(reader.schemas().at(5).encoding, "jsonschema");
  std::vector<uint32_t> sequences;
  const auto scan =
      reader.ForEachMessage([&](const McapMessageView& m) { sequences.push_back(m.sequence); });
  EXPECT_TRUE(scan.status.ok()) << scan.status.error;
  EXPECT_EQ(sequences, (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_TRUE(scan.reached_data_end);
}

TEST(McapReaderTest, UnsupportedCompressionIsAClearError) {
  McapReader reader;
  const McapStatus open = reader.OpenBuffer(ForeignFile("lz4"), "lz4.mcap");
  EXPECT_THAT(open.error, HasSubstr("unsupported Chunk compression 'lz4'"));
  EXPECT_THAT(open.error, HasSubstr("'lz4.mcap' at offset 33"));  // 8 magic + 25 Header
}

// Robustness: random truncations and byte changes of valid files must give an error or a partial
// result, never a crash, a hang or an out-of-bounds read (run under ASan/UBSan in CI).
void Exercise(McapReader& reader, std::span<const std::byte> bytes, std::size_t max_messages) {
  if (!reader.OpenBuffer(bytes, "fuzz.mcap").ok() && reader.file_size() == 0) return;
  for (const McapMessageSource source :
       {McapMessageSource::kLinearScan, McapMessageSource::kChunkIndex}) {
    std::size_t count = 0;
    uint64_t checksum = 0;
    const auto scan = reader.ForEachMessage(
        [&](const McapMessageView& m) {
          ++count;
          for (const std::byte b : m.data)
            checksum += std::to_integer<uint8_t>(b);
        },
        source);
    EXPECT_EQ(scan.message_count, count);
    // A flipped byte can fake at most a few extra records; never thousands from nothing.
    EXPECT_LE(count, max_messages + 64);
    if (!scan.status.ok()) {
      EXPECT_THAT(scan.status.error, HasSubstr("fuzz.mcap"));
    }
  }
  for (const McapAttachmentInfo& a : reader.attachments()) {
    std::vector<std::byte> data;
    reader.ReadAttachment(a, &data);
  }
}

TEST(McapReaderTest, FuzzRandomTruncationsAndByteFlipsNeverCrash) {
  std::mt19937_64 rng(20240611);
  for (const McapCompression compression : {McapCompression::kZstd, McapCompression::kNone}) {
    const std::string path = TempPath("fuzz.mcap");
    const auto sample = WriteSampleFile(path, SmallChunks(compression), 120);
    const auto original = ReadFileBytes(path);
    const std::size_t n = original.size();
    McapReader reader;

    for (int i = 0; i < 1000; ++i) {  // truncations
      const std::size_t size = rng() % (n + 1);
      Exercise(reader, std::span(original).first(size), sample.messages.size());
    }
    for (int i = 0; i < 2500; ++i) {  // 1..8 random bytes changed, sometimes to 0x00 or 0xFF
      auto bytes = original;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int f = 0; f < flips; ++f) {
        const std::size_t at = rng() % n;
        switch (rng() % 4) {
          case 0:
            bytes[at] = std::byte{0xFF};
            break;
          case 1:
            bytes[at] = std::byte{0x00};
            break;
          default:
            bytes[at] ^= static_cast<std::byte>(1u << (rng() % 8));
            break;
        }
      }
      if (i % 3 == 0) bytes.resize(rng() % (n + 1));
      Exercise(reader, bytes, sample.messages.size());
    }
    for (int i = 0; i < 300; ++i) {  // huge values planted in random u64 positions
      auto bytes = original;
      const std::size_t at = rng() % (n - 8);
      PutLeU64(&bytes, at, rng() | (uint64_t{1} << 62));
      Exercise(reader, bytes, sample.messages.size());
    }
  }
  // Random garbage after a valid header.
  for (int i = 0; i < 500; ++i) {
    ByteBuilder file;
    file.Raw(AsBytes(std::string_view("\x89MCAP0\r\n", 8)));
    file.Record(0x01, ByteBuilder().Str("").Str("x"));
    const std::size_t extra = rng() % 512;
    for (std::size_t k = 0; k < extra; ++k)
      file.U8(static_cast<uint8_t>(rng() % 17));
    McapReader reader;
    Exercise(reader, file.bytes, 0);
  }
}

}  // namespace
}  // namespace liftsim::replay
