#pragma once
// Portable pseudo-random numbers for the sea-state realisation. std:: distributions are
// implementation-defined (libstdc++ and libc++ map the same engine output to different values), so
// the phases and frequencies use these generators and the explicit mappings below: the same seed
// gives the same bits on every platform and compiler.
//
// SplitMix64 (Steele, Lea, Flood 2014) expands a 64-bit seed; xoshiro256** (Blackman, Vigna 2018)
// is the stream generator, seeded from four SplitMix64 outputs (as its authors recommend).

#include <cstdint>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  constexpr std::uint64_t Next() noexcept {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

class Xoshiro256StarStar {
 public:
  explicit constexpr Xoshiro256StarStar(std::uint64_t seed) noexcept {
    SplitMix64 sm(seed);
    for (std::uint64_t& w : s_)
      w = sm.Next();
  }
  constexpr std::uint64_t Next() noexcept {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

 private:
  static constexpr std::uint64_t Rotl(std::uint64_t x, int k) noexcept {
    return (x << k) | (x >> (64 - k));
  }
  std::uint64_t s_[4] = {};
};

// The top 53 bits as a double in [0, 1): (bits >> 11) * 2^-53, exact.
constexpr double UnitIntervalFromBits(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1p-53;
}

// A phase in [0, 2 pi): u * 2pi with u from UnitIntervalFromBits, one correctly rounded product.
// The largest u, 1 - 2^-53, gives 2pi - 0.785 ulp(2pi), which rounds below 2pi: the interval is
// half-open as stated.
constexpr double PhaseFromBits(std::uint64_t bits) noexcept {
  return UnitIntervalFromBits(bits) * kTwoPi;
}

}  // namespace liftsim
