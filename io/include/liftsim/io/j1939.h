#pragma once
// SAE J1939 29-bit identifiers: priority (3 bits) | EDP | DP | PDU format PF (8) | PDU specific PS
// (8) | source address (8). PF < 240 is PDU1: PS is a destination address and not part of the
// PGN. PF >= 240 is PDU2: PS is the group extension and part of the PGN. Frames are matched on
// the PGN (`id & 0x03FFFF00` for PDU2 PGNs), never on the source address (vendors differ).

#include <cstdint>

#include "liftsim/io/can_frame.h"

namespace liftsim::io {

// Parameter group numbers of the joystick messages (J1939-71).
inline constexpr std::uint32_t kPgnBjm1 = 0xFDD6;  // 64982 Basic Joystick Message 1
inline constexpr std::uint32_t kPgnEjm1 = 0xFDD7;  // 64983 Extended Joystick Message 1
inline constexpr std::uint32_t kPgnBjm2 = 0xFDD8;  // 64984 Basic Joystick Message 2
inline constexpr std::uint32_t kPgnBjm3 = 0xFDDA;  // 64986 Basic Joystick Message 3

inline constexpr std::uint8_t kJ1939GlobalAddress = 0xFF;
inline constexpr std::uint8_t kJoystickPriority = 3;  // default priority of the BJM messages

constexpr std::uint8_t J1939Priority(std::uint32_t id) {
  return static_cast<std::uint8_t>((id >> 26) & 0x7);
}
constexpr std::uint8_t J1939SourceAddress(std::uint32_t id) {
  return static_cast<std::uint8_t>(id & 0xFF);
}
constexpr bool J1939IsPdu2(std::uint32_t pgn) {
  return ((pgn >> 8) & 0xFF) >= 240;
}

// The PGN of an id: EDP, DP, PF and, for PDU2 only, PS.
constexpr std::uint32_t J1939Pgn(std::uint32_t id) {
  const std::uint32_t pgn = (id >> 8) & 0x3FFFF;
  return J1939IsPdu2(pgn) ? pgn : (pgn & 0x3FF00);
}

// The destination address of a PDU1 id, the global address for PDU2.
constexpr std::uint8_t J1939DestinationAddress(std::uint32_t id) {
  return J1939IsPdu2(J1939Pgn(id)) ? kJ1939GlobalAddress
                                   : static_cast<std::uint8_t>((id >> 8) & 0xFF);
}

// The id bits that identify a PGN: 0x03FFFF00 for PDU2, 0x03FF0000 for PDU1 (PS is an address).
constexpr std::uint32_t J1939PgnMask(std::uint32_t pgn) {
  return J1939IsPdu2(pgn) ? 0x03FFFF00U : 0x03FF0000U;
}

constexpr bool J1939MatchesPgn(std::uint32_t id, std::uint32_t pgn) {
  return (id & J1939PgnMask(pgn)) == ((pgn << 8) & J1939PgnMask(pgn));
}

// A 29-bit id; for a PDU1 PGN, PS is the destination address.
constexpr std::uint32_t J1939Id(std::uint8_t priority, std::uint32_t pgn,
                                std::uint8_t source_address,
                                std::uint8_t destination = kJ1939GlobalAddress) {
  std::uint32_t id =
      (static_cast<std::uint32_t>(priority & 0x7) << 26) | ((pgn & 0x3FFFF) << 8) | source_address;
  if (!J1939IsPdu2(pgn)) id = (id & ~0xFF00U) | (static_cast<std::uint32_t>(destination) << 8);
  return id;
}

// J1939 frames are extended data frames.
constexpr bool IsJ1939Frame(const CanFrame& frame) {
  return frame.extended && !frame.remote && !frame.error;
}

// "BJM1", "EJM1", "BJM2", "BJM3", or nullptr for other PGNs.
const char* JoystickPgnName(std::uint32_t pgn);

}  // namespace liftsim::io
