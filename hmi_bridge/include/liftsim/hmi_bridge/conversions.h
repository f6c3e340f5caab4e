#pragma once
// Fills the DDS samples (idl/liftsim.idl) from rt_core's Outputs and Snapshot. Pure functions: no
// allocation, no DDS calls. Ids come from the Model's entity ids; one longer than the IDL bound
// (31 bytes) is truncated at a UTF-8 character boundary (the scenario validator rejects such ids;
// this only keeps the sample well formed).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "liftsim/hmi_bridge/dds_types.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/outputs.h"

namespace liftsim::hmi_bridge {

// Copies at most size - 1 bytes of `text` into dst[0..size) and NUL-terminates it, cutting before
// a UTF-8 continuation byte rather than in the middle of a character. Returns the bytes copied.
std::size_t CopyBoundedString(std::string_view text, char* dst, std::size_t size) noexcept;

template <std::size_t N>
std::size_t CopyBoundedString(std::string_view text, char (&dst)[N]) noexcept {
  return CopyBoundedString(text, dst, N);
}

// What SimStatus carries besides the snapshot.
struct SimStatusInfo {
  std::uint32_t sim_id = 0;
  double dt_s = 0.0;
  RunMode mode = RunMode::kRealtime;
  std::int64_t dropped_snapshots = 0;
  std::string_view scenario;
};

inline constexpr std::uint8_t kModeRealtime = 0;  // SimStatus.mode
inline constexpr std::uint8_t kModeFast = 1;

void FillSimStatus(const Snapshot& snapshot, const SimStatusInfo& info, liftsim_SimStatus* out);

// `index` selects outputs.vessels[index] (cranes, payloads); it must be below the capacity.
void FillVesselState(const Outputs& outputs, int index, std::string_view id,
                     liftsim_VesselState* out);
void FillCraneState(const Outputs& outputs, int index, std::string_view id,
                    liftsim_CraneState* out);
void FillPayloadState(const Outputs& outputs, int index, std::string_view id,
                      liftsim_PayloadState* out);

}  // namespace liftsim::hmi_bridge
