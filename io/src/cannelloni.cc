#include "liftsim/io/cannelloni.h"

#include <algorithm>
#include <cstdio>

namespace liftsim::io {
namespace {

std::uint32_t ReadU32Be(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}

void AppendU32Be(std::uint32_t v, std::vector<std::uint8_t>* out) {
  out->push_back(static_cast<std::uint8_t>(v >> 24));
  out->push_back(static_cast<std::uint8_t>(v >> 16));
  out->push_back(static_cast<std::uint8_t>(v >> 8));
  out->push_back(static_cast<std::uint8_t>(v));
}

std::string FrameLabel(std::size_t index, std::uint32_t can_id) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame %zu (can_id 0x%08X)", index, static_cast<unsigned>(can_id));
  return buf;
}

void SetError(CannelloniError error, std::string message, CannelloniDecodeResult* result) {
  result->error = error;
  result->error_message = std::move(message);
}

void Reject(std::string reason, CannelloniDecodeResult* result) {
  ++result->rejected_frames;
  if (result->rejections.size() < CannelloniDecodeResult::kMaxReasons) {
    result->rejections.push_back(std::move(reason));
  }
}

}  // namespace

const char* CannelloniErrorName(CannelloniError error) {
  switch (error) {
    case CannelloniError::kNone:
      return "none";
    case CannelloniError::kTruncatedHeader:
      return "truncated header";
    case CannelloniError::kWrongVersion:
      return "wrong version";
    case CannelloniError::kWrongOpcode:
      return "wrong opcode";
    case CannelloniError::kTruncatedFrame:
      return "truncated frame";
    case CannelloniError::kTrailingBytes:
      return "trailing bytes";
  }
  return "unknown";
}

void CannelloniDecodeResult::Clear() {
  seq = 0;
  declared_count = 0;
  frames.clear();
  rejected_frames = 0;
  rejections.clear();
  error = CannelloniError::kNone;
  error_message.clear();
}

void DecodeCannelloni(std::span<const std::uint8_t> datagram, CannelloniDecodeResult* result) {
  result->Clear();
  const std::size_t size = datagram.size();
  if (size < kCannelloniHeaderBytes) {
    SetError(CannelloniError::kTruncatedHeader,
             "datagram of " + std::to_string(size) + " bytes is shorter than the 5-byte header",
             result);
    return;
  }
  const std::uint8_t* p = datagram.data();
  if (p[0] != kCannelloniVersion) {
    SetError(CannelloniError::kWrongVersion,
             "unsupported cannelloni version " + std::to_string(p[0]) + " (expected 2)", result);
    return;
  }
  if (p[1] != kCannelloniOpData) {
    SetError(CannelloniError::kWrongOpcode,
             "unsupported cannelloni opcode " + std::to_string(p[1]) + " (expected 0 = DATA)",
             result);
    return;
  }
  result->seq = p[2];
  result->declared_count = static_cast<std::uint16_t>((p[3] << 8) | p[4]);

  std::size_t pos = kCannelloniHeaderBytes;
  for (std::size_t index = 0; index < result->declared_count; ++index) {
    const auto truncated = [&](const char* where) {
      SetError(CannelloniError::kTruncatedFrame,
               "datagram truncated in " + std::string(where) + " of frame " +
                   std::to_string(index) + " of " + std::to_string(result->declared_count),
               result);
    };
    if (size - pos < 5) return truncated("the id and length");
    const std::uint32_t can_id = ReadU32Be(p + pos);
    std::uint8_t len = p[pos + 4];
    pos += 5;
    const bool fd = (len & kCannelloniFdFlag) != 0;
    if (fd) {
      if (size - pos < 1) return truncated("the CAN FD flags");
      ++pos;  // the CAN FD flags byte
      len &= static_cast<std::uint8_t>(~kCannelloniFdFlag);
    }
    const bool remote = (can_id & kCanRtrFlag) != 0;
    const std::size_t data_bytes = remote ? 0 : len;
    if (size - pos < data_bytes) return truncated("the data");
    const std::uint8_t* data = p + pos;
    pos += data_bytes;

    if (fd) {
      Reject(FrameLabel(index, can_id) + ": CAN FD frames are not supported (classic CAN only)",
             result);
      continue;
    }
    if (len > kCanMaxDlc) {
      Reject(
          FrameLabel(index, can_id) + ": length " + std::to_string(len) + " is more than 8 bytes",
          result);
      continue;
    }
    CanFrame frame = FrameFromLinuxCanId(can_id);
    frame.dlc = len;
    std::copy(data, data + data_bytes, frame.data.begin());
    result->frames.push_back(frame);
  }
  if (pos != size) {
    SetError(CannelloniError::kTrailingBytes,
             std::to_string(size - pos) + " bytes after the " +
                 std::to_string(result->declared_count) + " frames the header announces",
             result);
  }
}

CannelloniDecodeResult DecodeCannelloni(std::span<const std::uint8_t> datagram) {
  CannelloniDecodeResult result;
  DecodeCannelloni(datagram, &result);
  return result;
}

std::size_t CannelloniFrameBytes(const CanFrame& frame) {
  return 5 + (frame.remote ? 0 : std::min<std::size_t>(frame.dlc, kCanMaxDlc));
}

std::vector<std::uint8_t> EncodeCannelloni(std::uint8_t seq, std::span<const CanFrame> frames) {
  const std::size_t count = std::min<std::size_t>(frames.size(), 0xFFFF);
  std::vector<std::uint8_t> out;
  std::size_t bytes = kCannelloniHeaderBytes;
  for (std::size_t i = 0; i < count; ++i)
    bytes += CannelloniFrameBytes(frames[i]);
  out.reserve(bytes);
  out.push_back(kCannelloniVersion);
  out.push_back(kCannelloniOpData);
  out.push_back(seq);
  out.push_back(static_cast<std::uint8_t>(count >> 8));
  out.push_back(static_cast<std::uint8_t>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const CanFrame& frame = frames[i];
    const std::uint8_t len = std::min(frame.dlc, kCanMaxDlc);
    AppendU32Be(ToLinuxCanId(frame), &out);
    out.push_back(len);
    if (!frame.remote) out.insert(out.end(), frame.data.begin(), frame.data.begin() + len);
  }
  return out;
}

}  // namespace liftsim::io
