#include "liftsim/io/can_source.h"

#include <utility>

#include "liftsim/io/candump_log.h"
#include "liftsim/io/loopback.h"

namespace liftsim::io {
namespace {

constexpr std::string_view kUdpPrefix = "udp://";
constexpr std::string_view kCandumpPrefix = "candump:";
constexpr std::string_view kCanPrefix = "can:";

CanSpecResult Fail(std::string_view text, const std::string& why) {
  CanSpecResult result;
  result.error = "CAN spec '" + std::string(text) + "': " + why;
  return result;
}

bool ParsePort(std::string_view s, std::uint16_t* port) {
  if (s.empty() || s.size() > 5) return false;
  unsigned v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<unsigned>(c - '0');
  }
  if (v > 65535) return false;
  *port = static_cast<std::uint16_t>(v);
  return true;
}

bool ValidIface(std::string_view s) {
  if (s.empty() || s.size() > 15) return false;  // IFNAMSIZ - 1
  for (char c : s) {
    if (c == '/' || c == ':' || c == ' ' || c == '\t') return false;
  }
  return true;
}

}  // namespace

CanSpecResult ParseCanSpec(std::string_view text, CanSpecOptions options) {
  CanSpecResult result;
  CanSpec& spec = result.spec;
  if (text.starts_with(kUdpPrefix)) {
    const std::string_view rest = text.substr(kUdpPrefix.size());
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos) return Fail(text, "expected udp://HOST:PORT");
    spec.kind = CanSpecKind::kUdp;
    spec.host = std::string(rest.substr(0, colon));
    if (!ParsePort(rest.substr(colon + 1), &spec.port)) {
      return Fail(text,
                  "port '" + std::string(rest.substr(colon + 1)) + "' is not a number in 0..65535");
    }
    const std::string problem = CheckUdpHost(spec.host, options.allow_non_loopback);
    if (!problem.empty()) return Fail(text, problem);
    return result;
  }
  if (text.starts_with(kCandumpPrefix)) {
    spec.kind = CanSpecKind::kCandump;
    spec.path = std::string(text.substr(kCandumpPrefix.size()));
    if (spec.path.empty()) return Fail(text, "expected candump:FILE");
    return result;
  }
  if (text.starts_with(kCanPrefix)) {
    spec.kind = CanSpecKind::kSocketCan;
    spec.iface = std::string(text.substr(kCanPrefix.size()));
    if (!ValidIface(spec.iface)) {
      return Fail(text, "expected can:IFACE with an interface name of 1..15 characters");
    }
    return result;
  }
  return Fail(text, "expected udp://127.0.0.1:PORT, candump:FILE or can:IFACE");
}

std::string FormatCanSpec(const CanSpec& spec) {
  switch (spec.kind) {
    case CanSpecKind::kUdp:
      return "udp://" + spec.host + ":" + std::to_string(spec.port);
    case CanSpecKind::kCandump:
      return "candump:" + spec.path;
    case CanSpecKind::kSocketCan:
      return "can:" + spec.iface;
  }
  return "";
}

std::unique_ptr<CanSource> CanSource::Open(const CanSpec& spec, const CanSourceOptions& options,
                                           std::string* error) {
  std::unique_ptr<CanSource> source(new CanSource(spec));
  const std::string name = FormatCanSpec(spec);
  std::string why;
  switch (spec.kind) {
    case CanSpecKind::kUdp: {
      UdpReceiverOptions udp;
      udp.host = spec.host;
      udp.port = spec.port;
      udp.allow_non_loopback = options.allow_non_loopback;
      source->udp_ = std::make_unique<CannelloniUdpReceiver>(udp);
      if (!source->udp_->Start(&why)) {
        *error = "CAN source " + name + ": " + why;
        return nullptr;
      }
      source->ring_source_ = std::make_unique<RingFrameSource>(source->udp_->ring());
      source->active_ = source->ring_source_.get();
      break;
    }
    case CanSpecKind::kSocketCan: {
      SocketCanOptions can;
      can.iface = spec.iface;
      can.pgns = options.socketcan_pgns;
      source->socketcan_ = std::make_unique<SocketCanReceiver>(can);
      if (!source->socketcan_->Start(&why)) {
        *error = "CAN source " + name + ": " + why;
        return nullptr;
      }
      source->ring_source_ = std::make_unique<RingFrameSource>(source->socketcan_->ring());
      source->active_ = source->ring_source_.get();
      break;
    }
    case CanSpecKind::kCandump: {
      CandumpLog log = LoadCandumpLog(spec.path);
      if (!log.ok()) {
        *error = "CAN source " + name + ": " + log.error;
        return nullptr;
      }
      source->log_ = std::make_unique<LogFrameSource>(std::move(log.frames));
      source->active_ = source->log_.get();
      break;
    }
  }
  return source;
}

CanSource::~CanSource() {
  // Stop the receiver threads before the rings they write go away.
  if (udp_) udp_->Stop();
  if (socketcan_) socketcan_->Stop();
}

bool CanSource::Next(std::int64_t sim_time_ns, TimedCanFrame* frame) noexcept {
  return active_ != nullptr && active_->Next(sim_time_ns, frame);
}

}  // namespace liftsim::io
