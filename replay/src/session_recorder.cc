#include "liftsim/replay/session_recorder.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>

#include "liftsim/hmi_bridge/schema.h"
#include "liftsim/hmi_bridge/topics.h"

namespace liftsim::replay {
namespace {

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::span<const std::byte> AsBytes(std::string_view s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

}  // namespace

const std::string_view kCanFrameJsonSchema = R"json({
  "title": "liftsim.CanFrame",
  "description": "A classic CAN frame consumed by the simulation loop at `step`",
  "type": "object",
  "properties": {
    "step": {"type": "integer", "description": "step that applied the frame"},
    "time_ns": {"type": "integer", "description": "receive or log time stamp [ns]"},
    "id": {"type": "integer", "description": "identifier without flag bits, 11 or 29 bits"},
    "extended": {"type": "boolean"},
    "remote": {"type": "boolean"},
    "error": {"type": "boolean"},
    "dlc": {"type": "integer", "minimum": 0, "maximum": 8},
    "data": {"type": "string", "description": "payload bytes as upper-case hex"}
  },
  "required": ["step", "time_ns", "id", "extended", "remote", "error", "dlc", "data"]
})json";

std::string CanFrameJson(const io::ConsumedCanFrame& c) {
  const io::CanFrame& f = c.frame.frame;
  char hex[17] = {};
  const int n = f.remote ? 0 : std::min<int>(f.dlc, 8);
  for (int i = 0; i < n; ++i)
    std::snprintf(hex + 2 * i, 3, "%02X", f.data[i]);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"step\":%lld,\"time_ns\":%lld,\"id\":%u,\"extended\":%s,\"remote\":%s,"
                "\"error\":%s,\"dlc\":%u,\"data\":\"%s\"}",
                static_cast<long long>(c.step), static_cast<long long>(c.frame.time_ns), f.id,
                f.extended ? "true" : "false", f.remote ? "true" : "false",
                f.error ? "true" : "false", static_cast<unsigned>(f.dlc), hex);
  return buf;
}

std::unique_ptr<SessionRecorder> SessionRecorder::Open(const std::string& path,
                                                       const scenarios::Scenario& scenario,
                                                       const SessionInfo& info,
                                                       std::string* error) {
  std::unique_ptr<McapWriter> writer;
  try {
    writer = McapWriter::Open(path);
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
  if (!writer) {
    *error = "cannot create recording " + path;
    return nullptr;
  }
  std::unique_ptr<SessionRecorder> r(new SessionRecorder(path, std::move(writer), info.dt_s));
  McapWriter& w = *r->writer_;
  if (info.dds_enabled) {
    for (const hmi_bridge::TopicInfo& t : hmi_bridge::kPublishedTopics) {
      const std::uint16_t schema =
          w.AddSchema(t.type_name, hmi_bridge::kSchemaEncoding, hmi_bridge::IdlSchemaText());
      r->dds_channels_[std::string(t.topic)].id =
          w.AddChannel(schema, t.topic, hmi_bridge::kMessageEncoding);
    }
  }
  const std::uint16_t can_schema =
      w.AddSchema(kCanFrameSchemaName, "jsonschema", kCanFrameJsonSchema);
  r->can_channel_.id = w.AddChannel(can_schema, kCanRxTopic, "json");
  w.AddMetadata("scenario",
                {{"name", scenario.model.name}, {"path", scenario.path}, {"text", scenario.text}});
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.17g", info.dt_s);
  w.AddMetadata("session", {{"mode", info.mode},
                            {"dt_s", dt},
                            {"command_line", info.command_line},
                            {"build_id", info.build_id},
                            {"start_utc", UtcNow()},
                            {"dds", info.dds_enabled ? "on" : "off"}});
  return r;
}

SessionRecorder::SessionRecorder(std::string path, std::unique_ptr<McapWriter> writer, double dt_s)
    : path_(std::move(path)), writer_(std::move(writer)), dt_s_(dt_s) {}

SessionRecorder::~SessionRecorder() {
  Close();
}

void SessionRecorder::OnDdsSample(std::string_view topic, std::string_view /*type_name*/,
                                  std::uint64_t log_time_ns, const std::uint8_t* cdr,
                                  std::size_t size) {
  const auto it = dds_channels_.find(topic);
  if (it == dds_channels_.end()) {
    write_errors_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  try {
    Channel& channel = it->second;
    writer_->WriteMessage(channel.id, channel.sequence++, log_time_ns, log_time_ns,
                          {reinterpret_cast<const std::byte*>(cdr), size});
    dds_messages_.fetch_add(1, std::memory_order_relaxed);
  } catch (const std::exception&) {
    write_errors_.fetch_add(1, std::memory_order_relaxed);
  }
}

void SessionRecorder::WriteCanFrame(const io::ConsumedCanFrame& frame) {
  const std::string json = CanFrameJson(frame);
  const auto log_time_ns =
      static_cast<std::uint64_t>(std::llround(static_cast<double>(frame.step) * dt_s_ * 1e9));
  try {
    writer_->WriteMessage(can_channel_.id, can_channel_.sequence++, log_time_ns,
                          static_cast<std::uint64_t>(frame.frame.time_ns), AsBytes(json));
    can_messages_.fetch_add(1, std::memory_order_relaxed);
  } catch (const std::exception&) {
    write_errors_.fetch_add(1, std::memory_order_relaxed);
  }
}

void SessionRecorder::DrainCan() {
  io::ConsumedCanFrame frame;
  for (io::ConsumedCanRing* ring : can_rings_) {
    while (ring->TryPop(&frame))
      WriteCanFrame(frame);
  }
}

void SessionRecorder::StartCanPump(std::vector<io::ConsumedCanRing*> rings) {
  can_rings_ = std::move(rings);
  can_pump_ = std::thread([this] {
    while (!stop_.load(std::memory_order_acquire)) {
      DrainCan();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    DrainCan();
  });
}

void SessionRecorder::Close() {
  const std::lock_guard<std::mutex> lock(close_mutex_);
  if (closed_) return;
  closed_ = true;
  stop_.store(true, std::memory_order_release);
  if (can_pump_.joinable()) can_pump_.join();
  try {
    writer_->Close();
  } catch (const std::exception&) {
    write_errors_.fetch_add(1, std::memory_order_relaxed);
  }
}

RecorderCounters SessionRecorder::counters() const {
  return {dds_messages_.load(), can_messages_.load(), write_errors_.load()};
}

}  // namespace liftsim::replay
