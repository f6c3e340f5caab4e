#pragma once
// Fixed capacities of the plain-value State, Inputs and Outputs. A copy of State is a snapshot, so
// nothing in it may point to the heap; models with more entities than these are rejected when they
// are built.

namespace liftsim {

inline constexpr int kMaxVessels = 4;
inline constexpr int kMaxCranes = 4;
inline constexpr int kMaxPayloads = 4;

}  // namespace liftsim
