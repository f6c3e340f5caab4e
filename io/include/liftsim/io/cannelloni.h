#pragma once
// The cannelloni UDP tunnel format, protocol version 2 (all multi-byte fields big-endian):
//   header: u8 version (2) | u8 opcode (0 = DATA) | u8 sequence number | u16 frame count
//   frame:  u32 can_id (Linux id with EFF/RTR/ERR flags) | u8 len | [u8 flags, only if len & 0x80
//           (CAN FD)] | len & 0x7F data bytes (none for remote frames)
// liftsim accepts classic frames only: CAN FD frames and classic frames with len > 8 are skipped
// and reported frame by frame; a datagram that breaks the format is reported as an error.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "liftsim/io/can_frame.h"

namespace liftsim::io {

inline constexpr std::uint8_t kCannelloniVersion = 2;
inline constexpr std::uint8_t kCannelloniOpData = 0;
inline constexpr std::size_t kCannelloniHeaderBytes = 5;
inline constexpr std::uint8_t kCannelloniFdFlag = 0x80;  // in the len byte
// Largest datagram the sender writes [bytes]: an Ethernet MTU less the IPv4 and UDP headers, so
// datagrams also fit a real cannelloni peer's receive buffer.
inline constexpr std::size_t kCannelloniMaxDatagramBytes = 1472;

enum class CannelloniError {
  kNone,
  kTruncatedHeader,  // fewer than 5 bytes
  kWrongVersion,
  kWrongOpcode,
  kTruncatedFrame,  // the datagram ends inside a frame, or before `count` frames
  kTrailingBytes,   // bytes left after `count` frames
};

const char* CannelloniErrorName(CannelloniError error);

struct CannelloniDecodeResult {
  std::uint8_t seq = 0;
  std::uint16_t declared_count = 0;  // the header's frame count
  std::vector<CanFrame> frames;      // accepted classic frames, in datagram order
  int rejected_frames = 0;           // well-formed frames not accepted (CAN FD, len > 8)
  // One reason per rejected frame ("frame 2 (can_id 0x8CFDD633): CAN FD frames are not
  // supported"), at most kMaxReasons of them (rejected_frames counts all).
  std::vector<std::string> rejections;
  CannelloniError error = CannelloniError::kNone;
  std::string error_message;  // empty when error == kNone

  static constexpr std::size_t kMaxReasons = 16;
  bool ok() const { return error == CannelloniError::kNone; }
  void Clear();  // keeps the vectors' capacity, so a reused result does not allocate per datagram
};

// Decodes one datagram. Never fails hard: on a format error, `frames` holds the frames decoded
// before the error and `error`/`error_message` say what is wrong.
void DecodeCannelloni(std::span<const std::uint8_t> datagram, CannelloniDecodeResult* result);
CannelloniDecodeResult DecodeCannelloni(std::span<const std::uint8_t> datagram);

// Bytes one classic frame takes in a datagram: 5 + dlc (5 for remote frames).
std::size_t CannelloniFrameBytes(const CanFrame& frame);

// Encodes one DATA datagram with all of `frames` (at most 65535; dlc is taken as min(dlc, 8)).
// Callers that need datagrams under a size limit split the frames (see CannelloniUdpSender).
std::vector<std::uint8_t> EncodeCannelloni(std::uint8_t seq, std::span<const CanFrame> frames);

}  // namespace liftsim::io
