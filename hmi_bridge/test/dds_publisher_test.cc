#include "liftsim/hmi_bridge/dds_publisher.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "liftsim/hmi_bridge/conversions.h"
#include "liftsim/hmi_bridge/dds_reader.h"
#include "liftsim/hmi_bridge/dds_types.h"
#include "test_support.h"

namespace liftsim::hmi_bridge {
namespace {

using namespace std::chrono_literals;
using test_support::TestDomain;
using test_support::TestModel;
using test_support::TestSnapshot;
using test_support::UniqueSimId;

// ---- field equality -------------------------------------------------------------------------

void ExpectEq(const liftsim_Vec3& a, const liftsim_Vec3& b, const char* what) {
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.z, b.z) << what;
}

void ExpectEq(const liftsim_Quaternion& a, const liftsim_Quaternion& b, const char* what) {
  EXPECT_EQ(a.w, b.w) << what;
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.z, b.z) << what;
}

void ExpectEq(const liftsim_SimStatus& a, const liftsim_SimStatus& b) {
  EXPECT_EQ(a.sim_id, b.sim_id);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.num_vessels, b.num_vessels);
  EXPECT_EQ(a.num_cranes, b.num_cranes);
  EXPECT_EQ(a.num_payloads, b.num_payloads);
  EXPECT_EQ(a.overruns, b.overruns);
  EXPECT_EQ(a.dropped_snapshots, b.dropped_snapshots);
  EXPECT_EQ(a.step_cost_us, b.step_cost_us);
  EXPECT_STREQ(a.scenario, b.scenario);
}

// VesselState and PayloadState have the same members.
template <typename Body>
void ExpectBodyEq(const Body& a, const Body& b) {
  EXPECT_STREQ(a.id, b.id);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time_s, b.time_s);
  ExpectEq(a.position_m, b.position_m, "position_m");
  ExpectEq(a.orientation, b.orientation, "orientation");
  EXPECT_EQ(a.roll_rad, b.roll_rad);
  EXPECT_EQ(a.pitch_rad, b.pitch_rad);
  EXPECT_EQ(a.yaw_rad, b.yaw_rad);
  ExpectEq(a.velocity_mps, b.velocity_mps, "velocity_mps");
  ExpectEq(a.angular_velocity_radps, b.angular_velocity_radps, "angular_velocity_radps");
}

void ExpectEq(const liftsim_CraneState& a, const liftsim_CraneState& b) {
  EXPECT_STREQ(a.id, b.id);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.slew_rad, b.slew_rad);
  EXPECT_EQ(a.slew_rate_radps, b.slew_rate_radps);
  EXPECT_EQ(a.luff_rad, b.luff_rad);
  EXPECT_EQ(a.luff_rate_radps, b.luff_rate_radps);
  EXPECT_EQ(a.paid_out_m, b.paid_out_m);
  EXPECT_EQ(a.paid_out_rate_mps, b.paid_out_rate_mps);
  EXPECT_EQ(a.tension_N, b.tension_N);
  EXPECT_EQ(a.max_tension_N, b.max_tension_N);
  EXPECT_EQ(a.static_load_N, b.static_load_N);
  EXPECT_EQ(a.daf, b.daf);
  EXPECT_EQ(a.slack, b.slack);
  ExpectEq(a.boom_tip_m, b.boom_tip_m, "boom_tip_m");
  ExpectEq(a.hook_m, b.hook_m, "hook_m");
  EXPECT_EQ(a.slew_cmd, b.slew_cmd);
  EXPECT_EQ(a.luff_cmd, b.luff_cmd);
  EXPECT_EQ(a.hoist_cmd, b.hoist_cmd);
  EXPECT_EQ(a.emergency_stop, b.emergency_stop);
}

// ---- an independent XCDR1 decoder -----------------------------------------------------------
// Encapsulation header (2-byte representation id, big-endian; 2 option bytes), then the members
// in declaration order, little-endian for CDR_LE; each primitive aligned to its size (8-byte
// types to 8) relative to the first byte after the header; strings as a u32 length that counts
// the terminating NUL, then the bytes and the NUL; nested @final structs inline.

class Xcdr1Decoder {
 public:
  explicit Xcdr1Decoder(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}

