#include "liftsim/io/loopback.h"

namespace liftsim::io {

std::optional<std::uint32_t> ParseIpv4(std::string_view host) {
  if (host == "localhost") return 0x7F000001U;
  std::uint32_t address = 0;
  int parts = 0;
  std::size_t i = 0;
  while (parts < 4) {
    // One decimal part of 1..3 digits, 0..255.
    std::uint32_t part = 0;
    int digits = 0;
    while (i < host.size() && host[i] >= '0' && host[i] <= '9' && digits < 4) {
      part = part * 10 + static_cast<std::uint32_t>(host[i] - '0');
      ++i;
      ++digits;
    }
    if (digits == 0 || digits > 3 || part > 255) return std::nullopt;
    address = (address << 8) | part;
    ++parts;
    if (parts < 4) {
      if (i >= host.size() || host[i] != '.') return std::nullopt;
      ++i;
    }
  }
  if (i != host.size()) return std::nullopt;
  return address;
}

std::string FormatIpv4(std::uint32_t address) {
  return std::to_string(address >> 24) + "." + std::to_string((address >> 16) & 0xFF) + "." +
         std::to_string((address >> 8) & 0xFF) + "." + std::to_string(address & 0xFF);
}

std::string CheckUdpHost(std::string_view host, bool allow_non_loopback) {
  const std::optional<std::uint32_t> address = ParseIpv4(host);
  if (!address) {
    return "host '" + std::string(host) +
           "' is not an IPv4 address (use a dotted quad such as 127.0.0.1, or localhost)";
  }
  if (!IsLoopbackIpv4(*address) && !allow_non_loopback) {
    return "host " + std::string(host) +
           " is not a loopback address (the network rule keeps UDP traffic on 127.0.0.0/8)";
  }
  return {};
}

}  // namespace liftsim::io
