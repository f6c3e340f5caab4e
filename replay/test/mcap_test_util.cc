#include "mcap_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <random>

#include "liftsim/replay/mcap_reader.h"

namespace liftsim::replay::testing {

namespace {

// Removes the temporary files of this test process when it exits.
struct TempFiles {
  std::mutex mu;
  std::vector<std::string> paths;
  ~TempFiles() {
    for (const std::string& p : paths)
      std::remove(p.c_str());
  }
};
TempFiles& Temps() {
  static TempFiles temps;
  return temps;
}

}  // namespace

std::string TempPath(const std::string& stem) {
  static std::atomic<int> counter{0};
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = test != nullptr ? std::string(test->test_suite_name()) + "." + test->name()
                                     : std::string("global");
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  std::string path = ::testing::TempDir() + "liftsim_" + name + "_" + std::to_string(::getpid()) +
                     "_" + std::to_string(counter++) + "_" + stem;
  std::lock_guard lock(Temps().mu);
  Temps().paths.push_back(path);
  return path;
}

std::vector<std::byte> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  const std::vector<char> chars((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(chars.size());
  for (std::size_t i = 0; i < chars.size(); ++i)
    bytes[i] = static_cast<std::byte>(chars[i]);
  return bytes;
}

void WriteFileBytes(const std::string& path, std::span<const std::byte> bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  EXPECT_TRUE(out.good()) << "cannot write " << path;
}

namespace {
uint64_t Le(std::span<const std::byte> b, std::size_t at, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i)
    v |= static_cast<uint64_t>(std::to_integer<uint8_t>(b[at + i])) << (8 * i);
  return v;
}
}  // namespace

uint16_t LeU16(std::span<const std::byte> b, std::size_t at) {
  return static_cast<uint16_t>(Le(b, at, 2));
}
uint32_t LeU32(std::span<const std::byte> b, std::size_t at) {
  return static_cast<uint32_t>(Le(b, at, 4));
}
uint64_t LeU64(std::span<const std::byte> b, std::size_t at) {
  return Le(b, at, 8);
}

void PutLeU32(std::vector<std::byte>* b, std::size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i)
    (*b)[at + i] = static_cast<std::byte>(v >> (8 * i));
}
void PutLeU64(std::vector<std::byte>* b, std::size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i)
    (*b)[at + i] = static_cast<std::byte>(v >> (8 * i));
}

std::span<const std::byte> AsBytes(std::string_view s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

SampleFile WriteSampleFile(const std::string& path, const McapWriterOptions& options, int count) {
  SampleFile sample;
  auto writer = McapWriter::Open(path, options);
  const uint16_t state_schema = writer->AddSchema("liftsim::CraneState", "omgidl", kCraneStateIdl);
  const uint16_t command_schema = writer->AddSchema("liftsim::Command", "omgidl", kCommandIdl);
  sample.state_channel = writer->AddChannel(state_schema, "/crane/state", "cdr",
                                            {{"qos", "reliable"}, {"rate_hz", "100"}});
  sample.can_channel = writer->AddChannel(0, "/can/rx", "x-liftsim-can-frame");
  sample.command_channel = writer->AddChannel(command_schema, "/instructor/command", "cdr");
  sample.session_metadata = {{"scenario", "splash_zone_01"}, {"seed", "42"}, {"build", "test"}};
  writer->AddMetadata("session", sample.session_metadata);
  sample.scenario_text = "scenario: splash_zone_01\nseed: 42\nsea_state: {hs: 2.5, tp: 8.0}\n";
  writer->AddAttachment("scenario.yaml", "application/yaml", 1'000'000'000, 0,
                        AsBytes(sample.scenario_text));

  std::mt19937 rng(1234);
  std::map<uint16_t, uint32_t> sequence;
  for (int i = 0; i < count; ++i) {
    SampleMessage m;
    const int kind = i % 5;  // state 3/5, can 1/5, command 1/5
    m.channel_id =
        kind < 3 ? sample.state_channel : (kind == 3 ? sample.can_channel : sample.command_channel);
    m.sequence = sequence[m.channel_id]++;
    m.log_time = 1'000'000'000ull + static_cast<uint64_t>(i) * 10'000'000ull;
    m.publish_time = m.log_time - 250'000;
    const std::size_t size = m.channel_id == sample.can_channel ? 16 : 8 + rng() % 300;
    m.data.resize(size);
    // Partly compressible payload, like CDR doubles that change slowly.
    for (std::size_t k = 0; k < size; ++k) {
      m.data[k] = static_cast<std::byte>(k % 7 == 0 ? rng() & 0xFF : (i + k) & 0x0F);
    }
    writer->WriteMessage(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data);
    sample.messages.push_back(std::move(m));
  }
  writer->Close();
  return sample;
}

std::vector<SampleMessage> ReadAllMessages(const std::string& path) {
  McapReader reader;
  const McapStatus open = reader.Open(path);
  EXPECT_TRUE(open.ok()) << open.error;
  std::vector<SampleMessage> out;
  const McapScanResult scan = reader.ForEachMessage([&](const McapMessageView& m) {
    out.push_back({m.channel_id, m.sequence, m.log_time, m.publish_time,
                   std::vector<std::byte>(m.data.begin(), m.data.end())});
  });
  EXPECT_TRUE(scan.status.ok()) << scan.status.error;
  return out;
}

}  // namespace liftsim::replay::testing