  std::uint64_t Unsigned(std::size_t size) {
    pos_ = kHeader + (pos_ - kHeader + size - 1) / size * size;
    if (pos_ + size > bytes_.size()) {
      ADD_FAILURE() << "read past the end at " << pos_;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i)
      v |= std::uint64_t{bytes_[pos_ + i]} << (8 * i);
    pos_ += size;
    return v;
  }
  std::uint8_t U8() { return static_cast<std::uint8_t>(Unsigned(1)); }
  bool Bool() {
    const std::uint8_t b = U8();
    EXPECT_LE(b, 1) << "boolean at " << pos_ - 1;
    return b != 0;
  }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Unsigned(4)); }
  std::int64_t I64() { return static_cast<std::int64_t>(Unsigned(8)); }
  double F64() {
    const std::uint64_t bits = Unsigned(8);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  template <std::size_t N>
  void String(char (&out)[N]) {
    const std::uint32_t length = U32();
    ASSERT_GE(length, 1u);
    ASSERT_LE(length, N);  // bounded string<N - 1>
    ASSERT_LE(pos_ + length, bytes_.size());
    EXPECT_EQ(bytes_[pos_ + length - 1], 0) << "string not NUL-terminated";
    std::memset(out, 0, N);
    std::memcpy(out, bytes_.data() + pos_, length - 1);
    pos_ += length;
  }
  liftsim_Vec3 Vec3() { return {F64(), F64(), F64()}; }
  liftsim_Quaternion Quaternion() { return {F64(), F64(), F64(), F64()}; }

  // After the last member only zero padding to a multiple of 4 may follow, as many bytes as the
  // two low bits of the options say (XTypes 1.3, 7.6.3.1.2; Cyclone sets them, e.g. 00 01 00 03
  // for a sample that ends in a boolean three bytes short of a multiple of 4).
  void ExpectAtEnd() const {
    ASSERT_LE(pos_, bytes_.size());
    const std::size_t padding = bytes_.size() - pos_;
    EXPECT_EQ(padding, bytes_[3] & 3u) << "padding vs the options' padding bits";
    EXPECT_EQ(bytes_.size() % 4, 0u);
    for (std::size_t i = pos_; i < bytes_.size(); ++i)
      EXPECT_EQ(bytes_[i], 0) << i;
  }

 private:
  static constexpr std::size_t kHeader = 4;
  const std::vector<std::uint8_t>& bytes_;
  std::size_t pos_ = kHeader;
};

liftsim_SimStatus DecodeSimStatus(const std::vector<std::uint8_t>& bytes) {
  Xcdr1Decoder d(bytes);
  liftsim_SimStatus s{};
  s.sim_id = d.U32();
  s.step = d.I64();
  s.time_s = d.F64();
  s.dt_s = d.F64();
  s.mode = d.U8();
  s.num_vessels = d.U8();
  s.num_cranes = d.U8();
  s.num_payloads = d.U8();
  s.overruns = d.I64();
  s.dropped_snapshots = d.I64();
  s.step_cost_us = d.F64();
  d.String(s.scenario);
  d.ExpectAtEnd();
  return s;
}

template <typename Body>
Body DecodeBody(const std::vector<std::uint8_t>& bytes) {
  Xcdr1Decoder d(bytes);
  Body s{};
  d.String(s.id);
  s.step = d.I64();
  s.time_s = d.F64();
  s.position_m = d.Vec3();
  s.orientation = d.Quaternion();
  s.roll_rad = d.F64();
  s.pitch_rad = d.F64();
  s.yaw_rad = d.F64();
  s.velocity_mps = d.Vec3();
  s.angular_velocity_radps = d.Vec3();
  d.ExpectAtEnd();
  return s;
}

liftsim_CraneState DecodeCraneState(const std::vector<std::uint8_t>& bytes) {
  Xcdr1Decoder d(bytes);
  liftsim_CraneState s{};
  d.String(s.id);
  s.step = d.I64();
  s.time_s = d.F64();
  s.slew_rad = d.F64();
  s.slew_rate_radps = d.F64();
  s.luff_rad = d.F64();
  s.luff_rate_radps = d.F64();
  s.paid_out_m = d.F64();
  s.paid_out_rate_mps = d.F64();
  s.tension_N = d.F64();
  s.max_tension_N = d.F64();
  s.static_load_N = d.F64();
  s.daf = d.F64();
  s.slack = d.Bool();
  s.boom_tip_m = d.Vec3();
  s.hook_m = d.Vec3();
  s.slew_cmd = d.F64();
  s.luff_cmd = d.F64();
  s.hoist_cmd = d.F64();
  s.emergency_stop = d.Bool();
  d.ExpectAtEnd();
  return s;
}

