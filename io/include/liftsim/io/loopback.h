#pragma once
// The project's network rule: UDP traffic stays on the loopback network (127.0.0.0/8) unless the
// user explicitly configures otherwise. These helpers parse and check the IPv4 hosts io uses.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace liftsim::io {

// A dotted-quad IPv4 address ("127.0.0.1"), or "localhost" as 127.0.0.1, in host byte order.
// Host names other than "localhost" are not resolved: nullopt.
std::optional<std::uint32_t> ParseIpv4(std::string_view host);

constexpr bool IsLoopbackIpv4(std::uint32_t address) {
  return (address >> 24) == 127;
}

std::string FormatIpv4(std::uint32_t address);

// Checks a host for a socket io opens: empty when it may be used, otherwise a one-line reason
// ("host 10.0.0.1 is not a loopback address ..."). Non-loopback addresses pass only with
// allow_non_loopback.
std::string CheckUdpHost(std::string_view host, bool allow_non_loopback);

}  // namespace liftsim::io
