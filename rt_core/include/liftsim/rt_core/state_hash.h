#pragma once
// A 64-bit digest of every value in a State (FNV-1a over the bit patterns of its fields, not its
// bytes, so padding does not count). Equal digests for bit-identical states: the determinism
// checks of tests, re-simulation and recordings compare these.

#include <cstdint>

#include "liftsim/rt_core/state.h"

namespace liftsim {

std::uint64_t StateHash(const State& state) noexcept;

}  // namespace liftsim
