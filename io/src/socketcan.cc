#include "liftsim/io/socketcan.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "liftsim/io/can_frame.h"
#include "liftsim/io/j1939.h"
#include "raw_can_socket.h"

namespace liftsim::io {
namespace {

static_assert(kCanEffFlag == CAN_EFF_FLAG && kCanRtrFlag == CAN_RTR_FLAG &&
                  kCanErrFlag == CAN_ERR_FLAG && kCanSffMask == CAN_SFF_MASK &&
                  kCanEffMask == CAN_EFF_MASK && kCanErrMask == CAN_ERR_MASK,
              "can_frame.h constants must equal <linux/can.h>");

std::int64_t MonotonicNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

bool ValidIfaceName(const std::string& name) {
  if (name.empty() || name.size() >= IFNAMSIZ) return false;
  for (char c : name) {
    if (c == '/' || c == ':' || c == ' ' || c == '\t' || c == '\n') return false;
  }
  return true;
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> SocketCanPgnFilters(
    const std::vector<std::uint32_t>& pgns) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> filters;
  for (std::uint32_t pgn : pgns) {
    const std::uint32_t mask = J1939PgnMask(pgn);
    filters.emplace_back(((pgn << 8) & mask) | kCanEffFlag, mask | kCanEffFlag);
  }
  return filters;
}

SocketCanReceiver::SocketCanReceiver(SocketCanOptions options) : options_(std::move(options)) {}

SocketCanReceiver::~SocketCanReceiver() {
  Stop();
}

bool SocketCanReceiver::Start(std::string* error) {
  const std::string& iface = options_.iface;
  if (fd_ >= 0) {
    *error = "SocketCAN receiver already started";
    return false;
  }
  if (!ValidIfaceName(iface)) {
    *error = "bad CAN interface name '" + iface + "'";
    return false;
  }
  if (options_.pgns.size() > 512) {
    *error = "too many CAN filters (" + std::to_string(options_.pgns.size()) + ", at most 512)";
    return false;
  }
  std::optional<std::vector<can_filter>> filters;  // none: every frame
  if (!options_.pgns.empty()) {
    filters.emplace();
    for (const auto& [id, mask] : SocketCanPgnFilters(options_.pgns)) {
      filters->push_back(can_filter{id, mask});
    }
  }
  const int fd = OpenRawCanSocket(iface, 0, filters, error);
  if (fd < 0) return false;
  fd_ = fd;
  stop_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { Run(); });
  return true;
}

void SocketCanReceiver::Stop() {
  stop_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
}

SocketCanCounters SocketCanReceiver::counters() const {
  SocketCanCounters c;
  c.frames = frames_.load(std::memory_order_relaxed);
  c.ring_overflows = ring_.overflow_count();
  c.receive_errors = receive_errors_.load(std::memory_order_relaxed);
  return c;
}

void SocketCanReceiver::Run() noexcept {
  pollfd pfd{fd_, POLLIN, 0};
  while (!stop_.load(std::memory_order_relaxed)) {
    if (poll(&pfd, 1, options_.poll_timeout_ms) <= 0) continue;
    can_frame raw{};
    const ssize_t n = read(fd_, &raw, sizeof raw);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    // CAN FD frames are not enabled (no CAN_RAW_FD_FRAMES), so every frame is sizeof(can_frame).
    if (n != static_cast<ssize_t>(sizeof raw)) {
      receive_errors_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    TimedCanFrame timed{FrameFromLinuxCanId(raw.can_id), MonotonicNowNs()};
    timed.frame.dlc = raw.len > kCanMaxDlc ? kCanMaxDlc : raw.len;
    if (!timed.frame.remote) std::memcpy(timed.frame.data.data(), raw.data, timed.frame.dlc);
    frames_.fetch_add(1, std::memory_order_relaxed);
    ring_.TryPush(timed);
  }
}

}  // namespace liftsim::io
