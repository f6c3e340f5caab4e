#pragma once
// A minimal SocketCAN raw receiver (`can:IFACE`): classic frames from one interface into a ring,
// filtered in the kernel on the J1939 PGNs in use. Needs a Linux kernel with CAN support
// (CONFIG_CAN, CONFIG_CAN_RAW; vcan for virtual buses).

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "liftsim/io/frame_source.h"

namespace liftsim::io {

struct SocketCanOptions {
  std::string iface;                // e.g. "can0", "vcan0"
  std::vector<std::uint32_t> pgns;  // J1939 PGNs to receive (extended frames only); empty: all
  int poll_timeout_ms = 20;         // how often the RX thread checks for Stop()
};

struct SocketCanCounters {
  std::uint64_t frames = 0;          // received classic frames (pushed or overflowed)
  std::uint64_t ring_overflows = 0;  // frames dropped because the ring was full
  std::uint64_t receive_errors = 0;  // read() failures other than EINTR/EAGAIN, short reads
};

// Kernel filters for `pgns`: id (pgn << 8) | CAN_EFF_FLAG, mask J1939PgnMask(pgn) | CAN_EFF_FLAG
// (0x03FFFF00 | CAN_EFF_FLAG for PDU2 PGNs), so any priority and source address match. Exposed
// for tests; pairs of (can_id, can_mask).
std::vector<std::pair<std::uint32_t, std::uint32_t>> SocketCanPgnFilters(
    const std::vector<std::uint32_t>& pgns);

// Opens a CAN_RAW socket bound to the interface and runs an RX thread that stamps each frame with
// CLOCK_MONOTONIC [ns] and pushes it into ring().
class SocketCanReceiver {
 public:
  explicit SocketCanReceiver(SocketCanOptions options);
  ~SocketCanReceiver();
  SocketCanReceiver(const SocketCanReceiver&) = delete;
  SocketCanReceiver& operator=(const SocketCanReceiver&) = delete;

  // False with a one-line reason: "SocketCAN is not supported by this kernel (...)", "no such
  // CAN interface IFACE", "IFACE is not a CAN interface", ...
  bool Start(std::string* error);
  void Stop();

  CanRxRing* ring() { return &ring_; }
  SocketCanCounters counters() const;

 private:
  void Run() noexcept;

  SocketCanOptions options_;
  std::thread thread_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> receive_errors_{0};
  CanRxRing ring_;
};

}  // namespace liftsim::io
