#pragma once
// Where liftsim sends CAN frames (the HIL feedback): one interface, three transports, chosen by
// the same SPEC syntax as the CAN input (can_source.h):
//   can:IFACE         SocketCAN raw socket on IFACE (send only; e.g. can:vcan0)
//   udp://HOST:PORT   cannelloni UDP datagrams to HOST:PORT (a loopback host unless
//                     allow_non_loopback; PORT 1..65535)
//   candump:FILE      a candump log written to FILE (`candump -L` format, replayable with
//                     `canplayer -I FILE vcan0=liftsim`); time stamps are the frames' time_ns
// Transmitters are used from one thread (the feedback sender's); they are not thread-safe.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "liftsim/io/can_frame.h"
#include "liftsim/io/can_source.h"
#include "liftsim/io/udp_transport.h"

namespace liftsim::io {

struct CanTransmitterCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_dropped = 0;  // not sent: a full transmit queue, a send or write error
  std::uint64_t errors = 0;          // failed Send() calls
};

class CanTransmitter {
 public:
  virtual ~CanTransmitter() = default;
  // Sends the frames in order. False with a one-line reason when any frame could not be sent
  // (the rest are still tried; the counters say how many went out).
  virtual bool Send(std::span<const TimedCanFrame> frames, std::string* error) = 0;
  // Flushes and closes (idempotent). False with a reason on a write error.
  virtual bool Close(std::string* error) = 0;
  // The SPEC this transmitter was opened from, e.g. "can:vcan0".
  virtual std::string Describe() const = 0;
  // Readable from any thread.
  CanTransmitterCounters counters() const;

 protected:
  void CountSent(std::uint64_t n) { sent_.fetch_add(n, std::memory_order_relaxed); }
  void CountDropped(std::uint64_t n) { dropped_.fetch_add(n, std::memory_order_relaxed); }
  void CountError() { errors_.fetch_add(1, std::memory_order_relaxed); }

 private:
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> errors_{0};
};

// SocketCAN raw send. The socket receives nothing (an empty CAN_RAW_FILTER); frames are looped
// back to the other sockets on the host as usual (so `candump` on the same vcan sees them). When
// the transmit queue is full (ENOBUFS / EAGAIN, a real bus under load or without a peer that
// acknowledges), the sender waits up to `tx_wait_ms` for room, then drops the frame and counts
// it: it never blocks for long.
class SocketCanTransmitter final : public CanTransmitter {
 public:
  explicit SocketCanTransmitter(std::string iface, int tx_wait_ms = 10);
  ~SocketCanTransmitter() override;
  SocketCanTransmitter(const SocketCanTransmitter&) = delete;
  SocketCanTransmitter& operator=(const SocketCanTransmitter&) = delete;

  // False with a one-line reason, worded as SocketCanReceiver::Start's: "no such CAN interface
  // IFACE", "SocketCAN is not supported by this kernel (...)", "IFACE is not a CAN interface".
  bool Open(std::string* error);
  bool Send(std::span<const TimedCanFrame> frames, std::string* error) override;
  bool Close(std::string* error) override;
  std::string Describe() const override { return "can:" + iface_; }

 private:
  std::string iface_;
  int tx_wait_ms_;
  int fd_ = -1;
};

// cannelloni UDP datagrams (CannelloniUdpSender: the network rule applies).
class CannelloniUdpTransmitter final : public CanTransmitter {
 public:
  explicit CannelloniUdpTransmitter(UdpSenderOptions options);
  bool Open(std::string* error);
  bool Send(std::span<const TimedCanFrame> frames, std::string* error) override;
  bool Close(std::string* error) override;
  std::string Describe() const override;

 private:
  UdpSenderOptions options_;
  CannelloniUdpSender sender_;
  std::vector<CanFrame> batch_;
};

// A candump log file, one FormatCandumpLine() a frame. Lines are buffered and written in large
// blocks; Close() flushes.
class CandumpFileTransmitter final : public CanTransmitter {
 public:
  // `iface` is the interface name written in each line.
  CandumpFileTransmitter(std::string path, std::string iface = "liftsim");
  ~CandumpFileTransmitter() override;
  CandumpFileTransmitter(const CandumpFileTransmitter&) = delete;
  CandumpFileTransmitter& operator=(const CandumpFileTransmitter&) = delete;

  // Creates (truncates) the file. False with "FILE: cannot create the candump log (...)".
  bool Open(std::string* error);
  bool Send(std::span<const TimedCanFrame> frames, std::string* error) override;
  bool Close(std::string* error) override;
  std::string Describe() const override { return "candump:" + path_; }

 private:
  std::string path_;
  std::string iface_;
  std::FILE* file_ = nullptr;
  bool write_failed_ = false;
};

struct CanTransmitterOptions {
  bool allow_non_loopback = false;        // UDP: only when the user explicitly configures it
  std::string candump_iface = "liftsim";  // candump: the interface name in the log lines
  int socketcan_tx_wait_ms = 10;
};

// Opens the transmitter of a parsed SPEC (ParseCanSpec). nullptr with a one-line reason naming
// the spec on failure (a UDP spec with port 0 is refused: there is nobody to send to).
std::unique_ptr<CanTransmitter> OpenCanTransmitter(const CanSpec& spec,
                                                   const CanTransmitterOptions& options,
                                                   std::string* error);

}  // namespace liftsim::io