// ---- fixtures -------------------------------------------------------------------------------

struct Tapped {
  std::string topic;
  std::string type_name;
  std::uint64_t log_time_ns;
  std::vector<std::uint8_t> cdr;
};

DdsPublisherOptions Options(std::vector<Tapped>* tapped = nullptr) {
  DdsPublisherOptions options;
  options.domain = TestDomain();
  options.sim_id = UniqueSimId();
  if (tapped != nullptr) {
    options.cdr_tap = [tapped](std::string_view topic, std::string_view type_name,
                               std::uint64_t log_time_ns, const std::uint8_t* cdr,
                               std::size_t size) {
      tapped->push_back({std::string(topic), std::string(type_name), log_time_ns,
                         std::vector<std::uint8_t>(cdr, cdr + size)});
    };
  }
  return options;
}

// What the publisher should write for TestSnapshot(step) of TestModel().
struct Expected {
  liftsim_SimStatus status{};
  liftsim_VesselState vessel{};
  liftsim_CraneState cranes[2]{};
  liftsim_PayloadState payload{};
};

Expected ExpectedFor(const Model& model, std::int64_t step, RunMode mode, std::int64_t dropped) {
  const Snapshot snap = TestSnapshot(step);
  Expected e;
  FillSimStatus(snap, {UniqueSimId(), model.dt_s, mode, dropped, model.name}, &e.status);
  FillVesselState(snap.outputs, 0, model.vessels[0].id, &e.vessel);
  FillCraneState(snap.outputs, 0, model.cranes[0].id, &e.cranes[0]);
  FillCraneState(snap.outputs, 1, model.cranes[1].id, &e.cranes[1]);
  FillPayloadState(snap.outputs, 0, model.payloads[0].id, &e.payload);
  return e;
}

// Keeps the samples of this process only (other test processes may share the domain id).
template <typename T>
auto Ours(const Model& model) {
  return [&model](const T& s) {
    if constexpr (std::is_same_v<T, liftsim_SimStatus>) {
      return s.sim_id == UniqueSimId();
    } else {
      bool known = false;
      for (const auto& v : model.vessels)
        known |= v.id == s.id;
      for (const auto& c : model.cranes)
        known |= c.id == s.id;
      for (const auto& p : model.payloads)
        known |= p.id == s.id;
      return known;
    }
  };
}

// ---- tests ----------------------------------------------------------------------------------

TEST(DdsPublisherTest, CreatesTheFourTopicsWithTheirNames) {
  const Model model = TestModel();
  DdsPublisher publisher(model, Options());
  for (std::size_t i = 0; i < kPublishedTopics.size(); ++i) {
    const dds_entity_t topic = dds_get_topic(publisher.writer(i));
    ASSERT_GT(topic, 0);
    char name[64] = {};
    ASSERT_GE(dds_get_name(topic, name, sizeof name), 0);
    EXPECT_EQ(std::string(name), kPublishedTopics[i].topic);  // '/' is accepted
    char type_name[64] = {};
    ASSERT_GE(dds_get_type_name(topic, type_name, sizeof type_name), 0);
    EXPECT_EQ(std::string(type_name), kPublishedTopics[i].type_name);
  }
  EXPECT_EQ(kPublishedTopics[0].topic, "liftsim/SimStatus");
  EXPECT_EQ(kPublishedTopics[2].topic, "liftsim/CraneState");
}

