#include "raw_can_socket.h"

#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace liftsim::io {
namespace {

std::string ErrnoText(int e) {
  return std::system_category().message(e);
}

}  // namespace

int OpenRawCanSocket(const std::string& iface, int extra_socket_flags,
                     const std::optional<std::vector<can_filter>>& filters, std::string* error) {
  if (if_nametoindex(iface.c_str()) == 0) {
    *error = "no such CAN interface " + iface;
    return -1;
  }
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC | extra_socket_flags, CAN_RAW);
  if (fd < 0) {
    const int e = errno;
    if (e == EAFNOSUPPORT || e == EPROTONOSUPPORT) {
      *error = "SocketCAN is not supported by this kernel (socket(PF_CAN, SOCK_RAW, CAN_RAW): " +
               ErrnoText(e) + ")";
    } else {
      *error = "cannot open a CAN_RAW socket: " + ErrnoText(e);
    }
    return -1;
  }
  const auto fail = [&](std::string message) {
    *error = std::move(message);
    close(fd);
    return -1;
  };
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, iface.c_str(), iface.size() + 1);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
    if (errno == ENODEV) return fail("no such CAN interface " + iface);
    return fail("SIOCGIFINDEX " + iface + ": " + ErrnoText(errno));
  }
  if (filters) {
    const void* data = filters->empty() ? nullptr : filters->data();
    const auto size = static_cast<socklen_t>(filters->size() * sizeof(can_filter));
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, data, size) != 0) {
      return fail("CAN_RAW_FILTER on " + iface + ": " + ErrnoText(errno));
    }
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = ifr.ifr_ifindex;
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    if (errno == ENODEV) return fail(iface + " is not a CAN interface");
    return fail("bind " + iface + ": " + ErrnoText(errno));
  }
  return fd;
}

}  // namespace liftsim::io
