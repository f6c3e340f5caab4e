#include "liftsim/replay/session_recorder.h"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "liftsim/hmi_bridge/topics.h"
#include "liftsim/replay/mcap_reader.h"

namespace liftsim::replay {
namespace {

scenarios::Scenario TestScenario() {
  scenarios::Scenario s;
  s.model.name = "recorder_test";
  s.path = "/somewhere/recorder_test.yaml";
  s.text = "liftsim_scenario: 1\nname: recorder_test\n# \xc3\xa9 bytes kept as they are\n";
  return s;
}

io::ConsumedCanFrame Frame(std::int64_t step, std::uint8_t b0) {
  io::ConsumedCanFrame f;
  f.step = step;
  f.frame.time_ns = 1000 + step;
  f.frame.frame.id = 0x0CFDD633;
  f.frame.frame.extended = true;
  f.frame.frame.dlc = 8;
  f.frame.frame.data = {b0, 0x7D, 0x01, 0x00, 0xFF, 0x40, 0x00, 0x00};
  return f;
}

TEST(SessionRecorder, RecordsDdsSamplesCanFramesAndTheScenario) {
  const std::string path = ::testing::TempDir() + "/liftsim_session_recorder_test.mcap";
  std::string error;
  auto rec = SessionRecorder::Open(path, TestScenario(),
                                   {"fast", 0.001, "liftsim run x", "b1", true}, &error);
  ASSERT_TRUE(rec) << error;
  io::ConsumedCanRing ring;
  rec->StartCanPump({&ring});
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(ring.TryPush(Frame(i * 20, static_cast<std::uint8_t>(i))));
  const std::uint8_t cdr[] = {0x00, 0x01, 0x00, 0x00, 0x2A, 0x00, 0x00, 0x00};
  for (int i = 0; i < 30; ++i) {
    rec->OnDdsSample(hmi_bridge::kCraneStateTopic.topic, hmi_bridge::kCraneStateTopic.type_name,
                     static_cast<std::uint64_t>(i) * 1'000'000, cdr, sizeof cdr);
  }
  rec->OnDdsSample("not/a/topic", "x", 0, cdr, sizeof cdr);  // counted as an error, not written
  rec->Close();
  EXPECT_EQ(rec->counters().can_messages, 100u);
  EXPECT_EQ(rec->counters().dds_messages, 30u);
  EXPECT_EQ(rec->counters().write_errors, 1u);

  McapReader reader;
  ASSERT_TRUE(reader.Open(path).ok());
  std::map<std::string, std::uint16_t> ids;
  for (const auto& [id, ch] : reader.channels()) {
    ids[ch.topic] = id;
    const McapSchema& schema = reader.schemas().at(ch.schema_id);
    if (ch.topic == kCanRxTopic) {
      EXPECT_EQ(schema.encoding, "jsonschema");
      EXPECT_EQ(ch.message_encoding, "json");
    } else {
      EXPECT_EQ(schema.encoding, "omgidl");
      EXPECT_EQ(ch.message_encoding, "cdr");
    }
  }
  EXPECT_EQ(ids.size(), hmi_bridge::kPublishedTopics.size() + 1);
  std::vector<nlohmann::json> can;
  std::uint64_t crane = 0;
  reader.ForEachMessage([&](const McapMessageView& m) {
    if (m.channel_id == ids.at(std::string(kCanRxTopic))) {
      can.push_back(nlohmann::json::parse(
          std::string(reinterpret_cast<const char*>(m.data.data()), m.data.size())));
      EXPECT_EQ(m.log_time, can.back()["step"].get<std::uint64_t>() * 1'000'000);  // step * dt
    } else if (m.channel_id == ids.at(std::string(hmi_bridge::kCraneStateTopic.topic))) {
      ASSERT_EQ(m.data.size(), sizeof cdr);
      EXPECT_EQ(m.sequence, crane);
      ++crane;
    }
  });
  ASSERT_EQ(can.size(), 100u);
  EXPECT_EQ(can[3]["data"], "037D0100FF400000");
  EXPECT_EQ(can[3]["id"], 0x0CFDD633u);
  EXPECT_EQ(crane, 30u);
  bool found = false;
  for (const McapMetadata& m : reader.metadata()) {
    if (m.name == "scenario") {
      EXPECT_EQ(m.metadata.at("text"), TestScenario().text);
      EXPECT_EQ(m.metadata.at("name"), "recorder_test");
      found = true;
    }
    if (m.name == "session") {
      EXPECT_EQ(m.metadata.at("build_id"), "b1");
    }
  }
  EXPECT_TRUE(found);
  std::remove(path.c_str());
}

TEST(SessionRecorder, WithoutDdsOnlyTheCanChannelExists) {
  const std::string path = ::testing::TempDir() + "/liftsim_session_recorder_nodds.mcap";
  std::string error;
  auto rec = SessionRecorder::Open(path, TestScenario(), {"fast", 0.01, "", "", false}, &error);
  ASSERT_TRUE(rec) << error;
  rec->Close();
  McapReader reader;
  ASSERT_TRUE(reader.Open(path).ok());
  ASSERT_EQ(reader.channels().size(), 1u);
  EXPECT_EQ(reader.channels().begin()->second.topic, kCanRxTopic);
  std::remove(path.c_str());
}

TEST(SessionRecorder, UnwritablePathIsAClearError) {
  std::string error;
  EXPECT_FALSE(SessionRecorder::Open("/no/such/dir/x.mcap", TestScenario(), {}, &error));
  EXPECT_NE(error.find("/no/such/dir/x.mcap"), std::string::npos) << error;
}

}  // namespace
}  // namespace liftsim::replay