TEST(DdsPublisherTest, RoundTripsEveryTopicInProcess) {
  const Model model = TestModel();
  auto participant = std::make_shared<DdsParticipant>(TestDomain());
  DdsReader<liftsim_SimStatus> status_reader(participant);
  DdsReader<liftsim_VesselState> vessel_reader(participant);
  DdsReader<liftsim_CraneState> crane_reader(participant);
  DdsReader<liftsim_PayloadState> payload_reader(participant);
  DdsPublisher publisher(model, Options());

  ASSERT_TRUE(publisher.Publish(TestSnapshot(17), RunMode::kFast, 4));
  EXPECT_EQ(publisher.samples_written(), 5u);
  EXPECT_EQ(publisher.write_errors(), 0u);

  const Expected e = ExpectedFor(model, 17, RunMode::kFast, 4);
  const auto statuses = status_reader.TakeAtLeast(1, 5s, Ours<liftsim_SimStatus>(model));
  ASSERT_EQ(statuses.size(), 1u);
  ExpectEq(statuses[0], e.status);
  EXPECT_EQ(statuses[0].mode, kModeFast);
  EXPECT_EQ(statuses[0].dropped_snapshots, 4);

  const auto vessels = vessel_reader.TakeAtLeast(1, 5s, Ours<liftsim_VesselState>(model));
  ASSERT_EQ(vessels.size(), 1u);
  ExpectBodyEq(vessels[0], e.vessel);

  auto cranes = crane_reader.TakeAtLeast(2, 5s, Ours<liftsim_CraneState>(model));
  ASSERT_EQ(cranes.size(), 2u);
  if (std::string(cranes[0].id) != e.cranes[0].id) std::swap(cranes[0], cranes[1]);
  ExpectEq(cranes[0], e.cranes[0]);
  ExpectEq(cranes[1], e.cranes[1]);
  // And against the snapshot itself, not only the conversion.
  EXPECT_EQ(cranes[1].tension_N, TestSnapshot(17).outputs.cranes[1].tension_N);
  EXPECT_EQ(cranes[1].hook_m.z, TestSnapshot(17).outputs.cranes[1].p_WA.z());

  const auto payloads = payload_reader.TakeAtLeast(1, 5s, Ours<liftsim_PayloadState>(model));
  ASSERT_EQ(payloads.size(), 1u);
  ExpectBodyEq(payloads[0], e.payload);
}

TEST(DdsPublisherTest, PublishesOnlyTheEntitiesTheOutputsHave) {
  const Model model = TestModel();
  auto participant = std::make_shared<DdsParticipant>(TestDomain());
  DdsReader<liftsim_CraneState> crane_reader(participant);
  DdsPublisher publisher(model, Options());
  Snapshot snap = TestSnapshot(1);
  snap.outputs.num_cranes = 1;
  ASSERT_TRUE(publisher.Publish(snap, RunMode::kRealtime));
  EXPECT_EQ(publisher.samples_written(), 4u);  // status, vessel, one crane, payload
  const auto cranes = crane_reader.TakeAtLeast(1, 5s, Ours<liftsim_CraneState>(model));
  ASSERT_EQ(cranes.size(), 1u);
  EXPECT_EQ(std::string(cranes[0].id), model.cranes[0].id);
}

TEST(DdsPublisherTest, ALateReaderGetsTheLatestSimStatus) {
  const Model model = TestModel();
  DdsPublisher publisher(model, Options());
  ASSERT_TRUE(publisher.Publish(TestSnapshot(1), RunMode::kRealtime));
  ASSERT_TRUE(publisher.Publish(TestSnapshot(2), RunMode::kRealtime));
  DdsReader<liftsim_SimStatus> late(TestDomain());  // transient-local
  const auto statuses = late.TakeAtLeast(1, 5s, Ours<liftsim_SimStatus>(model));
  ASSERT_EQ(statuses.size(), 1u);  // keep-last 1: only the latest
  EXPECT_EQ(statuses[0].step, 2);
}

TEST(DdsPublisherTest, TruncatesLongIds) {
  Model model = TestModel();
  model.cranes[0].id = test_support::UniqueId(std::string(40, 'c'));
  const std::string truncated = model.cranes[0].id.substr(0, 31);
  auto participant = std::make_shared<DdsParticipant>(TestDomain());
  DdsReader<liftsim_CraneState> crane_reader(participant);
  DdsPublisher publisher(model, Options());
  ASSERT_TRUE(publisher.Publish(TestSnapshot(1), RunMode::kRealtime));
  const auto cranes = crane_reader.TakeAtLeast(
      1, 5s, [&](const liftsim_CraneState& c) { return std::string(c.id) == truncated; });
  ASSERT_EQ(cranes.size(), 1u);
  EXPECT_EQ(cranes[0].step, 1);
}

