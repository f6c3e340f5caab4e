#include "liftsim/io/udp_transport.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <vector>

#include "liftsim/io/loopback.h"

namespace liftsim::io {
namespace {

std::int64_t MonotonicNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// strerror() is not thread-safe; the error category's message is.
std::string Errno(const char* what) {
  return std::string(what) + ": " + std::generic_category().message(errno);
}

// Resolves and checks a host:port; false with a reason.
bool MakeAddress(const std::string& host, std::uint16_t port, bool allow_non_loopback,
                 sockaddr_in* address, std::string* error) {
  const std::string problem = CheckUdpHost(host, allow_non_loopback);
  if (!problem.empty()) {
    *error = problem;
    return false;
  }
  *address = sockaddr_in{};
  address->sin_family = AF_INET;
  address->sin_port = htons(port);
  address->sin_addr.s_addr = htonl(*ParseIpv4(host));
  return true;
}

}  // namespace

CannelloniUdpReceiver::CannelloniUdpReceiver(UdpReceiverOptions options)
    : options_(std::move(options)) {}

CannelloniUdpReceiver::~CannelloniUdpReceiver() {
  Stop();
}

bool CannelloniUdpReceiver::Start(std::string* error) {
  if (fd_ >= 0) {
    *error = "UDP receiver already started";
    return false;
  }
  const std::string where = options_.host + ":" + std::to_string(options_.port);
  sockaddr_in address{};
  if (!MakeAddress(options_.host, options_.port, options_.allow_non_loopback, &address, error)) {
    *error = "cannot bind UDP " + where + ": " + *error;
    return false;
  }
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    *error = "cannot bind UDP " + where + ": " + Errno("socket");
    return false;
  }
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    *error = "cannot bind UDP " + where + ": " + Errno("bind");
    close(fd);
    return false;
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length) != 0) {
    *error = "cannot bind UDP " + where + ": " + Errno("getsockname");
    close(fd);
    return false;
  }
  fd_ = fd;
  bound_port_ = ntohs(bound.sin_port);
  stop_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { Run(); });
  return true;
}

void CannelloniUdpReceiver::Stop() {
  stop_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
}

UdpReceiverCounters CannelloniUdpReceiver::counters() const {
  UdpReceiverCounters c;
  c.datagrams = datagrams_.load(std::memory_order_relaxed);
  c.frames = frames_.load(std::memory_order_relaxed);
  c.malformed_datagrams = malformed_.load(std::memory_order_relaxed);
  c.rejected_frames = rejected_.load(std::memory_order_relaxed);
  c.ring_overflows = ring_.overflow_count();
  c.receive_errors = receive_errors_.load(std::memory_order_relaxed);
  return c;
}

std::string CannelloniUdpReceiver::last_problem() const {
  std::lock_guard<std::mutex> lock(problem_mutex_);
  return last_problem_;
}

void CannelloniUdpReceiver::Run() noexcept {
  // The RX thread may allocate (it is not the loop thread); the buffer and the decode result are
  // reused, so a steady stream of well-formed datagrams does not.
  std::vector<std::uint8_t> buffer(65536);  // the largest UDP payload
  CannelloniDecodeResult result;
  pollfd pfd{fd_, POLLIN, 0};
  while (!stop_.load(std::memory_order_relaxed)) {
    const int ready = poll(&pfd, 1, options_.poll_timeout_ms);
    if (ready <= 0) continue;  // timeout or EINTR: check stop_ again
    const ssize_t n = recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n < 0) {
      if (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK) {
        receive_errors_.fetch_add(1, std::memory_order_relaxed);
      }
      continue;
    }
    const std::int64_t now_ns = MonotonicNowNs();
    datagrams_.fetch_add(1, std::memory_order_relaxed);
    DecodeCannelloni(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)),
                     &result);
    if (!result.ok() || result.rejected_frames > 0) {
      if (!result.ok()) malformed_.fetch_add(1, std::memory_order_relaxed);
      rejected_.fetch_add(static_cast<std::uint64_t>(result.rejected_frames),
                          std::memory_order_relaxed);
      std::lock_guard<std::mutex> lock(problem_mutex_);
      last_problem_ = !result.ok() ? result.error_message : result.rejections.front();
    }
    for (const CanFrame& frame : result.frames) {
      frames_.fetch_add(1, std::memory_order_relaxed);
      ring_.TryPush(TimedCanFrame{frame, now_ns});  // a full ring counts the overflow
    }
  }
}

CannelloniUdpSender::CannelloniUdpSender(UdpSenderOptions options) : options_(std::move(options)) {}

CannelloniUdpSender::~CannelloniUdpSender() {
  if (fd_ >= 0) close(fd_);
}

bool CannelloniUdpSender::Open(std::string* error) {
  const std::string where = options_.host + ":" + std::to_string(options_.port);
  if (fd_ >= 0) {
    *error = "UDP sender already open";
    return false;
  }
  sockaddr_in address{};
  if (!MakeAddress(options_.host, options_.port, options_.allow_non_loopback, &address, error)) {
    *error = "cannot send to UDP " + where + ": " + *error;
    return false;
  }
  if (options_.port == 0) {
    *error = "cannot send to UDP " + where + ": port 0";
    return false;
  }
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    *error = "cannot send to UDP " + where + ": " + Errno("socket");
    return false;
  }
  // connect() fixes the only destination this socket can send to.
  if (connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    *error = "cannot send to UDP " + where + ": " + Errno("connect");
    close(fd);
    return false;
  }
  fd_ = fd;
  return true;
}

bool CannelloniUdpSender::SendRaw(std::span<const std::uint8_t> datagram, std::string* error) {
  if (fd_ < 0) {
    *error = "UDP sender not open";
    return false;
  }
  const ssize_t n = send(fd_, datagram.data(), datagram.size(), 0);
  if (n < 0 || static_cast<std::size_t>(n) != datagram.size()) {
    *error = Errno("send");
    return false;
  }
  ++datagrams_sent_;
  return true;
}

bool CannelloniUdpSender::Send(std::span<const CanFrame> frames, std::string* error) {
  std::size_t begin = 0;
  while (begin < frames.size()) {
    // As many frames as fit the size limit (always at least one), at most 65535.
    std::size_t end = begin;
    std::size_t bytes = kCannelloniHeaderBytes;
    while (end < frames.size() && end - begin < 0xFFFF) {
      const std::size_t next = bytes + CannelloniFrameBytes(frames[end]);
      if (end > begin && next > options_.max_datagram_bytes) break;
      bytes = next;
      ++end;
    }
    const std::vector<std::uint8_t> datagram =
        EncodeCannelloni(seq_, frames.subspan(begin, end - begin));
    if (!SendRaw(datagram, error)) return false;
    ++seq_;
    begin = end;
  }
  return true;
}

}  // namespace liftsim::io
