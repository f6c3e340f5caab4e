#include "liftsim/io/can_transmitter.h"

#include <cerrno>
#include <system_error>
#include <utility>

#include "liftsim/io/candump_log.h"

namespace liftsim::io {

CanTransmitterCounters CanTransmitter::counters() const {
  CanTransmitterCounters c;
  c.frames_sent = sent_.load(std::memory_order_relaxed);
  c.frames_dropped = dropped_.load(std::memory_order_relaxed);
  c.errors = errors_.load(std::memory_order_relaxed);
  return c;
}

// --- cannelloni UDP --------------------------------------------------------------------------

CannelloniUdpTransmitter::CannelloniUdpTransmitter(UdpSenderOptions options)
    : options_(options), sender_(std::move(options)) {}

bool CannelloniUdpTransmitter::Open(std::string* error) {
  return sender_.Open(error);
}

bool CannelloniUdpTransmitter::Send(std::span<const TimedCanFrame> frames, std::string* error) {
  if (frames.empty()) return true;
  batch_.clear();
  for (const TimedCanFrame& f : frames)
    batch_.push_back(f.frame);
  if (!sender_.Send(batch_, error)) {
    // Datagrams before the failing one may have gone out; all frames of this call count as
    // dropped (the split is not visible from here; a call normally fits one datagram).
    CountError();
    CountDropped(batch_.size());
    *error = Describe() + ": " + *error;
    return false;
  }
  CountSent(batch_.size());
  return true;
}

bool CannelloniUdpTransmitter::Close(std::string* /*error*/) {
  return true;  // the socket closes with the sender
}

std::string CannelloniUdpTransmitter::Describe() const {
  return "udp://" + options_.host + ":" + std::to_string(options_.port);
}

// --- candump log file ------------------------------------------------------------------------

CandumpFileTransmitter::CandumpFileTransmitter(std::string path, std::string iface)
    : path_(std::move(path)), iface_(std::move(iface)) {}

CandumpFileTransmitter::~CandumpFileTransmitter() {
  std::string ignored;
  Close(&ignored);
}

bool CandumpFileTransmitter::Open(std::string* error) {
  if (file_ != nullptr) {
    *error = path_ + ": candump log already open";
    return false;
  }
  file_ = std::fopen(path_.c_str(), "w");
  if (file_ == nullptr) {
    *error =
        path_ + ": cannot create the candump log (" + std::generic_category().message(errno) + ")";
    return false;
  }
  // A large buffer: the file is written in blocks, not a line at a time.
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  return true;
}

bool CandumpFileTransmitter::Send(std::span<const TimedCanFrame> frames, std::string* error) {
  if (file_ == nullptr) {
    CountError();
    CountDropped(frames.size());
    *error = path_ + ": candump log not open";
    return false;
  }
  std::uint64_t written = 0;
  for (const TimedCanFrame& f : frames) {
    std::string line = FormatCandumpLine(f, iface_);
    line.push_back('\n');
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) break;
    ++written;
  }
  CountSent(written);
  if (written != frames.size()) {
    write_failed_ = true;
    CountError();
    CountDropped(frames.size() - written);
    *error = path_ + ": write error (" + std::generic_category().message(errno) + ")";
    return false;
  }
  return true;
}

bool CandumpFileTransmitter::Close(std::string* error) {
  if (file_ == nullptr) return true;
  const bool flushed = std::fflush(file_) == 0;
  const int e = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed || write_failed_) {
    *error = path_ + ": write error" +
             (flushed && closed ? std::string() : " (" + std::generic_category().message(e) + ")");
    return false;
  }
  return true;
}

// --- from a SPEC -----------------------------------------------------------------------------

std::unique_ptr<CanTransmitter> OpenCanTransmitter(const CanSpec& spec,
                                                   const CanTransmitterOptions& options,
                                                   std::string* error) {
  const std::string name = FormatCanSpec(spec);
  const auto fail = [&](const std::string& why) -> std::unique_ptr<CanTransmitter> {
    *error = "CAN spec '" + name + "': " + why;
    return nullptr;
  };
  std::string why;
  switch (spec.kind) {
    case CanSpecKind::kSocketCan: {
      auto t = std::make_unique<SocketCanTransmitter>(spec.iface, options.socketcan_tx_wait_ms);
      if (!t->Open(&why)) return fail(why);
      return t;
    }
    case CanSpecKind::kUdp: {
      if (spec.port == 0) return fail("port 0: a UDP destination needs a port in 1..65535");
      UdpSenderOptions o;
      o.host = spec.host;
      o.port = spec.port;
      o.allow_non_loopback = options.allow_non_loopback;
      auto t = std::make_unique<CannelloniUdpTransmitter>(o);
      if (!t->Open(&why)) return fail(why);
      return t;
    }
    case CanSpecKind::kCandump: {
      auto t = std::make_unique<CandumpFileTransmitter>(spec.path, options.candump_iface);
      if (!t->Open(&why)) return fail(why);
      return t;
    }
  }
  return fail("unknown kind");
}

}  // namespace liftsim::io
