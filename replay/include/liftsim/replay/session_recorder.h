#pragma once
// Records a session into one MCAP file: the published DDS samples as their CDR bytes (omgidl
// schemas), the CAN frames the loop consumed (each stamped with the step that applied it), and the
// scenario text and session facts as metadata, so the file carries what re-simulation needs.
// Log times are simulation time (step * dt) in nanoseconds; a CAN frame's publish time is its
// receive (or candump log) time stamp.
//
// Thread safety: OnDdsSample() is called on the DDS writer thread, the CAN pump runs on its own
// thread; the MCAP writer serialises them. Nothing here runs on the real-time loop thread.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "liftsim/io/can_command_input.h"
#include "liftsim/replay/mcap_writer.h"
#include "liftsim/scenarios/scenario.h"

namespace liftsim::replay {

// Channel topics and encodings of the CAN channel.
inline constexpr std::string_view kCanRxTopic = "can/rx";
inline constexpr std::string_view kCanFrameSchemaName = "liftsim.CanFrame";

struct SessionInfo {
  std::string mode;  // "realtime" or "fast"
  double dt_s = 0.0;
  std::string command_line;  // as typed
  std::string build_id;      // version and git revision of the binary
  bool dds_enabled = true;   // when false no DDS channels are created (nothing is published)
};

struct RecorderCounters {
  std::uint64_t dds_messages = 0;
  std::uint64_t can_messages = 0;
  std::uint64_t write_errors = 0;
};

class SessionRecorder {
 public:
  // Opens `path` and writes the header, schemas, channels and metadata. Returns null and sets
  // *error (naming the file) when the file cannot be created.
  static std::unique_ptr<SessionRecorder> Open(const std::string& path,
                                               const scenarios::Scenario& scenario,
                                               const SessionInfo& info, std::string* error);
  ~SessionRecorder();  // Close()
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // The hmi_bridge CDR tap.
  void OnDdsSample(std::string_view topic, std::string_view type_name, std::uint64_t log_time_ns,
                   const std::uint8_t* cdr, std::size_t size);

  // Starts a thread that drains the rings of consumed CAN frames (one per CAN input) into the
  // CAN channel.
  void StartCanPump(std::vector<io::ConsumedCanRing*> rings);

  // Stops the pump (after draining the ring), writes the summary and closes the file.
  void Close();

  RecorderCounters counters() const;
  const std::string& path() const { return path_; }

 private:
  SessionRecorder(std::string path, std::unique_ptr<McapWriter> writer, double dt_s);
  void DrainCan();
  void WriteCanFrame(const io::ConsumedCanFrame& frame);

  std::string path_;
  std::unique_ptr<McapWriter> writer_;
  double dt_s_;
  struct Channel {
    std::uint16_t id = 0;
    std::uint32_t sequence = 0;
  };
  // Built by Open(); afterwards each channel's sequence is touched by one thread only (the DDS
  // writer thread for the DDS channels, the CAN pump for the CAN channel).
  std::map<std::string, Channel, std::less<>> dds_channels_;
  Channel can_channel_;
  std::vector<io::ConsumedCanRing*> can_rings_;
  std::thread can_pump_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> dds_messages_{0};
  std::atomic<std::uint64_t> can_messages_{0};
  std::atomic<std::uint64_t> write_errors_{0};
  std::mutex close_mutex_;
  bool closed_ = false;
};

// The JSON text of one CAN frame message on the CAN channel (schema: kCanFrameJsonSchema):
// {"step":N,"time_ns":T,"id":I,"extended":b,"remote":b,"error":b,"dlc":D,"data":"HEX"}
std::string CanFrameJson(const io::ConsumedCanFrame& frame);
extern const std::string_view kCanFrameJsonSchema;

}  // namespace liftsim::replay