TEST(DdsPublisherTest, LogTimeIsStepTimesDtInNanoseconds) {
  EXPECT_EQ(DdsPublisher::LogTimeNs(0, 1e-3), 0u);
  EXPECT_EQ(DdsPublisher::LogTimeNs(1, 1e-3), 1'000'000u);
  EXPECT_EQ(DdsPublisher::LogTimeNs(123'456'789, 1e-3), 123'456'789'000'000u);
  EXPECT_EQ(DdsPublisher::LogTimeNs(3, 1.0 / 600.0), 5'000'000u);
  EXPECT_EQ(DdsPublisher::LogTimeNs(-5, 1e-3), 0u);
}

TEST(DdsPublisherTest, TheCdrTapSeesEverySampleInWriteOrder) {
  const Model model = TestModel();
  std::vector<Tapped> tapped;
  DdsPublisher publisher(model, Options(&tapped));
  ASSERT_TRUE(publisher.Publish(TestSnapshot(250), RunMode::kRealtime));
  ASSERT_EQ(tapped.size(), 5u);
  const char* topics[] = {"liftsim/SimStatus", "liftsim/VesselState", "liftsim/CraneState",
                          "liftsim/CraneState", "liftsim/PayloadState"};
  const char* types[] = {"liftsim::SimStatus", "liftsim::VesselState", "liftsim::CraneState",
                         "liftsim::CraneState", "liftsim::PayloadState"};
  for (std::size_t i = 0; i < tapped.size(); ++i) {
    EXPECT_EQ(tapped[i].topic, topics[i]);
    EXPECT_EQ(tapped[i].type_name, types[i]);
    EXPECT_EQ(tapped[i].log_time_ns, 250'000'000u);  // 250 steps of 1 ms
  }
}

TEST(DdsPublisherTest, TheCdrTapBytesAreXcdr1AndDecodeToTheSamples) {
  const Model model = TestModel();
  std::vector<Tapped> tapped;
  DdsPublisher publisher(model, Options(&tapped));
  ASSERT_TRUE(publisher.Publish(TestSnapshot(9), RunMode::kFast, 1));
  ASSERT_EQ(tapped.size(), 5u);
  for (const Tapped& t : tapped) {
    ASSERT_GE(t.cdr.size(), 8u);
    // CDR_LE (XCDR1, little-endian); options 0 but for the padding bits (checked by the decoder).
    EXPECT_EQ(t.cdr[0], 0x00) << t.topic;
    EXPECT_EQ(t.cdr[1], 0x01) << t.topic;
    EXPECT_EQ(t.cdr[2], 0x00) << t.topic;
    EXPECT_EQ(t.cdr[3] & ~3u, 0x00u) << t.topic;
  }
  // A sample whose encoding is a multiple of 4 has the plain header.
  EXPECT_EQ(tapped[1].cdr[3], 0x00);  // VesselState ends with a double
  const Expected e = ExpectedFor(model, 9, RunMode::kFast, 1);
  ExpectEq(DecodeSimStatus(tapped[0].cdr), e.status);
  ExpectBodyEq(DecodeBody<liftsim_VesselState>(tapped[1].cdr), e.vessel);
  ExpectEq(DecodeCraneState(tapped[2].cdr), e.cranes[0]);
  ExpectEq(DecodeCraneState(tapped[3].cdr), e.cranes[1]);
  ExpectBodyEq(DecodeBody<liftsim_PayloadState>(tapped[4].cdr), e.payload);
}

TEST(DdsPublisherTest, TheCdrTapIgnoresOtherWriters) {
  const Model model = TestModel();
  Model other = TestModel();
  for (auto& c : other.cranes)
    c.id += "-other";
  std::vector<Tapped> tapped;
  DdsPublisher tapping(model, Options(&tapped));
  DdsPublisher publisher(other, Options());
  ASSERT_TRUE(publisher.Publish(TestSnapshot(1), RunMode::kRealtime));  // reaches the tap reader
  ASSERT_TRUE(tapping.Publish(TestSnapshot(2), RunMode::kRealtime));
  ASSERT_TRUE(publisher.Publish(TestSnapshot(3), RunMode::kRealtime));
  ASSERT_EQ(tapped.size(), 5u);
  for (const Tapped& t : tapped) {
    if (t.topic == kCraneStateTopic.topic) {
      const liftsim_CraneState c = DecodeCraneState(t.cdr);
      EXPECT_EQ(c.step, 2);
      EXPECT_EQ(std::string(c.id).find("-other"), std::string::npos) << c.id;
    }
  }
}

}  // namespace
}  // namespace liftsim::hmi_bridge
