#pragma once
// The cannelloni-compatible UDP tunnel, IPv4 only. Both ends refuse addresses outside the loopback
// network 127.0.0.0/8 unless `allow_non_loopback` is set explicitly (the project's network rule).

#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <thread>

#include "liftsim/io/can_frame.h"
#include "liftsim/io/cannelloni.h"
#include "liftsim/io/frame_source.h"

namespace liftsim::io {

struct UdpReceiverOptions {
  std::string host = "127.0.0.1";  // local address to bind
  std::uint16_t port = 0;          // 0: the kernel picks a free port (see bound_port())
  bool allow_non_loopback = false;
  int poll_timeout_ms = 20;  // how often the RX thread checks for Stop()
};

struct UdpReceiverCounters {
  std::uint64_t datagrams = 0;            // received
  std::uint64_t frames = 0;               // accepted classic frames (pushed or overflowed)
  std::uint64_t malformed_datagrams = 0;  // with a cannelloni format error
  std::uint64_t rejected_frames = 0;      // CAN FD or len > 8
  std::uint64_t ring_overflows = 0;       // frames dropped because the ring was full
  std::uint64_t receive_errors = 0;       // recv() failures other than EINTR/EAGAIN
};

// Binds a UDP socket and runs an RX thread that decodes each datagram, stamps its frames with
// CLOCK_MONOTONIC [ns] at reception and pushes them into ring() (the loop thread consumes).
// Frames decoded before a format error in a malformed datagram are still delivered.
class CannelloniUdpReceiver {
 public:
  explicit CannelloniUdpReceiver(UdpReceiverOptions options);
  ~CannelloniUdpReceiver();
  CannelloniUdpReceiver(const CannelloniUdpReceiver&) = delete;
  CannelloniUdpReceiver& operator=(const CannelloniUdpReceiver&) = delete;

  // Binds and starts the RX thread; false with a one-line reason on failure.
  bool Start(std::string* error);
  // Stops and joins the RX thread (within about poll_timeout_ms) and closes the socket.
  void Stop();

  std::uint16_t bound_port() const { return bound_port_; }
  CanRxRing* ring() { return &ring_; }
  UdpReceiverCounters counters() const;
  // Why the last malformed datagram or rejected frame was refused (diagnostics; not for the
  // loop thread: it takes a mutex).
  std::string last_problem() const;

 private:
  void Run() noexcept;

  UdpReceiverOptions options_;
  int fd_ = -1;
  std::uint16_t bound_port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  CanRxRing ring_;
  std::atomic<std::uint64_t> datagrams_{0};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> malformed_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint64_t> receive_errors_{0};
  mutable std::mutex problem_mutex_;
  std::string last_problem_;
};

struct UdpSenderOptions {
  std::string host = "127.0.0.1";  // destination
  std::uint16_t port = 0;
  bool allow_non_loopback = false;
  std::size_t max_datagram_bytes = kCannelloniMaxDatagramBytes;
};

// Sends frames as cannelloni DATA datagrams (for tests, demos and HIL feedback).
class CannelloniUdpSender {
 public:
  explicit CannelloniUdpSender(UdpSenderOptions options);
  ~CannelloniUdpSender();
  CannelloniUdpSender(const CannelloniUdpSender&) = delete;
  CannelloniUdpSender& operator=(const CannelloniUdpSender&) = delete;

  bool Open(std::string* error);
  // Sends the frames in as few datagrams as max_datagram_bytes allows, with consecutive
  // sequence numbers.
  bool Send(std::span<const CanFrame> frames, std::string* error);
  // Sends bytes as one datagram as they are (tests of malformed input).
  bool SendRaw(std::span<const std::uint8_t> datagram, std::string* error);

  std::uint64_t datagrams_sent() const { return datagrams_sent_; }

 private:
  UdpSenderOptions options_;
  int fd_ = -1;
  std::uint8_t seq_ = 0;
  std::uint64_t datagrams_sent_ = 0;
};

}  // namespace liftsim::io
