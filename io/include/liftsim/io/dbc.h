#pragma once
// A small reader for DBC files (the CAN database format) and a generic signal decoder. It reads
// what liftsim needs: BO_ (messages), SG_ (signals), VAL_ (value tables) and the message
// attribute BA_ "GenMsgCycleTime"; every other statement (VERSION, NS_, BS_, BU_, CM_, BA_DEF_,
// BA_DEF_DEF_, ...) is skipped. Multiplexed signals are read but decoded like plain ones.
// Errors name the file and line.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace liftsim::io {

struct DbcSignal {
  std::string name;
  int start_bit = 0;          // little-endian: LSB; big-endian: MSB, in DBC (sawtooth) numbering
  int length = 1;             // 1..64 [bits]
  bool little_endian = true;  // @1 (Intel); @0 is big-endian (Motorola)
  bool is_signed = false;     // '-' (two's complement); '+' unsigned
  double factor = 1.0;        // physical = raw * factor + offset
  double offset = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  std::string unit;
  std::string multiplexer;  // "", "M" or "m<n>"
  std::vector<std::string> receivers;
  std::map<std::int64_t, std::string> values;  // VAL_ table
};

struct DbcMessage {
  std::uint32_t dbc_id = 0;  // as written: bit 31 set for extended ids
  std::string name;
  int dlc = 0;
  std::string transmitter;
  std::vector<DbcSignal> signals;
  int cycle_time_ms = 0;  // BA_ "GenMsgCycleTime"; 0 when not given

  bool extended() const { return (dbc_id & 0x80000000U) != 0; }
  std::uint32_t can_id() const { return dbc_id & (extended() ? 0x1FFFFFFFU : 0x7FFU); }
  const DbcSignal* FindSignal(std::string_view signal_name) const;
};

struct DbcDatabase {
  std::vector<DbcMessage> messages;
  const DbcMessage* FindMessage(std::string_view message_name) const;
  const DbcMessage* FindMessageById(std::uint32_t dbc_id) const;
};

struct DbcLoadResult {
  DbcDatabase database;
  std::string error;  // "FILE:LINE: what is wrong"; empty on success
  bool ok() const { return error.empty(); }
};

DbcLoadResult ParseDbc(std::string_view text, std::string_view name);
DbcLoadResult LoadDbcFile(const std::string& path);

// The raw bits of a field (no sign extension). Bits outside `data` read as 0.
std::uint64_t ExtractBits(std::span<const std::uint8_t> data, int start_bit, int length,
                          bool little_endian);
// Writes the low `length` bits of `bits` into a field; bits outside `data` are dropped.
void InsertBits(std::span<std::uint8_t> data, int start_bit, int length, bool little_endian,
                std::uint64_t bits);

// The raw value of a signal, sign-extended for signed signals.
std::int64_t DecodeRaw(const DbcSignal& signal, std::span<const std::uint8_t> data);
// raw * factor + offset.
double DecodePhysical(const DbcSignal& signal, std::span<const std::uint8_t> data);

}  // namespace liftsim::io
