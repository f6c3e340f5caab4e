// SocketCanTransmitter: CAN_RAW send on one interface (can_transmitter.h).

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "liftsim/io/can_transmitter.h"
#include "raw_can_socket.h"

namespace liftsim::io {
namespace {

std::string ErrnoText(int e) {
  return std::generic_category().message(e);
}

bool ValidIfaceName(const std::string& name) {
  if (name.empty() || name.size() >= IFNAMSIZ) return false;
  for (char c : name) {
    if (c == '/' || c == ':' || c == ' ' || c == '\t' || c == '\n') return false;
  }
  return true;
}

}  // namespace

SocketCanTransmitter::SocketCanTransmitter(std::string iface, int tx_wait_ms)
    : iface_(std::move(iface)), tx_wait_ms_(tx_wait_ms < 0 ? 0 : tx_wait_ms) {}

SocketCanTransmitter::~SocketCanTransmitter() {
  std::string ignored;
  Close(&ignored);
}

bool SocketCanTransmitter::Open(std::string* error) {
  if (fd_ >= 0) {
    *error = "SocketCAN transmitter already open";
    return false;
  }
  if (!ValidIfaceName(iface_)) {
    *error = "bad CAN interface name '" + iface_ + "'";
    return false;
  }
  // Send only: an empty receive filter keeps the socket's receive queue empty.
  const int fd = OpenRawCanSocket(iface_, SOCK_NONBLOCK, std::vector<can_filter>{}, error);
  if (fd < 0) return false;
  fd_ = fd;
  return true;
}

bool SocketCanTransmitter::Send(std::span<const TimedCanFrame> frames, std::string* error) {
  if (fd_ < 0) {
    CountError();
    CountDropped(frames.size());
    *error = Describe() + ": not open";
    return false;
  }
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;
  int last_errno = 0;
  for (const TimedCanFrame& timed : frames) {
    can_frame raw{};
    raw.can_id = ToLinuxCanId(timed.frame);
    raw.len = timed.frame.dlc > kCanMaxDlc ? kCanMaxDlc : timed.frame.dlc;
    if (!timed.frame.remote) std::memcpy(raw.data, timed.frame.data.data(), raw.len);
    bool waited = false;
    for (;;) {
      const ssize_t n = write(fd_, &raw, sizeof raw);
      if (n == static_cast<ssize_t>(sizeof raw)) {
        ++sent;
        break;
      }
      const int e = n < 0 ? errno : EIO;
      if (e == EINTR) continue;
      // A full transmit queue: wait once for room, then drop (never block for long).
      if ((e == ENOBUFS || e == EAGAIN || e == EWOULDBLOCK) && !waited && tx_wait_ms_ > 0) {
        waited = true;
        pollfd pfd{fd_, POLLOUT, 0};
        poll(&pfd, 1, tx_wait_ms_);
        continue;
      }
      last_errno = e;
      ++dropped;
      break;
    }
  }
  CountSent(sent);
  if (dropped > 0) {
    CountDropped(dropped);
    CountError();
    *error = Describe() + ": " + std::to_string(dropped) + " of " + std::to_string(frames.size()) +
             " frames not sent (" + ErrnoText(last_errno) + ")";
    return false;
  }
  return true;
}

bool SocketCanTransmitter::Close(std::string* /*error*/) {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  return true;
}

}  // namespace liftsim::io
