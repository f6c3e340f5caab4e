#pragma once
// Opening a bound SocketCAN CAN_RAW socket, shared by the receiver and the transmitter.

#include <linux/can.h>

#include <optional>
#include <string>
#include <vector>

namespace liftsim::io {

// Looks the interface up (first, so a typo reads as such on any kernel), opens a CAN_RAW socket
// with `extra_socket_flags` (e.g. SOCK_NONBLOCK), sets the receive filters and binds it.
// `filters`: std::nullopt receives every frame, an empty vector none (a send-only socket).
// Returns the descriptor, or -1 with a one-line reason in *error.
int OpenRawCanSocket(const std::string& iface, int extra_socket_flags,
                     const std::optional<std::vector<can_filter>>& filters, std::string* error);

}  // namespace liftsim::io
